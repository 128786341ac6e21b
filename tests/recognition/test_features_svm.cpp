// Appendix-A region features against closed forms, and the RBF SVM with grid search.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "recognition/features.h"
#include "recognition/svm_classifier.h"
#include "sim/core/error.h"
#include "sim/core/json_io.h"
#include "sim/core/rng.h"

using namespace raysense::recognition;

TEST_CASE("Features of a rectangle", "[features]") {
  cv::Mat mask(40, 60, CV_8U, cv::Scalar(0)), amp(40, 60, CV_32F, cv::Scalar(1.0f));
  mask(cv::Rect(10, 15, 20, 10)).setTo(255);
  amp.at<float>(20, 20) = 9.0f;
  const auto f = region_features(mask, amp);
  CHECK(f.area_px == 200);
  CHECK(f.filled_area_px == 200);
  CHECK(f.convex_area_px == 200);
  CHECK(f.solidity == 1.0);
  CHECK(f.euler_number == 1);
  // regionprops: u_xx = w²/12 for a w-pixel run (discrete variance (w²−1)/12 plus 1/12), so
  // major = 4√(w²/12) = 2w/√3 and minor = 2h/√3; eccentricity = √(1 − (h/w)²).
  CHECK(f.major_axis_px == Approx(40 / std::sqrt(3.0)).epsilon(1e-12));
  CHECK(f.minor_axis_px == Approx(20 / std::sqrt(3.0)).epsilon(1e-12));
  CHECK(f.eccentricity == Approx(std::sqrt(0.75)).epsilon(1e-12));
  CHECK(f.equivalent_diameter_px == Approx(std::sqrt(800 / M_PI)));
  CHECK(f.perimeter_px == Approx(2 * (19 + 9)));  // boundary through pixel centres
  CHECK(f.max_amplitude == 9.0);
  CHECK(f.mean_amplitude == Approx((199 + 9) / 200.0));
}

TEST_CASE("Features of a ring and a disc", "[features]") {
  cv::Mat ring(60, 60, CV_8U, cv::Scalar(0));
  ring(cv::Rect(10, 10, 30, 30)).setTo(255);
  ring(cv::Rect(20, 20, 10, 10)).setTo(0);
  const auto f = region_features(ring, cv::Mat(60, 60, CV_32F, cv::Scalar(1.0f)));
  CHECK(f.area_px == 800);
  CHECK(f.filled_area_px == 900);
  CHECK(f.convex_area_px == 900);
  CHECK(f.solidity == Approx(800.0 / 900.0));
  CHECK(f.euler_number == 0);  // one object, one hole
  cv::Mat two = ring.clone();
  two(cv::Rect(50, 50, 5, 5)).setTo(255);
  CHECK(region_features(two, cv::Mat(60, 60, CV_32F, cv::Scalar(1.0f))).euler_number == 1);
  cv::Mat disc(101, 101, CV_8U, cv::Scalar(0));
  cv::circle(disc, {50, 50}, 40, cv::Scalar(255), -1);
  const auto d = region_features(disc, cv::Mat(101, 101, CV_32F, cv::Scalar(1.0f)));
  CHECK(d.eccentricity < 0.05);  // pixelated circle: exact symmetry gives 0 up to rounding
  CHECK(d.major_axis_px == Approx(80).epsilon(0.01));  // continuous disc: 2R; pixelation < 1 %
  CHECK(d.solidity > 0.97);
}

TEST_CASE("RBF SVM with scaled features and grid search", "[svm]") {
  // Two classes separated along a feature whose scale is 1000× the others: without
  // scaling the RBF distance would be dominated by it.
  raysense::core::CounterRng rng(3, {5});
  std::vector<std::vector<double>> x, xt;
  std::vector<int> y, yt;
  for (int i = 0; i < 160; ++i) {
    const int cls = i % 2;
    const std::vector<double> f{1000.0 * rng.normal(), cls * 3.0 + rng.normal(), rng.normal()};
    (i < 120 ? x : xt).push_back(f);
    (i < 120 ? y : yt).push_back(cls);
  }
  SvmClassifier svm;
  SvmConfig cfg;
  cfg.folds = 4;
  svm.train(x, y, cfg);
  // Bayes error for means 3σ apart is Φ(−1.5) = 6.7 %: expect ≥ 85 % on both.
  CHECK(svm.cv_accuracy() > 0.85);
  long ok = 0;
  for (std::size_t i = 0; i < xt.size(); ++i) ok += svm.predict(xt[i]) == yt[i];
  CHECK(double(ok) / xt.size() > 0.85);
  // Same seed → same grid choice.
  SvmClassifier again;
  again.train(x, y, cfg);
  CHECK(again.best_c() == svm.best_c());
  CHECK(again.best_gamma() == svm.best_gamma());
}

TEST_CASE("Crop features: global threshold and speck removal", "[features]") {
  cv::Mat crop(50, 50, CV_32F, cv::Scalar(40.0f));
  crop(cv::Rect(10, 10, 12, 8)).setTo(200.0f);
  crop.at<float>(40, 40) = 250.0f;  // a one-pixel speck above the threshold
  CropFeatureConfig cfg;
  cfg.threshold_grey = 128;
  RegionFeatures f = crop_features(crop, cfg);
  CHECK(f.area_px == 12 * 8 + 1);
  CHECK(f.euler_number == 2);  // two 8-connected objects, no holes
  CHECK(f.max_amplitude == 250.0);
  cfg.min_component_px = 2;
  f = crop_features(crop, cfg);
  CHECK(f.area_px == 96);
  CHECK(f.max_amplitude == 200.0);
  CHECK(f.mean_amplitude == 200.0);
  cfg.threshold_grey = 255;  // nothing above: all-zero features, no failure
  CHECK(crop_features(crop, cfg).values() == std::vector<double>(RegionFeatures::kCount, 0.0));
}

