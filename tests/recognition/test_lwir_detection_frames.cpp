// POL-LWIR detector input (recognition/lwir_detection_frames.h): each stack's channels against
// values computed independently from the scene's (I, P, φ) rather than from the Q, U the code
// divides; the mirror augmentation against the Stokes images of the mirrored scene; the folder
// loader and the COCO ground truth against the boxes written.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>

#include "recognition/coco_io.h"
#include "recognition/detection_io.h"
#include "recognition/frame_files.h"
#include "recognition/lwir_detection_frames.h"
#include "recognition/lwir_stack_io.h"
#include "sim/core/error.h"
#include "sim/core/image_io.h"

using namespace raysense;
using namespace raysense::recognition;
namespace fs = std::filesystem;

namespace {
// A scene as (I, P, φ) per pixel; Stokes Q = I P cos 2φ, U = I P sin 2φ (the sensor's
// convention, sim/core/stokes.h: φ from the image horizontal).
struct PolScene {
  cv::Mat I, P, phi;
};
PolScene scene(int w, int h) {
  PolScene s{cv::Mat(h, w, CV_32F), cv::Mat(h, w, CV_32F), cv::Mat(h, w, CV_32F)};
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c) {
      s.I.at<float>(r, c) = float(30 + 0.1 * c + 0.05 * r * r);
      s.P.at<float>(r, c) = float(0.01 + 0.002 * ((r * 7 + c * 3) % 40));
      // Spans (−π/2, π/2], including both sides of the ±π/2 wrap.
      s.phi.at<float>(r, c) = float(-M_PI / 2 + M_PI * (((r * 13 + c * 5) % 97) + 0.5) / 97);
    }
  return s;
}
core::StokesImages stokes_of(const PolScene& s) {
  core::StokesImages st{s.I.clone(), s.I.clone(), s.I.clone(), s.P.clone(), s.phi.clone()};
  for (int r = 0; r < s.I.rows; ++r)
    for (int c = 0; c < s.I.cols; ++c) {
      const double i = s.I.at<float>(r, c), p = s.P.at<float>(r, c), f = s.phi.at<float>(r, c);
      st.Q.at<float>(r, c) = float(i * p * std::cos(2 * f));
      st.U.at<float>(r, c) = float(i * p * std::sin(2 * f));
    }
  return st;
}
PolScene mirrored(const PolScene& s) {  // x → W − 1 − x; orientations φ → −φ
  PolScene m;
  cv::flip(s.I, m.I, 1);
  cv::flip(s.P, m.P, 1);
  cv::flip(s.phi, m.phi, 1);
  m.phi = -m.phi;
  return m;
}
float ch(const cv::Mat& m, int r, int c, int k) { return m.ptr<float>(r)[c * m.channels() + k]; }
}  // namespace

