// The centre-heatmap detector on POL-LWIR stacks, end to end through the jobs behind
// `raysense train detector --sensor lwir` and `raysense detect --model`: it overfits a tiny
// synthetic LWIR folder (AP@0.5 > 0.9 on its own frames, scored against the folder's COCO boxes
// as `raysense eval` scores them), a 3-channel model reloads bit-identically with its stack, and
// a model refuses data of another sensor or stack with an InputError.
#include <catch2/catch.hpp>

#include <chrono>
#include <filesystem>

#include <opencv2/imgproc.hpp>

#include "recognition/cnn/centre_detector.h"
#include "recognition/cnn/detector_jobs.h"
#include "recognition/coco_io.h"
#include "recognition/detection_io.h"
#include "recognition/frame_files.h"
#include "recognition/lwir_detection_frames.h"
#include "recognition/lwir_stack_io.h"
#include "sim/core/error.h"
#include "sim/core/image_io.h"
#include "sim/core/rng.h"

using namespace raysense;
using namespace raysense::recognition;
using namespace raysense::recognition::cnn;
namespace fs = std::filesystem;

namespace {
constexpr int kW = 64, kH = 48;  // superpixels (multiples of 16)

// `frames` LWIR frames of a ~300 K background (I ≈ 30 W m⁻² sr⁻¹, noise σ 0.3, DoLP 1 %)
// with 2–3 warmer (I + 3), polarised (DoLP 8 %, φ ≈ vertical) axis-aligned rectangles of
// 10–16 × 6–9 superpixels on a 3 × 2 lattice, written in the render job's layout with COCO boxes.
void write_tiny_lwir(const fs::path& dir, int frames, uint64_t seed) {
  CocoDataset coco;
  coco.categories = {{1, "car", "vehicle"}};
  for (int f = 1; f <= frames; ++f) {
    core::CounterRng rng(seed, {uint64_t(core::Purpose::kTraining), 91, uint64_t(f)});
    cv::Mat I(kH, kW, CV_32F), P(kH, kW, CV_32F), phi(kH, kW, CV_32F);
    for (int r = 0; r < kH; ++r)
      for (int c = 0; c < kW; ++c) {
        I.at<float>(r, c) = float(30 + 0.3 * rng.normal());
        P.at<float>(r, c) = float(std::abs(0.01 + 0.005 * rng.normal()));
        phi.at<float>(r, c) = float((rng.uniform() - 0.5) * M_PI);
      }
    coco.images.push_back({f, frame_file("i0", f, "png"), kW, kH, 0, {}});
    const int count = 2 + int(rng.uniform() * 2);
    for (int k = 0; k < count; ++k) {
      const int cell = (f + 2 * k) % 6;
      const int w = 10 + int(rng.uniform() * 7), h = 6 + int(rng.uniform() * 4);
      const int x = 2 + 21 * (cell % 3) + int(rng.uniform() * 3), y = 3 + 24 * (cell / 3);
      const cv::Rect rect(x, y, w, h);
      I(rect) += 3.0;
      P(rect).setTo(0.08);
      phi(rect).setTo(1.5);
      CocoAnnotation a;
      a.id = (long long)coco.annotations.size() + 1;
      a.image_id = f, a.category_id = 1, a.x = x, a.y = y, a.w = w, a.h = h;
      coco.annotations.push_back(a);
    }
    LwirStackFrame s;
    s.raw_counts = cv::Mat::zeros(2 * kH, 2 * kW, CV_16U);
    for (int a = 0; a < 4; ++a) {
      s.counts[a] = cv::Mat::zeros(kH, kW, CV_16U);
      s.radiance[a] = cv::Mat::zeros(kH, kW, CV_32F);
    }
    cv::Mat Q(kH, kW, CV_32F), U(kH, kW, CV_32F);
    for (int r = 0; r < kH; ++r)
      for (int c = 0; c < kW; ++c) {
        const double i = I.at<float>(r, c), p = P.at<float>(r, c), t = phi.at<float>(r, c);
        Q.at<float>(r, c) = float(i * p * std::cos(2 * t));
        U.at<float>(r, c) = float(i * p * std::sin(2 * t));
      }
    s.stokes = {I, Q, U, P, phi};
    write_lwir_frame(dir.string(), f, s);
  }
  fs::create_directories(dir / "annotations");
  write_coco(lwir_coco_path(dir.string()), coco);
}

TrainDetectorOptions tiny_job(const fs::path& data, const fs::path& out, const char* stack) {
  TrainDetectorOptions o;
  o.sensor = "lwir";
  o.stack = stack;
  o.data_dirs = {data.string()};
  o.output_dir = out.string();
  o.validation_fraction = 0;  // the training frames score the epochs
  o.cfg.batch_size = 4;
  o.cfg.learning_rate = 5e-3;
  o.cfg.max_epochs = 30;  // AP@0.5 = 1 from epoch 21 (seed 3, 1 thread)
  o.cfg.patience_epochs = 30;
  o.cfg.augment = true;  // the LWIR mirror must keep the labels right, or the AP suffers
  o.cfg.seed = 3;
  o.cfg.threads = 1;
  return o;
}

bool same_maps(const CentreMaps& a, const CentreMaps& b) {
  return a.heatmap == b.heatmap && a.offset == b.offset && a.size == b.size && a.angle == b.angle;
}

struct TempDir {
  fs::path path;
  explicit TempDir(const char* name) : path(fs::temp_directory_path() / name) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
};
}  // namespace

