// `raysense train svm` / `raysense predict --svm` end to end (thesis appendix A classifier) on
// synthetic crops whose classes are separable by construction: a filled disc (eccentricity ≈ 0,
// Euler number 1), a bar 6-8 × 36-48 px at a random angle (eccentricity > 0.97) and a ring
// (Euler number 0, solidity ≈ 0.7). Grey 200 on a N(40, 10) background with threshold 128: the
// background reaches the threshold with probability Φ(−8.8) ≈ 1e−18, so each region is exactly
// the drawn shape and a margin classifier on these features must get every crop right.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include <opencv2/imgproc.hpp>

#include "sim/core/image_io.h"
#include "sim/core/json_io.h"
#include "sim/core/rng.h"
#include "test_cli_common.h"

using namespace clitest;

namespace {

const char* kClasses[] = {"bar", "disc", "ring"};

cv::Mat shape_crop(int cls, uint64_t seed, int index, int size_px = 64) {
  raysense::core::CounterRng rng(
      seed, {uint64_t(raysense::core::Purpose::kGeneric), uint64_t(cls), uint64_t(index)});
  cv::Mat img(size_px, size_px, CV_8U);
  for (int r = 0; r < size_px; ++r)
    for (int c = 0; c < size_px; ++c)
      img.at<uint8_t>(r, c) = cv::saturate_cast<uint8_t>(40 + 10 * rng.normal());
  const cv::Point2f centre(size_px / 2.0f + float(rng.uniform() * 6 - 3),
                           size_px / 2.0f + float(rng.uniform() * 6 - 3));
  const cv::Scalar grey(200);
  if (cls == 0) {
    const cv::RotatedRect bar(
        centre, cv::Size2f(36 + float(rng.uniform() * 12), 6 + float(rng.uniform() * 2)),
        float(rng.uniform() * 180));
    cv::Point2f p[4];
    bar.points(p);
    std::vector<cv::Point> poly;
    for (const auto& q : p) poly.emplace_back(int(std::lround(q.x)), int(std::lround(q.y)));
    cv::fillConvexPoly(img, poly, grey);
  } else if (cls == 1) {
    cv::circle(img, centre, 10 + int(rng.uniform() * 4), grey, -1);
  } else {
    cv::circle(img, centre, 17 + int(rng.uniform() * 3), grey, -1);
    cv::circle(img, centre, 9 + int(rng.uniform() * 2), cv::Scalar(40), -1);
  }
  return img;
}

// DIR/<class>/NN.png, `per_class` crops of each class.
void write_set(const fs::path& dir, int per_class, uint64_t seed, int size_px = 64) {
  for (int c = 0; c < 3; ++c) {
    fs::create_directories(dir / kClasses[c]);
    for (int i = 0; i < per_class; ++i)
      raysense::core::write_png((dir / kClasses[c] / (std::to_string(i) + ".png")).string(),
                                shape_crop(c, seed, i, size_px));
  }
}

raysense::core::Json load(const fs::path& p) { return raysense::core::load_json_file(p.string()); }

}  // namespace

TEST_CASE("train svm -> model reloads -> predict --svm: confusion matrix, accuracy", "[cli][svm]") {
  TempDir t("svm");
  write_set(t / "train", 10, 1);
  write_set(t / "test", 8, 2);
  const fs::path model = t / "model.json", pred = t / "pred.json";
  RunResult r = run_raysense("train svm --data " + sh_quote((t / "train").string()) +
                             " --threshold 128 --folds 5 --seed 3 -o " + sh_quote(model.string()));
  INFO(r.out << r.err);
  REQUIRE(r.status == 0);
  CHECK(contains(r.out, "30 crops, 3 classes"));
  const auto m = load(model);
  CHECK(m["format"] == "raysense-svm-model");
  CHECK(m["classes"] == raysense::core::Json({"bar", "disc", "ring"}));
  CHECK(m["features"]["crop_px"] == raysense::core::Json({64, 64}));
  CHECK(m["training"]["cv_accuracy"].get<double>() == 1.0);  // separable: CV must be perfect too
  CHECK(tmp_files_under(t.path()).empty());

  r = run_raysense("predict --svm " + sh_quote(model.string()) + " " +
                   sh_quote((t / "test").string()) + " -o " + sh_quote(pred.string()));
  INFO(r.out << r.err);
  REQUIRE(r.status == 0);
  CHECK(contains(r.out, "24 image(s), accuracy 1.0000"));
  CHECK(contains(r.out, "truth \\ predicted bar disc ring"));
  const auto p = load(pred);
  CHECK(p["accuracy"].get<double>() == 1.0);
  CHECK(p["confusion"]["matrix"] ==
        raysense::core::Json({{8, 0, 0}, {0, 8, 0}, {0, 0, 8}}));  // independent: 8 per class
  REQUIRE(p["predictions"].size() == 24);
  for (const auto& e : p["predictions"]) {
    CHECK(e["class"] == e["truth"]);
    // Vote shares: the winner of all K−1 = 2 pairwise votes has share 1 and is the class.
    CHECK(e["scores"][e["class"].get<std::string>()].get<double>() == 1.0);
  }

  // An unlabelled folder: the same crops, the same classes, no confusion matrix.
  fs::create_directories(t / "flat");
  for (const char* c : kClasses)
    for (int i = 0; i < 8; ++i)
      fs::copy_file(t / "test" / c / (std::to_string(i) + ".png"),
                    t / "flat" / (std::string(c) + "_" + std::to_string(i) + ".png"));
  r = run_raysense("-q predict --svm " + sh_quote(model.string()) + " " +
                   sh_quote((t / "flat").string()) + " -o " + sh_quote((t / "flat.json").string()));
  REQUIRE(r.status == 0);
  const auto f = load(t / "flat.json");
  CHECK_FALSE(f.contains("confusion"));
  for (const auto& e : f["predictions"]) {
    const std::string img = fs::path(e["image"].get<std::string>()).filename().string();
    CHECK(starts_with(img, e["class"].get<std::string>() + "_"));
  }

  // Same seed: the same model (the run record aside) and byte-identical predictions.
  const fs::path model2 = t / "model2.json", pred2 = t / "pred2.json";
  r = run_raysense("-q train svm --data " + sh_quote((t / "train").string()) +
                   " --threshold 128 --folds 5 --seed 3 -o " + sh_quote(model2.string()));
  REQUIRE(r.status == 0);
  const auto m2 = load(model2);
  CHECK(m2["svm"] == m["svm"]);
  CHECK(m2["training"]["grid_c_gamma_cv_accuracy"] == m["training"]["grid_c_gamma_cv_accuracy"]);
  r = run_raysense("-q predict --svm " + sh_quote(model2.string()) + " " +
                   sh_quote((t / "test").string()) + " -o " + sh_quote(pred2.string()));
  REQUIRE(r.status == 0);
  auto p2 = load(pred2);
  p2["model"] = p["model"];
  CHECK(p2 == p);
}

