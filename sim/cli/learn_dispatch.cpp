// Learning-command detection for the LibTorch dispatch and the no-LibTorch refusal.
#include "sim/cli/learn_dispatch.h"

namespace raysense::cli {

std::string learning_command(int argc, const char* const* argv) {
  int i = 1;
  // The first word that is not a global option or its value.
  auto next_word = [&]() -> std::string {
    for (; i < argc; ++i) {
      const std::string a = argv[i];
      if (a == "-j" || a == "--threads")
        ++i;
      else if (!a.empty() && a[0] != '-')
        return argv[i++];
    }
    return {};
  };
  auto has_flag = [&](const std::string& flag) {
    for (int k = i; k < argc; ++k) {
      const std::string a = argv[k];
      if (a == flag || a.rfind(flag + "=", 0) == 0) return true;
    }
    return false;
  };
  // The appendix-A SVM (`train svm`, `predict --svm`) is OpenCV only: not a learning command.
  const std::string command = next_word();
  if (command == "predict") return has_flag("--svm") ? "" : command;
  if (command == "train") {
    const std::string sub = next_word();
    if (sub == "svm") return {};
    return sub == "detector" ? "train detector" : "train";
  }
  if (command == "detect" && has_flag("--model")) return "detect --model";
  return {};
}

InputError without_torch_error(const std::string& name) {
  return InputError("", name, "a raysense built without LibTorch (RAYSENSE_WITH_TORCH=OFF)",
                    "a build with LibTorch (cmake -DRAYSENSE_WITH_TORCH=ON) for `" + name +
                        "`; train, predict and detect --model need it");
}

}  // namespace raysense::cli
