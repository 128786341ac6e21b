// Classifier output on a folder of object crops, shared by A-ConvNet (`raysense predict MODEL`)
// and the appendix-A SVM (`raysense predict --svm MODEL`): the crops reader (labelled by
// sub-folder or not), the confusion matrix and accuracy, and the predictions JSON. No LibTorch.
#pragma once

#include <string>
#include <vector>

#include "recognition/image_dataset.h"
#include "sim/core/json_io.h"

namespace raysense::recognition {

struct Prediction {
  std::string source;         // image path
  int predicted = 0;          // index into PredictResult::class_names
  int truth = -1;             // sub-folder class index, −1 for an unlabelled folder
  std::vector<float> scores;  // per class (A-ConvNet: softmax; SVM: share of one-vs-one votes)
};

struct PredictResult {
  std::vector<std::string> class_names;  // the model's
  std::vector<Prediction> predictions;   // sorted by path
  bool labelled = false;
  std::vector<std::vector<long>> confusion;  // [truth][predicted], labelled folders only
  double accuracy = 0;
  bool centre_cropped = false;  // A-ConvNet trained with --sda: 88 px centre crops of 128 px
};

// dir: DIR/<class>/*.png (every folder name must be one of model_classes, else InputError at
// that folder; labels are indices into model_classes) or DIR/*.png (unlabelled, label −1).
// Images are loaded as load_image_sample(size_px) does and sorted by path.
struct PredictionCrops {
  std::vector<ImageSample> samples;
  bool labelled = false;
};
PredictionCrops load_prediction_crops(const std::string& dir,
                                      const std::vector<std::string>& model_classes, int size_px);

// Predictions from per-crop scores (predicted = first maximum), plus the confusion matrix and
// accuracy when the crops are labelled. scores[i] has one entry per class.
PredictResult make_predict_result(const std::vector<std::string>& class_names,
                                  const PredictionCrops& crops,
                                  const std::vector<std::vector<float>>& scores);

// {"model", "classes", "predictions": [{"image", "class", "scores"{...}, "truth"?}],
//  "confusion"?: {"classes", "matrix"}, "accuracy"?, plus `extra`'s members}; written atomically.
void write_predictions(const std::string& path, const std::string& model_path,
                       const PredictResult& r, const core::Json& extra = core::Json::object());

}  // namespace raysense::recognition
