// `dataset radiate` labels in RADIATE's annotation convention: the body box dilated by the
// sensor's -6 dB point-spread widths (sim/pipeline/radar_job.h, sensors/radar/resolution.h).
#include <catch2/catch.hpp>

#include <cmath>

#include <opencv2/core.hpp>

#include "recognition/polar_cartesian.h"
#include "recognition/radiate_io.h"
#include "recognition/rotated_box.h"
#include "sensors/radar/presets.h"
#include "sensors/radar/resolution.h"
#include "sensors/radar/window.h"
#include "sim/core/units.h"
#include "sim/pipeline/radar_job.h"
#include "sim/pipeline/render_frame.h"

using namespace raysense;
namespace rec = recognition;

TEST_CASE("point-spread widths: window and beam at -6 dB against published values", "[labels]") {
  // Harris (Proc. IEEE 66(1), 1978, table I) "6.0-dB BW" in bins: rectangular 1.21, Hann 2.00,
  // Hamming 1.81 (2 decimals in the table: tolerance 0.01 bin). (His Blackman 2.35 is not
  // checked: the DTFT of 0.42 - 0.5 cos + 0.08 cos gives 2.30, as other tabulations do.)
  const int n = 1024;
  CHECK(radar::window_width_bins(radar::make_window(radar::WindowType::kRectangular, n), -6.0) ==
        Approx(1.21).margin(0.01));
  CHECK(radar::window_width_bins(radar::make_window(radar::WindowType::kHann, n), -6.0) ==
        Approx(2.00).margin(0.01));
  CHECK(radar::window_width_bins(radar::make_window(radar::WindowType::kHamming, n), -6.0) ==
        Approx(1.81).margin(0.01));
  // Navtech preset: Hann over B = 575.6 MHz -> 2.00 x c / 2B = 0.5208 m.
  radar::RadarConfig cfg = radar::load_radar_preset("navtech_cts350x");
  const radar::PointSpreadWidths p = radar::point_spread_widths(cfg);
  CHECK(p.range_m == Approx(2.00 * 299792458.0 / (2 * 575601887.7)).epsilon(0.005));
  // The preset's antenna turns during a dwell: 4 chirps x 125 us at 4 rev/s = 0.72 deg.
  radar::PatternCut& tx = cfg.tx_antenna.azimuth;
  radar::PatternCut& rx = cfg.receivers.at(0).antenna.azimuth;
  REQUIRE(tx.dwell_smear_deg == Approx(4 * 125e-6 * 4 * 360.0));
  REQUIRE(rx.dwell_smear_deg == tx.dwell_smear_deg);
  const double turn_rad = core::deg_to_rad(tx.dwell_smear_deg);
  // Standing still, a shared sinc antenna two-way at -6 dB is one way at -3 dB, i.e. its
  // 1.8 deg beamwidth by definition (0.5 %: the cut's aperture constant 1.391557 is rounded and
  // its argument is sin(angle)).
  radar::RadarConfig still = cfg;
  still.tx_antenna.azimuth.dwell_smear_deg = 0;
  still.receivers.at(0).antenna.azimuth.dwell_smear_deg = 0;
  CHECK(core::rad_to_deg(radar::point_spread_widths(still).azimuth_rad) ==
        Approx(1.8).epsilon(0.005));
  // Turning: the -6 dB width of the standing two-way power averaged over the turn, by direct
  // quadrature here (2000 points over the turn, bisection to 1e-9 rad; 0.1 % covers both).
  const radar::PatternCut& still_cut = still.tx_antenna.azimuth;
  auto turned_two_way = [&](double az) {
    double sum = 0;
    const int n = 2000;
    for (int i = 0; i < n; ++i)
      sum += std::pow(10.0, 0.2 * still_cut.shape_gain_db(az + ((i + 0.5) / n - 0.5) * turn_rad));
    return sum / n;
  };
  const double peak = turned_two_way(0);
  double lo = 0, hi = core::deg_to_rad(1.8);
  while (hi - lo > 1e-9) {
    const double mid = 0.5 * (lo + hi);
    (10 * std::log10(turned_two_way(mid) / peak) >= -6.0 ? lo : hi) = mid;
  }
  INFO("turned -6 dB width " << core::rad_to_deg(2 * lo) << " deg");
  CHECK(p.azimuth_rad == Approx(2 * lo).epsilon(0.001));
  CHECK(core::rad_to_deg(p.azimuth_rad) > 1.8);  // the turn widens the image's point spread
}

