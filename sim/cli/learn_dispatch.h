// Which command lines are learning commands (LibTorch): `train [detector]`, `predict` and
// `detect --model`. A LibTorch build runs them in the sibling executable raysense-learn; a build
// without LibTorch refuses them with one clear error, whatever options follow (their options are
// not registered there, so parsing them would only report an unknown flag).
#pragma once

#include <string>

#include "sim/core/error.h"

namespace raysense::cli {

// The learning command on this command line as the user writes it ("train detector", "train",
// "predict", "detect --model"), or "" for any other command (also `train svm` and
// `predict --svm`: the appendix-A SVM is OpenCV only).
std::string learning_command(int argc, const char* const* argv);

// The InputError (exit 2) of a raysense built without LibTorch for learning command `name`.
InputError without_torch_error(const std::string& name);

}  // namespace raysense::cli
