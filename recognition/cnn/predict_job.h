// `raysense predict` as a library job: classify A-ConvNet crops (88 × 88 after resizing) with a
// saved model; when the folder holds one sub-folder per class, also the confusion matrix and
// accuracy against those labels. The CLI only parses arguments. The result type, the crops
// reader and the JSON writer are recognition/crop_predictions.h (shared with the SVM).
#pragma once

#include <string>

#include "recognition/crop_predictions.h"

namespace raysense::recognition::cnn {

using recognition::Prediction;
using recognition::PredictResult;
using recognition::write_predictions;

// crops_dir: either DIR/<class>/*.png (class names must be among the model's, else InputError)
// or DIR/*.png. InputError for an unreadable model, no images, non-greyscale images.
PredictResult run_predict_job(const std::string& model_path, const std::string& crops_dir);

}  // namespace raysense::recognition::cnn