TEST_CASE("radar footprint labels: hand-computed dilations", "[labels]") {
  const radar::PointSpreadWidths psf{0.5, core::deg_to_rad(2.0)};
  const double q50 = 50.0 * core::deg_to_rad(2.0) / 2;  // cross-range half-width at 50 m
  rec::RadiateLabel body{"t", "car", {50, 0}, 4.4, 1.8, 0.0};
  SECTION("heading along the line of sight: range width on the length, beam on the width") {
    const auto l = pipeline::radar_footprint_label(body, psf);
    CHECK(l.length_m == Approx(4.4 + 0.5));
    CHECK(l.width_m == Approx(1.8 + 2 * q50));  // 1.8 + 1.745 m
    CHECK(l.centre_m.x == 50);
    CHECK(l.heading_rad == 0);
  }
  SECTION("broadside: swapped") {
    body.heading_rad = core::kPi / 2;
    const auto l = pipeline::radar_footprint_label(body, psf);
    CHECK(l.length_m == Approx(4.4 + 2 * q50));
    CHECK(l.width_m == Approx(1.8 + 0.5));
  }
  SECTION("45 deg off the line of sight at bearing 90 deg (object left of the sensor)") {
    body.centre_m = {0, 50};
    body.heading_rad = core::kPi / 2 + core::kPi / 4;
    const auto l = pipeline::radar_footprint_label(body, psf);
    const double s = std::sqrt(0.5);
    CHECK(l.length_m == Approx(4.4 + 2 * (0.25 * s + q50 * s)));
    CHECK(l.width_m == Approx(1.8 + 2 * (0.25 * s + q50 * s)));
  }
  SECTION("zero widths: the body") {
    const auto l = pipeline::radar_footprint_label(body, {0, 0});
    CHECK(l.length_m == 4.4);
    CHECK(l.width_m == 1.8);
  }
}

TEST_CASE("radar footprint labels: check against the bundled real annotations (not fitted)",
          "[labels]") {
  // Each real box of validation/data/radiate_fog_6_0 (a car and a bus at 29-70 m, frames 1-9)
  // replaced by the raysense body of its class (builtin reference sizes, scenes/
  // builtin_vehicles.cpp: car 4.30 x 1.80 m, bus 10.9 x 2.55 m) at its centre and heading,
  // as a body box and as the Navtech preset's footprint. Nothing here was fitted to these boxes:
  // the widths come from the preset's window, bandwidth and beam. Measured (this test's
  // printout): mean IoU body 0.50, footprint 0.86; the footprint's widths bracket the
  // annotators' constant 2.98 m car width (2.7 m at 29 m .. 4.0 m at 70 m). Bound: the footprint
  // must beat the body by >= 0.15 mean IoU and reach 0.7.
  const std::string dir = std::string(RAYSENSE_SOURCE_DIR) + "/validation/data/radiate_fog_6_0";
  const auto objects = rec::read_radiate_annotations(dir + "/annotations/annotations.json");
  const radar::PointSpreadWidths psf =
      radar::point_spread_widths(radar::load_radar_preset("navtech_cts350x"));
  const rec::CartesianGrid grid;
  double iou_body = 0, iou_foot = 0;
  int n = 0;
  for (const auto& o : objects)
    for (const auto& b : o.boxes) {
      if (!b) continue;
      const rec::Point2 c_m = rec::pixel_to_metres({b->x + b->w / 2, b->y + b->h / 2}, grid);
      const bool bus = o.class_name == "bus";
      REQUIRE((bus || o.class_name == "car"));
      const rec::RadiateLabel body{"t",
                                   o.class_name,
                                   c_m,
                                   bus ? 10.9 : 4.30,
                                   bus ? 2.55 : 1.80,
                                   core::deg_to_rad(b->rotation_deg)};
      const rec::RotatedBox real = rec::radiate_to_pixel_box(*b);
      const double ib =
          rec::rotated_iou(rec::radiate_to_pixel_box(*rec::radiate_box(body, grid)), real);
      const double ifp = rec::rotated_iou(rec::radiate_to_pixel_box(*rec::radiate_box(
                                              pipeline::radar_footprint_label(body, psf), grid)),
                                          real);
      iou_body += ib, iou_foot += ifp, ++n;
    }
  REQUIRE(n == 18);
  iou_body /= n, iou_foot /= n;
  INFO("mean IoU with the real boxes: body " << iou_body << ", footprint " << iou_foot);
  CHECK(iou_foot > 0.7);
  CHECK(iou_foot > iou_body + 0.15);
}

