// A-ConvNet: parameter counts of the paper's layer table, a tiny seeded training run that must
// beat chance by a wide margin, checkpoint round trip, and class-mismatch errors.
#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>

#include <opencv2/imgproc.hpp>

#include "recognition/cnn/aconvnet.h"
#include "recognition/cnn/predict_job.h"
#include "sim/core/error.h"
#include "sim/core/image_io.h"
#include "sim/core/json_io.h"
#include "sim/core/rng.h"

using namespace raysense::recognition;
using namespace raysense::recognition::cnn;

namespace {
std::vector<std::string> names(int n) {
  std::vector<std::string> v;
  for (int i = 0; i < n; ++i) v.push_back("c" + std::to_string(i));
  return v;
}
// Three shapes within ±10 px of the centre in Gaussian noise: disc, horizontal bar, vertical bar.
ImageDataset shapes(int per_class, uint64_t seed) {
  ImageDataset d{{"disc", "hbar", "vbar"}, {}};
  for (int i = 0; i < 3 * per_class; ++i) {
    raysense::core::CounterRng rng(seed,
                                   {uint64_t(raysense::core::Purpose::kTraining), uint64_t(i)});
    cv::Mat img(kInputPx, kInputPx, CV_32F);
    for (int r = 0; r < kInputPx; ++r)
      for (int c = 0; c < kInputPx; ++c) img.at<float>(r, c) = float(0.1 * rng.normal());
    const int label = i % 3;
    const cv::Point centre(34 + int(rng.uniform() * 20), 34 + int(rng.uniform() * 20));
    if (label == 0) cv::circle(img, centre, 9, cv::Scalar(1.0), -1);
    if (label == 1)
      cv::rectangle(img, centre - cv::Point(18, 3), centre + cv::Point(18, 3), cv::Scalar(1.0), -1);
    if (label == 2)
      cv::rectangle(img, centre - cv::Point(3, 18), centre + cv::Point(3, 18), cv::Scalar(1.0), -1);
    d.samples.push_back({img, label, "synthetic"});
  }
  return d;
}
// SGD at 10× the thesis learning rate with patience 3, for the tiny synthetic sets above.
TrainConfig tiny_config(int batch, int max_epochs, uint64_t seed, int threads) {
  TrainConfig cfg;
  cfg.batch_size = batch;
  cfg.learning_rate = 0.01;
  cfg.max_epochs = max_epochs;
  cfg.patience_epochs = 3;
  cfg.seed = seed;
  cfg.threads = threads;
  return cfg;
}
}  // namespace

TEST_CASE("A-ConvNet parameter counts match the layer table", "[cnn]") {
  CHECK(AConvNet(names(6)).parameter_count() == 298886);
  CHECK(AConvNet(names(10)).parameter_count() == 303498);
  const auto p =
      AConvNet(names(6)).predict({cv::Mat(kInputPx, kInputPx, CV_32F, cv::Scalar(0.5f))});
  REQUIRE(p.size() == 1);
  REQUIRE(p[0].size() == 6);
  double sum = 0;
  for (float v : p[0]) sum += v;
  CHECK(sum == Approx(1.0).epsilon(1e-5));  // softmax output, float32
}

TEST_CASE("A-ConvNet tiny training run beats chance, and checkpoint reloads exactly", "[cnn]") {
  ImageDataset train = shapes(30, 1), val = shapes(10, 2);
  AConvNet net(train.class_names);
  // Small batches and 10× the thesis learning rate so ≤ 45 SGD steps suffice (measured: val
  // accuracy 0.97 after 3 epochs); the thesis settings target far larger sets.
  const TrainConfig cfg = tiny_config(10, 4, 3, 2);
  const auto t0 = std::chrono::steady_clock::now();
  const TrainReport rep = net.train(train, val, cfg, [](const EpochStats& s) {
    WARN("epoch " << s.epoch << " loss " << s.train_loss << " val acc " << s.validation_accuracy);
  });
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  WARN("tiny run: " << rep.epochs.size() << " epochs, best val acc " << rep.best_validation_accuracy
                    << ", " << rep.images_per_second << " img/s, " << secs << " s");
  // Chance is 1/3; 0.8 on 30 validation images is > 5σ above chance (binomial σ ≈ 0.086).
  CHECK(rep.best_validation_accuracy >= 0.8);
  CHECK(net.accuracy(val) == Approx(rep.best_validation_accuracy));  // best weights restored
  const std::string dir = std::string(RAYSENSE_BINARY_DIR) + "/test_out/recognition_cnn";
  std::filesystem::create_directories(dir);
  net.save(dir + "/model.pt");
  const AConvNet back = AConvNet::load(dir + "/model.pt");
  CHECK(back.class_names() == net.class_names());
  std::vector<cv::Mat> imgs;
  for (int i = 0; i < 10; ++i) imgs.push_back(val.samples[i].image);
  CHECK(back.predict(imgs) == net.predict(imgs));  // bit-identical after reload
}