TEST_CASE("LWIR detector overfits a tiny synthetic IQU folder, and eval-format AP@0.5 > 0.9",
          "[cnn][lwir_det]") {
  TempDir t("raysense_lwir_overfit");
  write_tiny_lwir(t.path / "seq", 6, 11);
  const auto t0 = std::chrono::steady_clock::now();
  const auto r = run_train_detector_job(tiny_job(t.path / "seq", t.path / "model", "IQU"));
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // Scored as `raysense eval` scores a detect --model file against the folder's COCO boxes.
  const auto det = run_detect_model_job((t.path / "model").string(), (t.path / "seq").string(), {},
                                        0.05, 0.2, 1);
  CHECK(det.spec.stack == "IQU");
  CHECK(det.spec.in_channels == 3);
  write_detections((t.path / "det.json").string(), det.frames, core::Json::object(), false);
  std::vector<int> frames;
  const auto pred = read_detections((t.path / "det.json").string(), &frames);
  const auto gt = coco_ground_truth(read_coco(lwir_coco_path((t.path / "seq").string())), frames);
  std::vector<ScoredBox> p = pred, g = gt;
  for (auto& b : p) b.class_name = "object";
  for (auto& b : g) b.class_name = "object";
  const PrResult pr = evaluate_detections(p, g, 0.5);
  WARN("LWIR overfit: best epoch " << r.report.best_epoch << ", AP@0.5 " << pr.ap_all_point
                                   << " (training report " << r.report.best_validation_ap50 << "), "
                                   << s << " s");
  CHECK(frames.size() == 6);
  CHECK(pr.ap_all_point > 0.9);
  // The job's own validation AP was computed on the same frames with the same decoding; the
  // written boxes go through the RADIATE position/rotation convention and back (1e-6).
  CHECK(pr.ap_all_point == Approx(r.report.best_validation_ap50).margin(1e-6));
  CHECK(s < 60);  // CI budget (the test's own clock, training only)
}

TEST_CASE("LWIR detector: 3-channel model reloads bit-identically with its stack",
          "[cnn][lwir_det]") {
  TempDir t("raysense_lwir_reload");
  write_tiny_lwir(t.path / "seq", 3, 5);
  std::vector<std::string> classes;
  const auto frames =
      load_lwir_detection_frames({(t.path / "seq").string()}, {}, LwirStack::kIPphi, classes);
  CentreDetector::torch_seed(9, 1);
  DetectorSpec spec;
  spec.class_names = classes;
  spec.sensor = "lwir";
  spec.stack = "IPphi";
  spec.in_channels = 3;
  spec.input_px = kW;
  spec.input_height_px = kH;
  spec.downsample = 1;
  CentreDetector d(spec);
  DetectorTrainConfig cfg;
  cfg.batch_size = 3;
  cfg.max_epochs = 2;
  cfg.threads = 1;
  d.train(frames, {}, cfg);
  d.save((t.path / "model.pt").string());
  const CentreDetector r = CentreDetector::load((t.path / "model.pt").string());
  CHECK(r.spec().sensor == "lwir");
  CHECK(r.spec().stack == "IPphi");
  CHECK(r.spec().in_channels == 3);
  CHECK(r.spec().input_height_px == kH);
  for (const auto& f : frames) CHECK(same_maps(d.maps(f.image), r.maps(f.image)));
  // The 3-channel model refuses a 1-channel (I stack) frame.
  std::vector<std::string> c2 = classes;
  const auto i_frames =
      load_lwir_detection_frames({(t.path / "seq").string()}, {}, LwirStack::kI, c2);
  CHECK_THROWS_AS(r.maps(i_frames[0].image), InputError);
}

