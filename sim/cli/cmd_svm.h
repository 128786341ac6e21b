// `raysense train svm` and `raysense predict --svm` (thesis appendix A: region features + RBF
// SVM). OpenCV only, so both run in `raysense` itself, never in the LibTorch `raysense-learn`
// (main.cpp's dispatch leaves them alone), and work the same in a build without LibTorch.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "recognition/crop_predictions.h"

namespace raysense::cli {

// Registers `svm` under the `train` command; returns it so `train`'s callback can tell.
CLI::App* add_train_svm(CLI::App& train);
// The `predict --svm MODEL CROPS_DIR -o OUT` job and its console summary.
void run_predict_svm(const std::string& model, const std::string& crops, const std::string& out);
// "N image(s)[, accuracy A] -> OUT" and, for labelled crops, the confusion matrix (unless -q).
void print_predictions(const recognition::PredictResult& r, const std::string& out);

}  // namespace raysense::cli
