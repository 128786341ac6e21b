// `raysense train svm` / `predict --svm`: argument checking and console output; the job is
// recognition/svm_job.h.
#include "sim/cli/cmd_svm.h"

#include <cstdio>
#include <memory>

#include "recognition/svm_job.h"
#include "sim/cli/cli_checks.h"
#include "sim/cli/commands.h"
#include "sim/core/error.h"

namespace raysense::cli {
namespace rec = raysense::recognition;

namespace {

struct TrainSvmOptions {
  rec::SvmTrainJob job;
  std::string scaling = "minmax";
  bool leave_one_out = false;
};

void print_confusion(const std::vector<std::string>& names,
                     const std::vector<std::vector<long>>& m) {
  std::printf("truth \\ predicted");
  for (const auto& c : names) std::printf(" %s", c.c_str());
  std::printf("\n");
  for (std::size_t t = 0; t < names.size(); ++t) {
    std::printf("%s", names[t].c_str());
    for (long n : m[t]) std::printf(" %ld", n);
    std::printf("\n");
  }
}

void run_train_svm(TrainSvmOptions& o) {
  auto& job = o.job;
  if (o.scaling == "minmax")
    job.svm.scaling = rec::FeatureScaling::kMinMax;
  else if (o.scaling == "zscore")
    job.svm.scaling = rec::FeatureScaling::kZScore;
  else
    throw InputError("", "--scaling", "'" + o.scaling + "'", "minmax (thesis) or zscore");
  if (o.leave_one_out) job.svm.folds = 0;
  check_output_file("--output", job.output);
  job.cli_config = {{"data", job.data_dirs},
                    {"threshold_grey", job.features.threshold_grey},
                    {"min_component_px", job.features.min_component_px},
                    {"c", job.svm.c_grid},
                    {"gamma", job.svm.gamma_grid},
                    {"folds", job.svm.folds},
                    {"scaling", o.scaling},
                    {"seed", job.svm.seed}};
  rec::SvmTrainResult r;
  try {
    r = rec::run_train_svm_job(job);
  } catch (const cv::Exception& e) {  // OpenCV refusing the features of the user's crops
    throw InputError(job.data_dirs[0], "--data",
                     "crops OpenCV's SVM cannot train on (" + e.err + ")",
                     "crops whose thresholded regions give finite features");
  }
  const auto& t = r.model.training;
  std::printf(
      "%zu crops, %zu classes; best C %g, gamma %g; %s accuracy %.4f (%.1f s) -> %s\n", r.samples,
      r.model.class_names.size(), r.model.classifier.best_c(), r.model.classifier.best_gamma(),
      job.svm.folds == 0 ? "leave-one-out" : (std::to_string(job.svm.folds) + "-fold CV").c_str(),
      r.model.classifier.cv_accuracy(), r.wall_seconds, job.output.c_str());
  if (!global_options().quiet)
    print_confusion(r.model.class_names,
                    t["cv_confusion"]["matrix"].get<std::vector<std::vector<long>>>());
}

}  // namespace

void print_predictions(const rec::PredictResult& r, const std::string& out) {
  std::printf("%zu image(s)", r.predictions.size());
  if (r.labelled) std::printf(", accuracy %.4f", r.accuracy);
  std::printf(" -> %s\n", out.c_str());
  if (r.labelled && !global_options().quiet)
    print_confusion(r.class_names, r.confusion);  // rows = truth
}

void run_predict_svm(const std::string& model, const std::string& crops, const std::string& out) {
  check_output_file("--output", out);
  rec::PredictResult r;
  try {
    r = rec::run_predict_svm_job(model, crops);
  } catch (const cv::Exception& e) {  // OpenCV refusing the user's crops
    throw InputError(crops, "", "crops OpenCV cannot process (" + e.err + ")",
                     "greyscale PNG crops like the model's training crops");
  }
  rec::write_predictions(out, model, r, {{"classifier", "svm"}});
  print_predictions(r, out);
}

CLI::App* add_train_svm(CLI::App& train) {
  auto o = std::make_shared<TrainSvmOptions>();
  auto& j = o->job;
  auto* cmd = train.add_subcommand(
      "svm",
      "Train the appendix-A classifier: global threshold, 12 region features, feature scaling, "
      "RBF C-SVC with (C, gamma) chosen by a seeded grid search with k-fold or leave-one-out CV "
      "(OpenCV only)");
  cmd->add_option("--data", j.data_dirs, "crop folder(s) CROPS_DIR/<class>/*.png (classes: union)")
      ->required()
      ->check(existing_dir());
  cmd->add_option("-o,--output", j.output, "model JSON (recognition/README.md, SVM model file)")
      ->required();
  cmd->add_option("--threshold", j.features.threshold_grey,
                  "global detection threshold, grey level 0-255 (region = pixels >= it)")
      ->capture_default_str()
      ->check(finite_in(0.0, 255.0, "a grey level"));
  cmd->add_option("--min-component-px", j.features.min_component_px,
                  "drop 8-connected specks smaller than this many pixels (1 = keep all)")
      ->capture_default_str()
      ->check(integer_in(1, 1 << 30));
  cmd->add_option("--c", j.svm.c_grid, "C value(s) to search (default 2^-5 ... 2^15, x4 steps)")
      ->check(finite_in(1e-12, 1e12, "a C > 0"));
  cmd->add_option("--gamma", j.svm.gamma_grid,
                  "RBF gamma value(s) to search (default 2^-15 ... 2^3, x4 steps)")
      ->check(finite_in(1e-12, 1e12, "a gamma > 0"));
  auto* folds = cmd->add_option("--folds", j.svm.folds,
                                "stratified cross-validation folds for the grid search")
                    ->capture_default_str()
                    ->check(integer_in(2, 1000000));
  cmd->add_flag("--leave-one-out", o->leave_one_out,
                "leave-one-out cross-validation instead of k folds (the thesis's evaluation)")
      ->excludes(folds);
  cmd->add_option("--scaling", o->scaling, "minmax (to [0, 1], thesis) or zscore")
      ->capture_default_str();
  cmd->add_option("--seed", j.svm.seed, "random seed (fold assignment)")
      ->capture_default_str()
      ->check(integer_in(0, INT64_MAX));
  cmd->callback([o] { run_train_svm(*o); });
  return cmd;
}

}  // namespace raysense::cli