TEST_CASE("LWIR detector refuses a folder or model of another sensor or stack", "[cnn][lwir_det]") {
  TempDir t("raysense_lwir_mismatch");
  write_tiny_lwir(t.path / "seq", 2, 7);
  auto job = tiny_job(t.path / "seq", t.path / "iqu", "IQU");
  job.cfg.max_epochs = 1;
  run_train_detector_job(job);
  // LWIR model on a RADIATE folder.
  fs::create_directories(t.path / "radar" / "Navtech_Polar");
  try {
    run_detect_model_job((t.path / "iqu").string(), (t.path / "radar").string(), {}, 0.05, 0.2, 1);
    FAIL("an LWIR model ran on a RADIATE folder");
  } catch (const InputError& e) {
    CHECK(e.found() == "a RADIATE (radar) sequence");
  }
  // Radar model on an LWIR folder.
  {
    CentreDetector::torch_seed(1, 1);
    DetectorSpec radar;
    radar.class_names = {"car"};
    fs::create_directories(t.path / "radar_model");
    CentreDetector(radar).save(detector_model_path((t.path / "radar_model").string()));
  }
  try {
    run_detect_model_job((t.path / "radar_model").string(), (t.path / "seq").string(), {}, 0.05,
                         0.2, 1);
    FAIL("a radar model ran on an LWIR folder");
  } catch (const InputError& e) {
    CHECK(e.found() == "an LWIR stack folder");
  }
  // Fine-tuning an IQU model as an I model.
  auto ft = tiny_job(t.path / "seq", t.path / "ft", "I");
  ft.init_from = (t.path / "iqu").string();
  try {
    run_train_detector_job(ft);
    FAIL("fine-tuned an IQU model with --stack I");
  } catch (const InputError& e) {
    CHECK(e.location() == "--init-from");
  }
  // An LWIR folder trained as radar (the forgotten --sensor lwir) and the converse.
  auto as_radar = tiny_job(t.path / "seq", t.path / "r", "");
  as_radar.sensor = "radar";
  try {
    run_train_detector_job(as_radar);
    FAIL("trained a radar model on an LWIR folder");
  } catch (const InputError& e) {
    CHECK(e.location() == "--sensor");
  }
  auto as_lwir = tiny_job(t.path / "radar", t.path / "l", "I");
  try {
    run_train_detector_job(as_lwir);
    FAIL("trained an LWIR model on a RADIATE folder");
  } catch (const InputError& e) {
    CHECK(e.location() == "--sensor");
  }
  // --stack with --sensor radar, and an unknown stack.
  auto bad = tiny_job(t.path / "seq", t.path / "bad", "IQU");
  bad.sensor = "radar";
  CHECK_THROWS_AS(run_train_detector_job(bad), InputError);
  bad.sensor = "lwir";
  bad.stack = "QU";
  CHECK_THROWS_AS(run_train_detector_job(bad), InputError);
  // An LWIR folder whose stokes EXRs lack Q and U (an intensity-only camera): the IQU model
  // names the missing channel and its stack.
  write_tiny_lwir(t.path / "ionly", 1, 8);
  core::write_exr(frame_file((t.path / "ionly" / "stokes").string(), 1, "exr"),
                  {{"I", cv::Mat(kH, kW, CV_32F, cv::Scalar(30))}}, {});
  try {
    run_detect_model_job((t.path / "iqu").string(), (t.path / "ionly").string(), {}, 0.05, 0.2, 1);
    FAIL("an IQU model ran on an I-only folder");
  } catch (const InputError& e) {
    CHECK(e.location() == "channel Q");
    CHECK(e.expected().find("stack IQU") != std::string::npos);
  }
}