TEST_CASE("train svm --leave-one-out and explicit C/gamma", "[cli][svm]") {
  TempDir t("svm_loo");
  write_set(t / "a", 4, 5);
  const fs::path model = t / "m.json";
  const RunResult r =
      run_raysense("train svm --data " + sh_quote((t / "a").string()) +
                   " --leave-one-out --c 10 --gamma 0.5 -o " + sh_quote(model.string()));
  INFO(r.out << r.err);
  REQUIRE(r.status == 0);
  CHECK(contains(r.out, "leave-one-out accuracy"));
  const auto m = load(model);
  CHECK(m["training"]["folds"] == "leave-one-out");
  CHECK(m["svm"]["c"].get<double>() == 10.0);
  CHECK(m["svm"]["gamma"].get<double>() == 0.5);
  CHECK(m["training"]["grid_c_gamma_cv_accuracy"].size() == 1);
  long total = 0;  // the LOO confusion matrix holds every crop once
  for (const auto& row : m["training"]["cv_confusion"]["matrix"])
    for (const auto& n : row) total += n.get<long>();
  CHECK(total == 12);
}

TEST_CASE("train svm / predict --svm run without raysense-learn (no LibTorch needed)",
          "[cli][svm]") {
  // A copy of `raysense` alone: a command dispatched to LibTorch's raysense-learn would fail
  // with "expected the learning executable next to raysense" (exit 1).
  TempDir t("svm_alone");
  write_set(t / "d", 3, 7);
  fs::copy_file(RAYSENSE_EXE, t / "raysense");
  const std::string exe = sh_quote((t / "raysense").string());
  const std::string model = sh_quote((t / "m.json").string());
  int rc = std::system((exe + " -q train svm --data " + sh_quote((t / "d").string()) +
                        " --folds 3 -o " + model + " >/dev/null 2>&1")
                           .c_str());
  CHECK(WEXITSTATUS(rc) == 0);
  rc = std::system((exe + " -q predict --svm " + model + " " + sh_quote((t / "d").string()) +
                    " -o " + sh_quote((t / "p.json").string()) + " >/dev/null 2>&1")
                       .c_str());
  CHECK(WEXITSTATUS(rc) == 0);
  CHECK(fs::exists(t / "p.json"));
}

