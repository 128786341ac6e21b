// Feature scaling, grid search with stratified k-fold / leave-one-out CV, RBF SVM training,
// one-vs-one votes, and the classifier's JSON form (OpenCV's own SVM text inside).
#include "recognition/svm_classifier.h"

#include <algorithm>
#include <cmath>
#include <map>

#include <opencv2/core.hpp>

#include "sim/core/error.h"
#include "sim/core/rng.h"

namespace raysense::recognition {

void FeatureScaler::fit(const std::vector<std::vector<double>>& x) {
  const std::size_t d = x.empty() ? 0 : x[0].size();
  offset.assign(d, 0.0);
  scale.assign(d, 1.0);
  for (std::size_t j = 0; j < d; ++j) {
    double lo = x[0][j], hi = x[0][j], mean = 0, var = 0;
    for (const auto& r : x) lo = std::min(lo, r[j]), hi = std::max(hi, r[j]);
    for (const auto& r : x) mean += r[j] / double(x.size());
    for (const auto& r : x) var += (r[j] - mean) * (r[j] - mean) / double(x.size());
    if (kind == FeatureScaling::kMinMax)
      offset[j] = lo, scale[j] = hi > lo ? hi - lo : 1.0;
    else
      offset[j] = mean, scale[j] = var > 0 ? std::sqrt(var) : 1.0;
  }
}

std::vector<double> FeatureScaler::apply(const std::vector<double>& x) const {
  std::vector<double> z(x.size());
  for (std::size_t j = 0; j < x.size(); ++j) z[j] = (x[j] - offset[j]) / scale[j];
  return z;
}

std::vector<double> log2_grid(int lo, int hi, int step) {
  std::vector<double> v;
  for (int e = lo; step > 0 && e <= hi; e += step) v.push_back(std::ldexp(1.0, e));
  return v;
}

namespace {
cv::Mat to_row(const std::vector<double>& z) {
  cv::Mat s(1, int(z.size()), CV_32F);
  for (std::size_t j = 0; j < z.size(); ++j) s.at<float>(0, int(j)) = float(z[j]);
  return s;
}

cv::Ptr<cv::ml::SVM> fit_svm(const FeatureScaler& st, const std::vector<std::vector<double>>& x,
                             const std::vector<int>& y, const std::vector<std::size_t>& idx,
                             double c, double gamma) {
  cv::Mat samples(int(idx.size()), int(x[0].size()), CV_32F), responses(int(idx.size()), 1, CV_32S);
  for (std::size_t i = 0; i < idx.size(); ++i) {
    to_row(st.apply(x[idx[i]])).copyTo(samples.row(int(i)));
    responses.at<int>(int(i)) = y[idx[i]];
  }
  auto svm = cv::ml::SVM::create();
  svm->setType(cv::ml::SVM::C_SVC);
  svm->setKernel(cv::ml::SVM::RBF);
  svm->setC(c);
  svm->setGamma(gamma);
  svm->setTermCriteria(
      cv::TermCriteria(cv::TermCriteria::MAX_ITER + cv::TermCriteria::EPS, 10000, 1e-6));
  svm->train(samples, cv::ml::ROW_SAMPLE, responses);
  return svm;
}

// Pairwise votes as OpenCV's SVM::predict counts them: K(x, sv) = exp(−γ|x − sv|²) with the
// squared distance summed in double, scaled by −γ, rounded to float and exponentiated by
// cv::exp in float; decision i-vs-j = −ρ + Σ α K; a positive value is a vote for i.
std::vector<int> votes(const cv::ml::SVM& svm, int classes, const cv::Mat& row) {
  const cv::Mat sv = svm.getSupportVectors();
  cv::Mat k(1, sv.rows, CV_32F);
  const double neg_gamma = -svm.getGamma();
  for (int s = 0; s < sv.rows; ++s) {
    double d2 = 0;
    for (int j = 0; j < sv.cols; ++j) {
      const double t = double(sv.at<float>(s, j)) - double(row.at<float>(0, j));
      d2 += t * t;
    }
    k.at<float>(0, s) = float(d2 * neg_gamma);
  }
  cv::exp(k, k);
  std::vector<int> v(std::size_t(classes), 0);
  int df = 0;
  for (int i = 0; i < classes; ++i)
    for (int j = i + 1; j < classes; ++j, ++df) {
      cv::Mat alpha, svidx;
      double sum = -svm.getDecisionFunction(df, alpha, svidx);
      for (int n = 0; n < alpha.cols * alpha.rows; ++n)
        sum += alpha.at<double>(n) * double(k.at<float>(0, svidx.at<int>(n)));
      ++v[std::size_t(sum > 0 ? i : j)];
    }
  return v;
}

const char* scaling_name(FeatureScaling s) {
  return s == FeatureScaling::kMinMax ? "minmax" : "zscore";
}
}  // namespace

void SvmClassifier::train(const std::vector<std::vector<double>>& x, const std::vector<int>& y,
                          const SvmConfig& cfg) {
  if (x.empty() || x.size() != y.size())
    throw InputError("", "features",
                     std::to_string(x.size()) + " samples, " + std::to_string(y.size()) + " labels",
                     "equal, non-zero counts");
  std::map<int, std::vector<std::size_t>> by_class;
  for (std::size_t i = 0; i < y.size(); ++i) by_class[y[i]].push_back(i);
  classes_ = int(by_class.size());
  if (classes_ < 2 || by_class.begin()->first != 0 || by_class.rbegin()->first != classes_ - 1)
    throw InputError("", "labels", std::to_string(classes_) + " distinct label(s)",
                     "labels 0 ... K-1 with K >= 2, every class present");
  const bool loo = cfg.folds == 0;
  const int folds = loo ? int(y.size()) : cfg.folds;
  if (folds < 2 || std::size_t(folds) > y.size())
    throw InputError(
        "", "folds", std::to_string(cfg.folds),
        "0 (leave-one-out) or 2 ... " + std::to_string(y.size()) + " (the sample count)");
  if (cfg.c_grid.empty() || cfg.gamma_grid.empty())
    throw InputError("", "grid", "an empty C or gamma grid", "at least one value each");
  // Stratified fold assignment: shuffle each class with a counter-based RNG, deal round-robin.
  std::vector<int> fold(y.size());
  for (auto& [cls, v] : by_class) {
    core::CounterRng rng(cfg.seed, {uint64_t(core::Purpose::kTraining), 0x5F11, uint64_t(cls + 1)});
    for (std::size_t i = v.size(); i > 1; --i)
      std::swap(v[i - 1], v[std::size_t(rng.uniform() * i)]);
    for (std::size_t i = 0; i < v.size(); ++i) fold[v[i]] = int(i % std::size_t(folds));
  }
  if (loo)
    for (std::size_t i = 0; i < y.size(); ++i) fold[i] = int(i);
  cv_accuracy_ = -1;
  grid_.clear();
  for (double c : cfg.c_grid)
    for (double g : cfg.gamma_grid) {
      long ok = 0;
      std::vector<int> held_out(y.size(), -1);
      for (int k = 0; k < folds; ++k) {
        std::vector<std::size_t> tr, te;
        for (std::size_t i = 0; i < y.size(); ++i) (fold[i] == k ? te : tr).push_back(i);
        if (tr.empty() || te.empty()) continue;
        std::vector<std::vector<double>> xtr;
        for (auto i : tr) xtr.push_back(x[i]);
        FeatureScaler st{cfg.scaling, {}, {}};
        st.fit(xtr);  // fitted on the training folds only: no leakage into the held-out fold
        const auto svm = fit_svm(st, x, y, tr, c, g);
        for (auto i : te) {
          held_out[i] = int(svm->predict(to_row(st.apply(x[i]))));
          ok += held_out[i] == y[i];
        }
      }
      const double acc = double(ok) / double(y.size());
      grid_.push_back({c, g, acc});
      if (acc > cv_accuracy_) cv_accuracy_ = acc, c_ = c, gamma_ = g, cv_predicted_ = held_out;
    }
  scaler_ = {cfg.scaling, {}, {}};
  scaler_.fit(x);
  std::vector<std::size_t> all(y.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  svm_ = fit_svm(scaler_, x, y, all, c_, gamma_);
}

int SvmClassifier::predict(const std::vector<double>& x) const {
  return int(svm_->predict(to_row(scaler_.apply(x))));
}

std::vector<float> SvmClassifier::vote_shares(const std::vector<double>& x) const {
  const auto v = votes(*svm_, classes_, to_row(scaler_.apply(x)));
  std::vector<float> s(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) s[i] = float(v[i]) / float(classes_ - 1);
  return s;
}

core::Json SvmClassifier::to_json() const {
  cv::FileStorage fs(".yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
  fs << svm_->getDefaultName() << "{";
  svm_->write(fs);
  fs << "}";
  return {{"scaling",
           {{"kind", scaling_name(scaler_.kind)},
            {"offset", scaler_.offset},
            {"scale", scaler_.scale}}},
          {"c", c_},
          {"gamma", gamma_},
          {"classes", classes_},
          {"cv_accuracy", cv_accuracy_},
          {"opencv", fs.releaseAndGetString()}};
}

SvmClassifier SvmClassifier::from_json(const core::JsonView& v) {
  v.check_keys({"scaling", "c", "gamma", "classes", "cv_accuracy", "opencv"});
  SvmClassifier m;
  const core::JsonView sc = v.child("scaling");
  sc.check_keys({"kind", "offset", "scale"});
  const std::string kind = sc.string("kind");
  if (kind == "minmax")
    m.scaler_.kind = FeatureScaling::kMinMax;
  else if (kind == "zscore")
    m.scaler_.kind = FeatureScaling::kZScore;
  else
    sc.fail_at("kind", "\"" + kind + "\"", "minmax or zscore");
  m.scaler_.offset = sc.numbers("offset");
  m.scaler_.scale = sc.numbers("scale", m.scaler_.offset.size());
  for (std::size_t j = 0; j < m.scaler_.scale.size(); ++j)
    if (!(m.scaler_.scale[j] > 0))
      sc.child("scale").elements()[j].fail(std::to_string(m.scaler_.scale[j]), "a scale > 0");
  m.c_ = v.number_in("c", 1e-300, 1e300);
  m.gamma_ = v.number_in("gamma", 1e-300, 1e300);
  m.classes_ = v.child("classes").as_int(2, 10000);
  m.cv_accuracy_ = v.number_in("cv_accuracy", 0.0, 1.0);
  const core::JsonView ocv = v.child("opencv");
  const std::string text = ocv.as_string();
  const std::string expected = "an OpenCV RBF C_SVC model (cv::ml::SVM::save text) with " +
                               std::to_string(m.scaler_.offset.size()) + " features and " +
                               std::to_string(m.classes_) + " classes 0 ... " +
                               std::to_string(m.classes_ - 1) + ", C and gamma as above";
  try {
    cv::FileStorage fs(text, cv::FileStorage::READ | cv::FileStorage::MEMORY);
    const cv::FileNode node = fs.getFirstTopLevelNode();
    cv::Mat labels;
    node["class_labels"] >> labels;
    bool labels_ok = labels.total() == std::size_t(m.classes_) && labels.type() == CV_32S;
    for (int i = 0; labels_ok && i < m.classes_; ++i) labels_ok = labels.at<int>(i) == i;
    m.svm_ = cv::ml::SVM::create();
    m.svm_->read(node);
    if (!labels_ok || m.svm_->getVarCount() != int(m.scaler_.offset.size()) ||
        m.svm_->getType() != cv::ml::SVM::C_SVC || m.svm_->getKernelType() != cv::ml::SVM::RBF ||
        m.svm_->getC() != m.c_ || m.svm_->getGamma() != m.gamma_ ||
        m.svm_->getSupportVectors().empty())
      ocv.fail("a model that does not match", expected);
  } catch (const cv::Exception& e) {
    ocv.fail("text OpenCV cannot read (" + e.err + ")", expected);
  }
  return m;
}

}  // namespace raysense::recognition
