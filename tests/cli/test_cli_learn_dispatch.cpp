// Which command lines are learning commands (sim/cli/learn_dispatch.h): the LibTorch build
// execs raysense-learn for exactly these, a build without LibTorch refuses them with one error
// (exit 2) whatever options follow, instead of a parse error about the first unknown option.
#include <catch2/catch.hpp>

#include <vector>

#include "sim/cli/learn_dispatch.h"
#include "test_cli_common.h"

using namespace clitest;

namespace {
std::string learning(std::vector<const char*> words) {
  words.insert(words.begin(), "raysense");
  return raysense::cli::learning_command(int(words.size()), words.data());
}
}  // namespace

TEST_CASE("learning commands are found after global options, with any options", "[cli][learn]") {
  CHECK(learning({"train", "detector", "--data", "d", "--epochs", "3", "-o", "m"}) ==
        "train detector");
  CHECK(learning({"-q", "-j", "2", "train", "detector", "--lr", "0.1"}) == "train detector");
  CHECK(learning({"--threads", "train", "train", "data", "-o", "m.pt"}) == "train");
  CHECK(learning({"train", "data", "--sda", "--momentum", "0.9"}) == "train");
  CHECK(learning({"train"}) == "train");
  CHECK(learning({"train", "--help"}) == "train");
  CHECK(learning({"predict", "m.pt", "crops", "-o", "p.json"}) == "predict");
  CHECK(learning({"detect", "seq", "--model", "m", "-o", "d.json"}) == "detect --model");
  CHECK(learning({"detect", "seq", "--model=m"}) == "detect --model");
  // Not learning commands: the classical detector, other commands, a `train` that is a value.
  CHECK(learning({"detect", "seq", "-o", "d.json"}).empty());
  CHECK(learning({"dataset", "turntable", "train", "-o", "x"}).empty());
  CHECK(learning({"-j", "train", "render", "s.json"}).empty());
  // The appendix-A SVM is OpenCV only: it runs in raysense itself.
  CHECK(learning({"train", "svm", "--data", "crops", "-o", "m.json"}).empty());
  CHECK(learning({"predict", "--svm", "m.json", "crops", "-o", "p.json"}).empty());
  CHECK(learning({"predict", "crops", "--svm=m.json"}).empty());
  CHECK(learning({"--help"}).empty());
  CHECK(learning({}).empty());
}

TEST_CASE("the no-LibTorch refusal names the command and is an InputError", "[cli][learn]") {
  const raysense::InputError e = raysense::cli::without_torch_error("train detector");
  CHECK(e.location() == "train detector");
  CHECK(contains(e.what(), "built without LibTorch"));
  CHECK(contains(e.what(), "found "));
  CHECK(contains(e.what(), ", expected "));
}

#ifndef RAYSENSE_TEST_HAVE_CNN
// A raysense built without LibTorch (RAYSENSE_WITH_TORCH=OFF): every learning command, whatever
// its options, exits 2 with the refusal, not a parse error about the options it does not know.
TEST_CASE("without LibTorch every learning command says so and exits 2", "[cli][learn]") {
  for (const std::string args :
       {"train detector --data validation/data/radiate_fog_6_0 --epochs 2 -o /tmp/x",
        "train detector --freeze backbone --torch-threads 1", "train detector", "train",
        "-q train validation/data --lr 0.1 --epochs 1 -o /tmp/m.pt", "train --help",
        "predict m.pt crops -o p.json", "predict",
        "detect validation/data/radiate_fog_6_0 --model /tmp/m -o /tmp/d.json"}) {
    INFO("raysense " << args);
    const RunResult r = run_raysense(args);
    INFO(r.err);
    CHECK(r.status == 2);
    CHECK(starts_with(r.err, "error: "));
    CHECK(contains(r.err, "built without LibTorch"));
    CHECK(r.out.empty());
  }
}
#endif
