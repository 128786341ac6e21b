// Crop folders -> features -> SVM training / prediction, model file written atomically.
#include "recognition/svm_job.h"

#include <algorithm>
#include <chrono>

#include "recognition/metrics.h"
#include "sim/core/error.h"
#include "sim/core/run_meta.h"

namespace raysense::recognition {

namespace {

// Grey levels 0-255 (load_image_sample scales 8-bit by 1/255 and 16-bit by 1/65535).
std::vector<double> features_of(const ImageSample& s, const CropFeatureConfig& cfg) {
  cv::Mat grey;
  s.image.convertTo(grey, CV_32F, 255.0);
  return crop_features(grey, cfg).values();
}

void check_size(const ImageSample& s, int w, int h, const std::string& why) {
  if (s.image.cols != w || s.image.rows != h)
    throw InputError(s.source, "",
                     std::to_string(s.image.cols) + "x" + std::to_string(s.image.rows) + " px",
                     std::to_string(w) + "x" + std::to_string(h) + " px (" + why + ")");
}

core::Json confusion_json(const std::vector<std::string>& names,
                          const std::vector<std::vector<long>>& m) {
  return {{"classes", names}, {"matrix", m}};
}

}  // namespace

SvmTrainResult run_train_svm_job(const SvmTrainJob& job) {
  const auto t0 = std::chrono::steady_clock::now();
  if (job.data_dirs.empty()) throw InputError("", "--data", "no folder", "CROPS_DIR...");
  // Load every folder first (class names = the union), then relabel by the sorted union.
  std::vector<ImageDataset> sets;
  std::vector<std::string> names;
  for (const auto& d : job.data_dirs) {
    sets.push_back(load_image_folder(d, 0));
    for (const auto& c : sets.back().class_names)
      if (std::find(names.begin(), names.end(), c) == names.end()) names.push_back(c);
  }
  std::sort(names.begin(), names.end());
  if (names.size() < 2)
    throw InputError(job.data_dirs[0], "--data", std::to_string(names.size()) + " class folder",
                     "at least 2 classes (one sub-folder each) over all --data folders");
  std::vector<std::vector<double>> x;
  std::vector<int> y;
  const ImageSample& first = sets[0].samples.at(0);
  const int w = first.image.cols, h = first.image.rows;
  for (const auto& ds : sets)
    for (const auto& s : ds.samples) {
      check_size(s, w, h, "the size of " + first.source + ": the features are in pixels");
      x.push_back(features_of(s, job.features));
      const std::string& c = ds.class_names[std::size_t(s.label)];
      y.push_back(int(std::find(names.begin(), names.end(), c) - names.begin()));
    }
  if (job.svm.folds != 0 && std::size_t(job.svm.folds) > x.size())
    throw InputError("", "--folds", std::to_string(job.svm.folds),
                     "at most the " + std::to_string(x.size()) + " training crops");
  SvmTrainResult r;
  r.samples = x.size();
  SvmModel& m = r.model;
  m.class_names = names;
  m.features = job.features;
  m.crop_width_px = w;
  m.crop_height_px = h;
  m.classifier.train(x, y, job.svm);
  core::Json grid = core::Json::array();
  for (const auto& g : m.classifier.grid()) grid.push_back({g.c, g.gamma, g.cv_accuracy});
  std::vector<long> per_class(names.size(), 0);
  for (int label : y) ++per_class[std::size_t(label)];
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  m.training = {
      {"data", job.data_dirs},
      {"samples", x.size()},
      {"samples_per_class", per_class},
      {"folds", job.svm.folds == 0 ? core::Json("leave-one-out") : core::Json(job.svm.folds)},
      {"seed", job.svm.seed},
      {"c_grid", job.svm.c_grid},
      {"gamma_grid", job.svm.gamma_grid},
      {"grid_c_gamma_cv_accuracy", grid},
      {"best_c", m.classifier.best_c()},
      {"best_gamma", m.classifier.best_gamma()},
      {"cv_accuracy", m.classifier.cv_accuracy()},
      {"cv_confusion", confusion_json(names, confusion_matrix(y, m.classifier.cv_predictions(),
                                                              int(names.size())))},
      {"meta", core::make_run_meta(job.cli_config, job.svm.seed, r.wall_seconds)}};
  save_svm_model(job.output, m);
  return r;
}

PredictResult run_predict_svm_job(const std::string& model_path, const std::string& dir) {
  const SvmModel m = load_svm_model(model_path);
  const PredictionCrops crops = load_prediction_crops(dir, m.class_names, 0);
  std::vector<std::vector<float>> scores;
  std::vector<int> svm_class;
  for (const auto& s : crops.samples) {
    check_size(s, m.crop_width_px, m.crop_height_px, "the model's training crops");
    const auto f = features_of(s, m.features);
    scores.push_back(m.classifier.vote_shares(f));
    svm_class.push_back(m.classifier.predict(f));
  }
  PredictResult r = make_predict_result(m.class_names, crops, scores);
  // The class is the SVM's own decision; the vote shares are computed as OpenCV does, so they
  // agree (tested), but OpenCV's answer is the authority if float rounding ever split them.
  for (std::size_t i = 0; i < r.predictions.size(); ++i) r.predictions[i].predicted = svm_class[i];
  if (r.labelled) {
    std::vector<int> truth, pred;
    for (const auto& p : r.predictions) truth.push_back(p.truth), pred.push_back(p.predicted);
    r.confusion = confusion_matrix(truth, pred, int(r.class_names.size()));
    r.accuracy = accuracy(truth, pred);
  }
  return r;
}

}  // namespace raysense::recognition
