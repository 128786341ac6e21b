// `raysense train svm` and `raysense predict --svm` as library jobs (thesis appendix A): crops
// from class-per-folder image sets -> global threshold -> 12 region features -> scaled RBF SVM
// with a seeded grid search. OpenCV only (no LibTorch). The CLI only parses arguments.
#pragma once

#include <string>
#include <vector>

#include "recognition/crop_predictions.h"
#include "recognition/features.h"
#include "recognition/svm_classifier.h"
#include "recognition/svm_model.h"

namespace raysense::recognition {

struct SvmTrainJob {
  std::vector<std::string> data_dirs;  // each DIR/<class>/*.png; classes = union, sorted
  std::string output;                  // model JSON
  CropFeatureConfig features;
  SvmConfig svm;
  core::Json cli_config = core::Json::object();  // recorded in the model's run record
};

struct SvmTrainResult {
  SvmModel model;
  std::size_t samples = 0;
  double wall_seconds = 0;
};

// InputError for missing/empty folders, non-greyscale images, crops of different sizes, fewer
// than 2 classes, or a grid/fold setting the data cannot support; nothing is written then.
SvmTrainResult run_train_svm_job(const SvmTrainJob& job);

// Features of every crop in `dir` (labelled or not), classified with the model: class = the
// SVM's prediction, scores = one-vs-one vote shares. InputError if a crop's size differs from
// the model's training crops.
PredictResult run_predict_svm_job(const std::string& model_path, const std::string& dir);

}  // namespace raysense::recognition