TEST_CASE("train svm / predict --svm: bad input is exit 2 with nothing written", "[cli][svm]") {
  TempDir t("svm_bad");
  write_set(t / "ok", 3, 9);
  write_set(t / "big", 3, 9, 80);  // other crop size
  fs::create_directories(t / "one" / "disc");
  fs::copy_file(t / "ok" / "disc" / "0.png", t / "one" / "disc" / "0.png");
  fs::create_directories(t / "mixed" / "disc");
  fs::create_directories(t / "mixed" / "bar");
  fs::copy_file(t / "ok" / "disc" / "0.png", t / "mixed" / "disc" / "0.png");
  fs::copy_file(t / "big" / "bar" / "0.png", t / "mixed" / "bar" / "0.png");
  fs::create_directories(t / "other" / "cone");
  fs::copy_file(t / "ok" / "disc" / "0.png", t / "other" / "cone" / "0.png");
  fs::create_directories(t / "rgb" / "disc");
  cv::Mat rgb(64, 64, CV_8UC3, cv::Scalar(200, 10, 10));
  raysense::core::write_png((t / "rgb" / "disc" / "0.png").string(), rgb);
  const std::string T = t.path().string();
  REQUIRE(run_raysense("-q train svm --data " + sh_quote(T + "/ok") + " --folds 3 -o " +
                       sh_quote(T + "/model.json"))
              .status == 0);
  // Damaged models: the OpenCV text, the feature list, the format name.
  auto m = raysense::core::load_json_file(T + "/model.json");
  auto bad = m;
  bad["svm"]["opencv"] = "%YAML:1.0\nnot: a model\n";
  write_text(t / "bad_opencv.json", bad.dump());
  bad = m;
  bad["features"]["names"][3] = "roundness";
  write_text(t / "bad_names.json", bad.dump());
  bad = m;
  bad["format"] = "something-else";
  write_text(t / "bad_format.json", bad.dump());
  bad = m;
  bad["svm"]["gamma"] = 123.0;  // no longer the OpenCV model's
  write_text(t / "bad_gamma.json", bad.dump());
  write_text(t / "syntax.json", "{\"format\": ");

  TempDir out("svm_bad_out");
  const std::string O = out.path().string();
  const std::string ok = sh_quote(T + "/ok"), model = sh_quote(T + "/model.json");
  struct Case {
    const char* what;
    std::string args;
  };
  const std::vector<Case> cases = {
      {"one class", "train svm --data " + sh_quote(T + "/one") + " -o " + O + "/m.json"},
      {"crops of two sizes", "train svm --data " + sh_quote(T + "/mixed") + " -o " + O + "/m.json"},
      {"missing data folder", "train svm --data " + sh_quote(T + "/nope") + " -o " + O + "/m.json"},
      {"RGB crop", "train svm --data " + sh_quote(T + "/rgb") + " " + ok + " -o " + O + "/m.json"},
      {"--threshold 300", "train svm --data " + ok + " --threshold 300 -o " + O + "/m.json"},
      {"--threshold nan", "train svm --data " + ok + " --threshold nan -o " + O + "/m.json"},
      {"--folds 1", "train svm --data " + ok + " --folds 1 -o " + O + "/m.json"},
      {"--folds 50 > 9 crops", "train svm --data " + ok + " --folds 50 -o " + O + "/m.json"},
      {"--folds with --leave-one-out",
       "train svm --data " + ok + " --folds 3 --leave-one-out -o " + O + "/m.json"},
      {"--c -1", "train svm --data " + ok + " --c -1 -o " + O + "/m.json"},
      {"--gamma 0", "train svm --data " + ok + " --gamma 0 -o " + O + "/m.json"},
      {"--scaling unit", "train svm --data " + ok + " --scaling unit -o " + O + "/m.json"},
      {"-o into a missing folder", "train svm --data " + ok + " -o " + O + "/nodir/m.json"},
      {"predict: damaged OpenCV text",
       "predict --svm " + sh_quote(T + "/bad_opencv.json") + " " + ok + " -o " + O + "/p.json"},
      {"predict: unknown feature name",
       "predict --svm " + sh_quote(T + "/bad_names.json") + " " + ok + " -o " + O + "/p.json"},
      {"predict: not an SVM model",
       "predict --svm " + sh_quote(T + "/bad_format.json") + " " + ok + " -o " + O + "/p.json"},
      {"predict: gamma disagrees with the OpenCV model",
       "predict --svm " + sh_quote(T + "/bad_gamma.json") + " " + ok + " -o " + O + "/p.json"},
      {"predict: JSON syntax",
       "predict --svm " + sh_quote(T + "/syntax.json") + " " + ok + " -o " + O + "/p.json"},
      {"predict: crops of another size",
       "predict --svm " + model + " " + sh_quote(T + "/big") + " -o " + O + "/p.json"},
      {"predict: class folder the model lacks",
       "predict --svm " + model + " " + sh_quote(T + "/other") + " -o " + O + "/p.json"},
      {"predict: two positionals with --svm",
       "predict --svm " + model + " " + model + " " + ok + " -o " + O + "/p.json"},
      {"predict: missing crops folder",
       "predict --svm " + model + " " + sh_quote(T + "/nope") + " -o " + O + "/p.json"},
      {"predict: missing model",
       "predict --svm " + sh_quote(T + "/nope.json") + " " + ok + " -o " + O + "/p.json"},
  };
  for (const auto& c : cases) {
    INFO(c.what << "\n  raysense " << c.args);
    const RunResult r = run_raysense(c.args);
    INFO("stderr: " << r.err);
    CHECK(r.status == 2);
    CHECK(starts_with(r.err, "error: "));
    CHECK(contains(r.err, "found "));
    CHECK(contains(r.err, ", expected "));
    CHECK_FALSE(looks_like_crash(r.err));
    CHECK(files_under(out.path()).empty());
  }
}