TEST_CASE("predict job: scores, labels and confusion matrix of a crops folder", "[cnn][predict]") {
  namespace fs = std::filesystem;
  const ImageDataset train = shapes(30, 1), val = shapes(10, 2);
  AConvNet net(train.class_names);
  net.train(train, val, tiny_config(10, 3, 3, 2));
  const fs::path dir = fs::path(RAYSENSE_BINARY_DIR) / "test_out" / "recognition_cnn_predict";
  fs::remove_all(dir);
  const std::string model = (dir / "model.pt").string();
  fs::create_directories(dir);
  net.save(model);
  // 8-bit PNG crops: labelled (one folder per class) and the same images unlabelled.
  const ImageDataset test = shapes(4, 9);
  for (std::size_t i = 0; i < test.samples.size(); ++i) {
    cv::Mat u8;
    test.samples[i].image.convertTo(u8, CV_8U, 255.0);  // saturates to [0, 255]
    const std::string cls = test.class_names[test.samples[i].label];
    fs::create_directories(dir / "labelled" / cls);
    fs::create_directories(dir / "flat");
    raysense::core::write_png((dir / "labelled" / cls / (std::to_string(i) + ".png")).string(), u8);
    raysense::core::write_png((dir / "flat" / (cls + std::to_string(i) + ".png")).string(), u8);
  }
  const PredictResult r = run_predict_job(model, (dir / "labelled").string());
  REQUIRE(r.labelled);
  REQUIRE(r.predictions.size() == 12);
  // Reference: the same files through load_image_folder and net.predict, counted by hand.
  const ImageDataset back = load_image_folder((dir / "labelled").string(), kInputPx);
  std::vector<cv::Mat> imgs;
  for (const auto& smp : back.samples) imgs.push_back(smp.image);
  const auto ref = net.predict(imgs);
  long counts[3][3] = {};
  long correct = 0;
  for (std::size_t i = 0; i < back.samples.size(); ++i) {
    int best = 0;
    for (int c = 1; c < 3; ++c) best = ref[i][c] > ref[i][best] ? c : best;
    ++counts[back.samples[i].label][best];
    correct += best == back.samples[i].label;
    const auto& p = r.predictions[i];  // both sorted by path
    CHECK(p.source == back.samples[i].source);
    CHECK(p.truth == back.samples[i].label);  // folder classes are the model's, same order
    CHECK(p.predicted == best);
    CHECK(p.scores == ref[i]);  // same inputs, same network: bit-identical
  }
  for (int t = 0; t < 3; ++t)
    for (int p = 0; p < 3; ++p) CHECK(r.confusion[t][p] == counts[t][p]);
  CHECK(r.accuracy == Approx(correct / 12.0));
  // JSON round trip.
  write_predictions((dir / "pred.json").string(), model, r);
  const auto j = raysense::core::load_json_file((dir / "pred.json").string());
  CHECK(j.at("confusion").at("matrix").get<std::vector<std::vector<long>>>() == r.confusion);
  CHECK(j.at("predictions").size() == 12);
  CHECK(j.at("accuracy").get<double>() == r.accuracy);
  // Unlabelled folder: predictions only.
  const PredictResult f = run_predict_job(model, (dir / "flat").string());
  CHECK_FALSE(f.labelled);
  CHECK(f.predictions.size() == 12);
  CHECK(f.confusion.empty());
  CHECK_FALSE(r.centre_cropped);  // no training report next to the model: whole image resized
  // A model whose training report says --sda saw 88 px centre crops of 128 px images: predict
  // must feed it the same crops (reference: load at 128 px, centre_crop, net.predict).
  raysense::core::write_json_file(model + ".json", {{"config", {{"sda", true}}}});
  const PredictResult c = run_predict_job(model, (dir / "labelled").string());
  CHECK(c.centre_cropped);
  const ImageDataset big =
      centre_crop(load_image_folder((dir / "labelled").string(), 128), kInputPx);
  std::vector<cv::Mat> crops;
  for (const auto& smp : big.samples) crops.push_back(smp.image);
  const auto ref_crops = net.predict(crops);
  REQUIRE(c.predictions.size() == ref_crops.size());
  for (std::size_t i = 0; i < ref_crops.size(); ++i) CHECK(c.predictions[i].scores == ref_crops[i]);
  fs::remove(model + ".json");
  // A class folder the model does not know is an InputError naming it.
  fs::create_directories(dir / "labelled" / "tank");
  fs::copy_file(dir / "flat" / "disc0.png", dir / "labelled" / "tank" / "0.png");
  CHECK_THROWS_AS(run_predict_job(model, (dir / "labelled").string()), raysense::InputError);
}

