// The appendix-A SVM model file (`raysense train svm -o MODEL`): one JSON document holding
// the class names, the feature settings, the crop size the pixel features were measured at,
// the feature scaling, OpenCV's own cv::ml::SVM text, and the training report. Format in
// recognition/README.md ("SVM model file"). Written atomically; loading checks every member.
#pragma once

#include <string>
#include <vector>

#include "recognition/features.h"
#include "recognition/svm_classifier.h"
#include "sim/core/json_io.h"

namespace raysense::recognition {

inline constexpr const char* kSvmModelFormat = "raysense-svm-model";
inline constexpr int kSvmModelVersion = 1;

struct SvmModel {
  std::vector<std::string> class_names;
  CropFeatureConfig features;
  int crop_width_px = 0, crop_height_px = 0;  // every crop must have this size
  SvmClassifier classifier;
  core::Json training = core::Json::object();  // report: grid, CV accuracy, data, run record
};

void save_svm_model(const std::string& path, const SvmModel& m);
// InputError naming the file and JSON pointer for anything that is not such a model.
SvmModel load_svm_model(const std::string& path);

}  // namespace raysense::recognition