TEST_CASE("Feature scaling: min-max to [0, 1] (thesis) and z-scores", "[svm]") {
  const std::vector<std::vector<double>> x{{1, 5, 7}, {3, 5, -1}, {2, 5, 3}};
  FeatureScaler mm{FeatureScaling::kMinMax, {}, {}};
  mm.fit(x);
  CHECK(mm.apply({1, 5, 7}) == std::vector<double>{0, 0, 1});
  CHECK(mm.apply({3, 5, -1}) == std::vector<double>{1, 0, 0});
  CHECK(mm.apply({2, 9, 3})[0] == 0.5);
  CHECK(mm.apply({2, 9, 3})[1] == 4.0);  // constant feature: scale 1, offset its value
  FeatureScaler z{FeatureScaling::kZScore, {}, {}};
  z.fit(x);
  CHECK(z.offset[0] == Approx(2.0));
  CHECK(z.scale[0] == Approx(std::sqrt(2.0 / 3.0)));  // population standard deviation
  CHECK(log2_grid(-5, 15, 2).size() == 11);           // LibSVM grid.py: C 2^-5 ... 2^15
  CHECK(log2_grid(-15, 3, 2).size() == 10);           // γ 2^-15 ... 2^3
  CHECK(log2_grid(-15, 3, 2).back() == 8.0);
}

namespace {
// Three Gaussian blobs in 4 features, 2σ apart in the first two: overlapping, so the decision
// functions take a range of values (a test of the vote replica near the boundaries too).
void blobs(uint64_t seed, int n, std::vector<std::vector<double>>& x, std::vector<int>& y) {
  raysense::core::CounterRng rng(seed, {7});
  for (int i = 0; i < n; ++i) {
    const int c = i % 3;
    x.push_back({2.0 * (c == 1) + rng.normal(), 2.0 * (c == 2) + rng.normal(), rng.normal(),
                 100 * rng.normal()});
    y.push_back(c);
  }
}
}  // namespace

TEST_CASE("SVM: vote shares follow OpenCV's prediction, and JSON round trip predicts identically",
          "[svm]") {
  std::vector<std::vector<double>> x, xt;
  std::vector<int> y, yt;
  blobs(1, 90, x, y);
  blobs(2, 300, xt, yt);
  SvmConfig cfg;
  cfg.folds = 3;
  SvmClassifier svm;
  svm.train(x, y, cfg);
  CHECK(svm.grid().size() == cfg.c_grid.size() * cfg.gamma_grid.size());
  CHECK(svm.cv_predictions().size() == x.size());
  const raysense::core::Json j = svm.to_json();
  // Through text, as the model file stores it.
  const raysense::core::Json back_doc = raysense::core::Json::parse(j.dump());
  const SvmClassifier back =
      SvmClassifier::from_json(raysense::core::JsonView(back_doc, "model.json", "/svm"));
  CHECK(back.best_c() == svm.best_c());
  CHECK(back.best_gamma() == svm.best_gamma());
  long agree = 0;
  for (const auto& f : xt) {
    const auto v = svm.vote_shares(f);
    const int arg = int(std::max_element(v.begin(), v.end()) - v.begin());
    agree += arg == svm.predict(f);
    CHECK(back.predict(f) == svm.predict(f));
    CHECK(back.vote_shares(f) == v);
  }
  CHECK(agree == long(xt.size()));
}

TEST_CASE("SVM: leave-one-out, and bad settings and damaged JSON are InputErrors", "[svm]") {
  std::vector<std::vector<double>> x;
  std::vector<int> y;
  blobs(3, 30, x, y);
  SvmConfig cfg;
  cfg.folds = 0;
  cfg.c_grid = {1};
  cfg.gamma_grid = {0.5};
  SvmClassifier svm;
  svm.train(x, y, cfg);
  // Leave-one-out by hand: a fresh fit without sample i must give the same held-out answer.
  for (std::size_t i : {std::size_t(0), std::size_t(17)}) {
    std::vector<std::vector<double>> xi;
    std::vector<int> yi;
    for (std::size_t k = 0; k < x.size(); ++k)
      if (k != i) xi.push_back(x[k]), yi.push_back(y[k]);
    SvmConfig one = cfg;
    one.folds = 2;
    SvmClassifier alone;
    alone.train(xi, yi, one);  // the refit on all of xi is what LOO's fold i trained
    CHECK(alone.predict(x[i]) == svm.cv_predictions()[i]);
  }
  cfg.folds = 1;
  CHECK_THROWS_AS(svm.train(x, y, cfg), raysense::InputError);
  cfg.folds = 31;
  CHECK_THROWS_AS(svm.train(x, y, cfg), raysense::InputError);
  cfg.folds = 3;
  std::vector<int> gap = y;
  for (auto& v : gap) v = v == 2 ? 3 : v;  // labels 0, 1, 3: class 2 missing
  CHECK_THROWS_AS(svm.train(x, gap, cfg), raysense::InputError);
  auto j = svm.to_json();
  j["scaling"]["scale"][0] = 0.0;
  CHECK_THROWS_AS(SvmClassifier::from_json(raysense::core::JsonView(j, "m.json", "/svm")),
                  raysense::InputError);
  j = svm.to_json();
  j["classes"] = 4;
  CHECK_THROWS_AS(SvmClassifier::from_json(raysense::core::JsonView(j, "m.json", "/svm")),
                  raysense::InputError);
  j = svm.to_json();
  j["opencv"] = "garbage";
  CHECK_THROWS_AS(SvmClassifier::from_json(raysense::core::JsonView(j, "m.json", "/svm")),
                  raysense::InputError);
}