TEST_CASE("labels sit where the scan shows a moving object, not where it was at mid-scan",
          "[labels]") {
  // A trihedral (0.15 m edge, facing the radar) labelled "car" at (15, -5) m, az 18.4 deg: in
  // motion sector 0 of 8 (steps 0-49), traced at 15.6 ms while the scan's middle is 125 ms. It
  // moves at 20 m/s along +y, so at mid-scan it is 20 x 0.109 = 2.19 m further on than where the
  // scan saw it. Reference: the brightest pixels of the rendered Cartesian frame (the reflector's
  // apex, 0.1 m from its box centre). Tolerance 0.5 m: a 0.17 m range bin, a 0.9 deg step is
  // 0.24 m at 15.8 m, plus the apex offset.
  const double yaw_deg = core::rad_to_deg(std::atan2(5.0, -15.0));  // boresight at the radar
  const core::Json scene_json = {
      {"objects",
       {{{"name", "reflector"},
         {"class", "car"},
         {"mesh", {{"builtin", "trihedral_square"}, {"params", {{"edge_m", 0.15}}}}},
         {"material", "metal"},
         {"movable", true},
         {"velocity_m_s", {0, 20, 0}},
         {"pose", {{"position_m", {15, -5, 1.8}}, {"yaw_deg", yaw_deg}}}}}},
      {"sensors",
       {{{"name", "radar"},
         {"preset", "navtech_cts350x"},
         {"pose", {{"position_m", {0, 0, 1.8}}}}}}}};
  const scenes::Scene scene = scenes::parse_scene(scene_json, "moving_reflector.json");
  const pipeline::RadarFrameRender r = pipeline::render_radar_frame(scene, 0, 0, 7, false);
  REQUIRE(r.labels.size() == 1);
  const cv::Mat& img = r.cartesian_u8;
  // Centroid of the pixels within 3 grey of the brightest one in a 10 m window around (15, -5).
  const rec::Point2 guess = rec::metres_to_pixel({15.0, -5.0}, r.cartesian);
  const cv::Rect win(int(guess.x) - 30, int(guess.y) - 30, 60, 60);
  double max_grey = 0;
  cv::minMaxLoc(img(win), nullptr, &max_grey);
  REQUIRE(max_grey > 100);
  double su = 0, sv = 0, n = 0;
  for (int v = win.y; v < win.y + win.height; ++v)
    for (int u = win.x; u < win.x + win.width; ++u)
      if (img.at<uint8_t>(v, u) >= max_grey - 3) su += u, sv += v, ++n;
  const rec::Point2 seen = rec::pixel_to_metres({su / n, sv / n}, r.cartesian);
  const rec::Point2 label = r.labels[0].centre_m;
  const double err_m = std::hypot(label.x - seen.x, label.y - seen.y);
  // The mid-scan label the pipeline wrote before: the same object 0.109 s later.
  const auto mid =
      pipeline::radiate_labels(scene.ground_truth(r.time_s + 0.5 * r.period_s), r.sensor_pose);
  const double err_mid_m = std::hypot(mid.at(0).centre_m.x - seen.x, mid.at(0).centre_m.y - seen.y);
  INFO("seen (" << seen.x << ", " << seen.y << ") m; label error " << err_m << " m, mid-scan "
                << err_mid_m << " m");
  CHECK(err_m < 0.5);
  CHECK(err_mid_m > 1.5);
}

TEST_CASE("scan steps and trace times of the motion sectors: hand-computed", "[labels]") {
  // Navtech: 400 steps of 0.9 deg from 0.45 deg, 625 us each (4 Hz), 8 sectors of 50 steps.
  const radar::RadarSensor sensor(radar::load_radar_preset("navtech_cts350x"), {});
  const radar::ScanConfig& scan = sensor.config().scan;
  CHECK(scan.nearest_step(0.45) == 0);
  CHECK(scan.nearest_step(0.8) == 0);
  CHECK(scan.nearest_step(1.0) == 1);
  CHECK(scan.nearest_step(359.6) == 399);
  CHECK(scan.nearest_step(-0.3) == 399);  // -0.3 deg = 359.7 deg
  CHECK(scan.nearest_step(720.45) == 0);
  CHECK(sensor.motion_sector_count(true) == 8);
  CHECK(sensor.motion_sector_count(false) == 1);
  // Sector s spans steps [50 s, 50 s + 50): traced at the middle of its 31.25 ms.
  CHECK(sensor.trace_time_s(true, 0, 10) == Approx(0.015625).epsilon(1e-12));
  CHECK(sensor.trace_time_s(true, 0, 49) == Approx(0.015625).epsilon(1e-12));
  CHECK(sensor.trace_time_s(true, 0, 50) == Approx(0.046875).epsilon(1e-12));
  CHECK(sensor.trace_time_s(true, 2, 399) == Approx(0.5 + 0.234375).epsilon(1e-12));
  CHECK(sensor.trace_time_s(false, 0, 10) == Approx(0.125).epsilon(1e-12));
  // A sector scan clamps azimuths beyond its ends to its end steps.
  const core::Json patch = radar::sector_scan(10, -10, 21);
  const radar::RadarSensor sector(
      radar::load_radar_preset("navtech_cts350x", core::JsonView(patch, "test", "")), {});
  CHECK(sector.config().scan.nearest_step(0.0) == 10);
  CHECK(sector.config().scan.nearest_step(50.0) == 0);
  CHECK(sector.config().scan.nearest_step(-50.0) == 20);
}