TEST_CASE("A-ConvNet input errors", "[cnn][errors]") {
  AConvNet net(names(3));
  ImageDataset d = shapes(2, 5);  // classes disc/hbar/vbar ≠ c0/c1/c2
  CHECK_THROWS_AS(net.train(d, d, {}), raysense::InputError);
  CHECK_THROWS_AS(AConvNet(names(1)), raysense::InputError);
  const std::string dir = std::string(RAYSENSE_BINARY_DIR) + "/test_out/recognition_cnn";
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/garbage.pt") << "not a model";
  CHECK_THROWS_AS(AConvNet::load(dir + "/garbage.pt"), raysense::InputError);
  CHECK_THROWS_AS(AConvNet::load(dir + "/missing.pt"), raysense::InputError);
}

TEST_CASE("A-ConvNet training resumes from its per-epoch checkpoint bit-identically",
          "[cnn][checkpoint]") {
  const ImageDataset train = shapes(12, 7), val = shapes(4, 8);
  // One thread: LibTorch's CPU kernels are then deterministic run to run.
  const TrainConfig cfg = tiny_config(12, 3, 5, 1);
  std::vector<cv::Mat> imgs;
  for (const auto& s : val.samples) imgs.push_back(s.image);
  // Reference: three epochs without interruption.
  AConvNet whole(train.class_names);
  const TrainReport ref = whole.train(train, val, cfg);
  const std::string dir = std::string(RAYSENSE_BINARY_DIR) + "/test_out/recognition_cnn";
  std::filesystem::create_directories(dir);
  TrainConfig ck = cfg;
  ck.checkpoint_path = dir + "/resume.ckpt";
  std::filesystem::remove(ck.checkpoint_path);
  // "Killed" after epoch 1: a run limited to one epoch leaves the checkpoint behind.
  ck.max_epochs = 1;
  AConvNet first(train.class_names);
  CHECK(first.train(train, val, ck).epochs.size() == 1);
  REQUIRE(std::filesystem::exists(ck.checkpoint_path));
  // A different run must not silently continue it.
  TrainConfig other = ck;
  other.seed = 6;
  other.max_epochs = 3;
  AConvNet wrong(train.class_names);
  CHECK_THROWS_AS(wrong.train(train, val, other), raysense::InputError);
  // Resumed: epochs 2 and 3 continue from the saved weights, optimizer momentum and RNG state.
  ck.max_epochs = 3;
  AConvNet resumed(train.class_names);
  const TrainReport rep = resumed.train(train, val, ck);
  CHECK(rep.resumed_after_epoch == 1);
  REQUIRE(rep.epochs.size() == ref.epochs.size());
  for (std::size_t i = 0; i < rep.epochs.size(); ++i) {
    CHECK(rep.epochs[i].train_loss == ref.epochs[i].train_loss);  // exact: same arithmetic
    CHECK(rep.epochs[i].validation_accuracy == ref.epochs[i].validation_accuracy);
  }
  CHECK(rep.best_epoch == ref.best_epoch);
  CHECK(resumed.predict(imgs) == whole.predict(imgs));
  // A checkpoint that is not one is an InputError naming it.
  std::ofstream(ck.checkpoint_path, std::ios::trunc) << "garbage";
  AConvNet broken(train.class_names);
  CHECK_THROWS_AS(broken.train(train, val, ck), raysense::InputError);
  std::filesystem::remove(ck.checkpoint_path);
}

TEST_CASE("TrainConfig rejects non-finite and out-of-range hyper-parameters", "[cnn][errors]") {
  const ImageDataset d = shapes(2, 9);
  for (auto mutate : std::vector<void (*)(TrainConfig&)>{
           [](TrainConfig& c) { c.learning_rate = -1; },
           [](TrainConfig& c) { c.learning_rate = std::nan(""); },
           [](TrainConfig& c) { c.max_epochs = 0; }, [](TrainConfig& c) { c.batch_size = 0; },
           [](TrainConfig& c) { c.momentum = 1.0; }}) {
    TrainConfig c;
    mutate(c);
    CHECK_THROWS_AS(c.check(), raysense::InputError);
    AConvNet net(d.class_names);
    CHECK_THROWS_AS(net.train(d, d, c), raysense::InputError);  // before LibTorch sees it
  }
  CHECK_NOTHROW(TrainConfig{}.check());
}

// Hidden benchmark (run explicitly: test_recognition_cnn "[.bench]"): A-ConvNet training
// throughput with the thesis settings (batch 100, SGD lr 0.001, momentum 0.9) on 2 threads.
// Figures go to bench/README.md, section "Recognition".
TEST_CASE("A-ConvNet training throughput", "[.bench][cnn]") {
  const ImageDataset train = shapes(100, 11);  // 300 images = 3 batches of 100
  AConvNet net(train.class_names);
  TrainConfig cfg;  // thesis defaults: batch 100, lr 0.001, momentum 0.9
  cfg.max_epochs = 3;
  cfg.threads = 2;
  const TrainReport rep = net.train(train, ImageDataset{train.class_names, {}}, cfg);
  for (const auto& e : rep.epochs)
    WARN("epoch " << e.epoch << ": " << e.images_per_second << " images/s");
  WARN("A-ConvNet training, batch 100, 2 threads: " << rep.images_per_second << " images/s");
}
