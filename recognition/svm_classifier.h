// RBF-kernel C-SVC on scaled hand-crafted features (thesis appendix A) via cv::ml::SVM, with
// (C, γ) chosen by our own grid search and seeded, stratified k-fold (or leave-one-out)
// cross-validation (trainAuto shuffles with OpenCV's global RNG, which would break
// reproducibility). Scaling: the thesis's rescaling to [0, 1] per feature (min-max, fitted on
// the training data) or z-scores.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/ml.hpp>

#include "sim/core/json_io.h"

namespace raysense::recognition {

enum class FeatureScaling { kMinMax, kZScore };

// z = (x − offset) / scale per feature, fitted on training data: min-max (offset = min, scale =
// max − min) or z-score (mean, standard deviation); scale = 1 for a constant feature.
struct FeatureScaler {
  FeatureScaling kind = FeatureScaling::kMinMax;
  std::vector<double> offset, scale;
  void fit(const std::vector<std::vector<double>>& x);
  std::vector<double> apply(const std::vector<double>& x) const;
};

// Powers of two from 2^lo to 2^hi in steps of 2^step (LibSVM grid.py's notation).
std::vector<double> log2_grid(int lo, int hi, int step);

struct SvmConfig {
  // LibSVM grid.py's default grid (the thesis used LibSVM and "grid search" without stating
  // the grid): C = 2^-5 ... 2^15, γ = 2^3 ... 2^-15, both in steps of 2^2.
  std::vector<double> c_grid = log2_grid(-5, 15, 2);
  std::vector<double> gamma_grid = log2_grid(-15, 3, 2);
  int folds = 5;  // stratified k-fold; 0 = leave-one-out (the thesis's evaluation)
  FeatureScaling scaling = FeatureScaling::kMinMax;
  uint64_t seed = 1;
};

struct GridPoint {
  double c = 0, gamma = 0, cv_accuracy = 0;
};

class SvmClassifier {
 public:
  // Grid search by cross-validated accuracy (the first best point in grid order wins), then a
  // refit on all data with the best (C, γ). Labels are 0 ... K−1 with every class present.
  void train(const std::vector<std::vector<double>>& features, const std::vector<int>& labels,
             const SvmConfig& cfg);
  // OpenCV's one-vs-one vote: the class with most pairwise wins, ties to the lower index.
  int predict(const std::vector<double>& features) const;
  // Share of the K−1 one-vs-one decisions each class took part in and won (sums to K/2 over
  // the classes); argmax (first) = predict() — the decision functions evaluated as OpenCV does.
  std::vector<float> vote_shares(const std::vector<double>& features) const;
  double best_c() const { return c_; }
  double best_gamma() const { return gamma_; }
  double cv_accuracy() const { return cv_accuracy_; }
  const std::vector<GridPoint>& grid() const { return grid_; }
  // Held-out prediction of every training sample at the chosen (C, γ) (its CV fold's model).
  const std::vector<int>& cv_predictions() const { return cv_predicted_; }
  int class_count() const { return classes_; }
  int feature_count() const { return int(scaler_.offset.size()); }

  // {"scaling": {"kind", "offset", "scale"}, "c", "gamma", "classes", "opencv": text of
  // cv::ml::SVM::save}. from_json checks every member (InputError at file + pointer).
  core::Json to_json() const;
  static SvmClassifier from_json(const core::JsonView& v);

 private:
  FeatureScaler scaler_;
  cv::Ptr<cv::ml::SVM> svm_;
  double c_ = 0, gamma_ = 0, cv_accuracy_ = 0;
  int classes_ = 0;
  std::vector<GridPoint> grid_;
  std::vector<int> cv_predicted_;
};

}  // namespace raysense::recognition
