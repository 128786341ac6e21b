// Loads the crops (labelled by sub-folder or not), runs A-ConvNet, scores against the labels.
#include "recognition/cnn/predict_job.h"

#include <algorithm>
#include <filesystem>

#include "recognition/cnn/aconvnet.h"
#include "recognition/image_dataset.h"
#include "sim/core/error.h"
#include "sim/core/json_io.h"

namespace raysense::recognition::cnn {

namespace fs = std::filesystem;

namespace {

// A model trained with --sda saw 88 px crops of 128 px images (and validated on their centre
// crops), so its test crops must be the same centre crop, not the whole image resized to 88 px.
// The training report next to the model (`<model>.json`, config.sda) says which.
bool trained_with_sda(const std::string& model_path) {
  const std::string report = model_path + ".json";
  std::error_code ec;
  if (!fs::exists(report, ec)) return false;
  const core::Json j = core::load_json_file(report);
  const auto cfg = j.find("config");
  if (cfg == j.end() || !cfg->is_object()) return false;
  const auto sda = cfg->find("sda");
  return sda != cfg->end() && sda->is_boolean() && sda->get<bool>();
}

}  // namespace

PredictResult run_predict_job(const std::string& model_path, const std::string& dir) {
  if (!fs::is_directory(dir))
    throw InputError(dir, "", "not a directory", "DIR/<class>/*.png or DIR/*.png");
  const AConvNet net = AConvNet::load(model_path);
  const bool sda = trained_with_sda(model_path);
  PredictionCrops crops = load_prediction_crops(dir, net.class_names(), sda ? 128 : kInputPx);
  if (sda) {
    ImageDataset ds{net.class_names(), std::move(crops.samples)};
    crops.samples = centre_crop(ds, kInputPx).samples;
  }
  std::vector<cv::Mat> images;
  for (const auto& s : crops.samples) images.push_back(s.image);
  PredictResult r = make_predict_result(net.class_names(), crops, net.predict(images));
  r.centre_cropped = sda;
  return r;
}

}  // namespace raysense::recognition::cnn