TEST_CASE("LWIR stacks: channel normalisation as documented", "[lwir_det]") {
  const PolScene s = scene(32, 16);
  const core::StokesImages st = stokes_of(s);
  const cv::Mat i1 = lwir_detector_input(st, LwirStack::kI);
  const cv::Mat iqu = lwir_detector_input(st, LwirStack::kIQU);
  const cv::Mat ipp = lwir_detector_input(st, LwirStack::kIPphi);
  REQUIRE(i1.type() == CV_32FC1);
  REQUIRE(iqu.type() == CV_32FC3);
  REQUIRE(ipp.type() == CV_32FC3);
  // I: zero mean, unit σ over the frame (float sums: 1e-5).
  cv::Scalar mean, sd;
  cv::meanStdDev(i1, mean, sd);
  CHECK(mean[0] == Approx(0).margin(1e-5));
  CHECK(sd[0] == Approx(1).epsilon(1e-5));
  for (int r = 0; r < 16; ++r)
    for (int c = 0; c < 32; ++c) {
      const double p = s.P.at<float>(r, c), f = s.phi.at<float>(r, c);
      CHECK(ch(iqu, r, c, 0) == ch(i1, r, c, 0));  // the same I channel in every stack
      CHECK(ch(ipp, r, c, 0) == ch(i1, r, c, 0));
      // Q/(I s) = P cos 2φ / s from the scene, not from the Q the code divides (float: 1e-5).
      CHECK(ch(iqu, r, c, 1) == Approx(p * std::cos(2 * f) / kLwirDolpScale).margin(1e-5));
      CHECK(ch(iqu, r, c, 2) == Approx(p * std::sin(2 * f) / kLwirDolpScale).margin(1e-5));
      CHECK(ch(ipp, r, c, 1) == Approx(p / kLwirDolpScale).margin(1e-6));
      CHECK(ch(ipp, r, c, 2) == Approx(std::cos(2 * f)).margin(1e-6));
    }
  // The φ channel is continuous across the ±π/2 wrap: two nearly vertical orientations on
  // either side of it give nearly the same value (raw φ would differ by π).
  core::StokesImages w = st;
  w.phi_rad.at<float>(0, 0) = float(M_PI / 2 - 1e-3);
  w.phi_rad.at<float>(0, 1) = float(-M_PI / 2 + 1e-3);
  const cv::Mat wp = lwir_detector_input(w, LwirStack::kIPphi);
  CHECK(std::abs(ch(wp, 0, 0, 2) - ch(wp, 0, 1, 2)) < 1e-5);
  CHECK(ch(wp, 0, 0, 2) == Approx(-1).margin(1e-5));
  // A stack without the images it needs is an InputError naming them.
  core::StokesImages only_i;
  only_i.I = st.I;
  CHECK_NOTHROW(lwir_detector_input(only_i, LwirStack::kI));
  CHECK_THROWS_AS(lwir_detector_input(only_i, LwirStack::kIQU), InputError);
  CHECK_THROWS_AS(lwir_detector_input(only_i, LwirStack::kIPphi), InputError);
  // Sides not multiples of 16 are zero-padded at the bottom / right; pixels keep their place.
  const cv::Mat padded = lwir_detector_input(stokes_of(scene(40, 20)), LwirStack::kIQU);
  CHECK(padded.cols == 48);
  CHECK(padded.rows == 32);
  CHECK(ch(padded, 25, 45, 1) == 0.0f);
  CHECK(ch(padded, 5, 5, 1) ==
        Approx(ch(lwir_detector_input(stokes_of(scene(40, 20)), LwirStack::kIQU), 5, 5, 1)));
  CHECK(parse_lwir_stack("IPphi") == LwirStack::kIPphi);
  CHECK_THROWS_AS(parse_lwir_stack("IQUP"), InputError);
}

TEST_CASE("LWIR mirror augmentation equals the input of the mirrored scene", "[lwir_det]") {
  const PolScene s = scene(32, 16);
  for (LwirStack st : {LwirStack::kI, LwirStack::kIQU, LwirStack::kIPphi}) {
    DetectionFrame f;
    f.image = lwir_detector_input(stokes_of(s), st);
    f.boxes_px = {{{5.5, 4, 6, 3, 0}, 0, 1}};
    const DetectionFrame m = lwir_mirror_left_right(f, st);
    const cv::Mat ref = lwir_detector_input(stokes_of(mirrored(s)), st);
    REQUIRE(m.image.size() == ref.size());
    double worst = 0;
    for (int r = 0; r < ref.rows; ++r)
      for (int c = 0; c < ref.cols; ++c)
        for (int k = 0; k < ref.channels(); ++k)
          worst = std::max(worst, double(std::abs(ch(m.image, r, c, k) - ch(ref, r, c, k))));
    // Float rounding of the per-frame mean/σ (summed in another order) and of sin/cos: 1e-5.
    CHECK(worst < 1e-5);
    REQUIRE(m.boxes_px.size() == 1);
    CHECK(m.boxes_px[0].box_px.cx == Approx(32 - 5.5));  // x → W − x (pixel centres at j + ½)
    CHECK(m.boxes_px[0].box_px.cy == 4);
  }
}

