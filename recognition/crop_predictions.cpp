// Crops folder reading, scoring against sub-folder labels, predictions JSON.
#include "recognition/crop_predictions.h"

#include <algorithm>
#include <filesystem>

#include "recognition/metrics.h"
#include "sim/core/error.h"

namespace raysense::recognition {

namespace fs = std::filesystem;

PredictionCrops load_prediction_crops(const std::string& dir,
                                      const std::vector<std::string>& model_classes, int size_px) {
  if (!fs::is_directory(dir))
    throw InputError(dir, "", "not a directory", "DIR/<class>/*.png or DIR/*.png");
  PredictionCrops out;
  bool has_subfolders = false;
  for (const auto& e : fs::directory_iterator(dir)) has_subfolders |= e.is_directory();
  if (has_subfolders) {
    ImageDataset folder = load_image_folder(dir, size_px);
    for (auto& s : folder.samples) {  // folder label → the model's class index
      const std::string& name = folder.class_names[std::size_t(s.label)];
      const auto it = std::find(model_classes.begin(), model_classes.end(), name);
      if (it == model_classes.end()) {
        std::string known;
        for (const auto& c : model_classes) known += (known.empty() ? "" : ", ") + c;
        throw InputError((fs::path(dir) / name).string(), "", "class folder '" + name + "'",
                         "a class of the model (" + known + ")");
      }
      s.label = int(it - model_classes.begin());
    }
    out.samples = std::move(folder.samples);
    out.labelled = true;
  } else {
    std::vector<std::string> files;
    for (const auto& e : fs::directory_iterator(dir))
      if (e.path().extension() == ".png") files.push_back(e.path().string());
    std::sort(files.begin(), files.end());
    if (files.empty())
      throw InputError(dir, "", "no .png images", "DIR/*.png or DIR/<class>/*.png");
    for (const auto& f : files) {
      out.samples.push_back(load_image_sample(f, size_px));
      out.samples.back().label = -1;
    }
  }
  std::sort(out.samples.begin(), out.samples.end(),
            [](const ImageSample& a, const ImageSample& b) { return a.source < b.source; });
  return out;
}

PredictResult make_predict_result(const std::vector<std::string>& class_names,
                                  const PredictionCrops& crops,
                                  const std::vector<std::vector<float>>& scores) {
  PredictResult r;
  r.class_names = class_names;
  r.labelled = crops.labelled;
  std::vector<int> truth, predicted;
  for (std::size_t i = 0; i < crops.samples.size(); ++i) {
    Prediction p;
    p.source = crops.samples[i].source;
    p.scores = scores.at(i);
    p.predicted = int(std::max_element(p.scores.begin(), p.scores.end()) - p.scores.begin());
    p.truth = r.labelled ? crops.samples[i].label : -1;
    truth.push_back(p.truth);
    predicted.push_back(p.predicted);
    r.predictions.push_back(std::move(p));
  }
  if (r.labelled) {
    r.confusion = confusion_matrix(truth, predicted, int(r.class_names.size()));
    r.accuracy = accuracy(truth, predicted);
  }
  return r;
}

void write_predictions(const std::string& path, const std::string& model_path,
                       const PredictResult& r, const core::Json& extra) {
  core::Json preds = core::Json::array();
  for (const auto& p : r.predictions) {
    core::Json scores = core::Json::object();
    for (std::size_t c = 0; c < r.class_names.size(); ++c) scores[r.class_names[c]] = p.scores[c];
    core::Json j = {{"image", p.source}, {"class", r.class_names[p.predicted]}, {"scores", scores}};
    if (p.truth >= 0) j["truth"] = r.class_names[p.truth];
    preds.push_back(j);
  }
  core::Json out = {{"model", model_path}, {"classes", r.class_names}, {"predictions", preds}};
  if (r.labelled) {
    out["confusion"] = {{"classes", r.class_names}, {"matrix", r.confusion}};
    out["accuracy"] = r.accuracy;
  }
  for (const auto& [k, v] : extra.items()) out[k] = v;
  core::write_json_file(path, out);
}

}  // namespace raysense::recognition