TEST_CASE("LWIR folders: loader, COCO ground truth, missing channels", "[lwir_det]") {
  const fs::path dir = fs::temp_directory_path() / "raysense_lwir_det_frames";
  fs::remove_all(dir);
  const PolScene s = scene(32, 16);
  LwirStackFrame f;
  f.raw_counts = cv::Mat::zeros(32, 64, CV_16U);
  for (int a = 0; a < 4; ++a) {
    f.counts[a] = cv::Mat::zeros(16, 32, CV_16U);
    f.radiance[a] = cv::Mat::zeros(16, 32, CV_32F);
  }
  f.stokes = stokes_of(s);
  write_lwir_frame(dir.string(), 1, f);
  write_lwir_frame(dir.string(), 2, f);
  CocoDataset coco;
  coco.categories = {{1, "car", "vehicle"}, {2, "pedestrian", "person"}};
  coco.images = {{1, "i0/000001.png", 32, 16, 0, {}}, {2, "i0/000002.png", 32, 16, 0, {}}};
  CocoAnnotation a;
  a.id = 1, a.image_id = 2, a.category_id = 1, a.x = 3, a.y = 4, a.w = 10, a.h = 5;
  CocoAnnotation b = a;
  b.id = 2, b.category_id = 2, b.x = 20, b.w = 2, b.h = 6;
  coco.annotations = {a, b};
  fs::create_directories(dir / "annotations");
  write_coco(lwir_coco_path(dir.string()), coco);

  const auto gt = coco_ground_truth(read_coco(lwir_coco_path(dir.string())), {2});
  REQUIRE(gt.size() == 2);
  CHECK(gt[0].frame == 2);
  CHECK(gt[0].box_px.cx == 8);  // x + w/2
  CHECK(gt[0].box_px.cy == 6.5);
  CHECK(gt[0].box_px.width == 10);
  CHECK(gt[0].box_px.angle_rad == 0);
  CHECK(gt[0].class_name == "car");
  CHECK(coco_ground_truth(read_coco(lwir_coco_path(dir.string())), {1}).empty());

  std::vector<std::string> classes;
  const auto frames = load_lwir_detection_frames({dir.string()}, {}, LwirStack::kIQU, classes);
  CHECK(classes == std::vector<std::string>{"car", "pedestrian"});
  REQUIRE(frames.size() == 2);
  CHECK(frames[0].boxes_px.empty());
  REQUIRE(frames[1].boxes_px.size() == 2);
  CHECK(frames[1].boxes_px[1].class_index == 1);
  CHECK(frames[1].image.type() == CV_32FC3);
  CHECK(frames[1].image.rows == 16);
  CHECK(frames[1].image.cols == 32);
  std::vector<std::string> cars{"car"};
  CHECK(load_lwir_detection_frames({dir.string()}, {2}, LwirStack::kI, cars)[0].boxes_px.size() ==
        1);
  CHECK_THROWS_AS(load_lwir_detection_frames({dir.string()}, {3}, LwirStack::kI, cars), InputError);
  // A stokes EXR with only I: the I stack reads, IQU is an InputError at the missing channel.
  core::write_exr(frame_file((dir / "stokes").string(), 2, "exr"), {{"I", s.I}}, {});
  CHECK_NOTHROW(load_lwir_detection_frames({dir.string()}, {2}, LwirStack::kI, cars));
  try {
    load_lwir_detection_frames({dir.string()}, {2}, LwirStack::kIQU, cars);
    FAIL("read an IQU stack from an EXR without Q");
  } catch (const InputError& e) {
    CHECK(e.location() == "channel Q");
  }
  // Not an LWIR folder.
  CHECK_THROWS_AS(lwir_sequence_dirs((dir / "annotations").string()), InputError);
  fs::remove_all(dir);
}
