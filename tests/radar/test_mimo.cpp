// TDM-MIMO chirp-sequence radar (ti_awr1443): preset and array validation, the moving-path chirp
// synthesis against the exact per-sample formula, and point targets through the whole DSP chain
// against closed-form range / Doppler / angle, the virtual array's resolution, and thread-count
// independence of the scene render.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include "sensors/radar/mimo_dsp.h"
#include "sensors/radar/mimo_sensor.h"
#include "sensors/radar/presets.h"
#include "sim/core/error.h"
#include "sim/core/parallel.h"
#include "sim/core/rng.h"
#include "sim/core/units.h"
#include "tests/common/canonical_meshes.h"

using namespace raysense;
using namespace raysense::radar;
using core::Json;
using core::Vec3d;

namespace {
MimoConfig awr(const Json& overrides = Json::object()) {
  return load_mimo_preset("ti_awr1443", core::JsonView(overrides, "ov.json"));
}

std::string location_of(const Json& overrides) {
  try {
    awr(overrides);
  } catch (const InputError& e) {
    return e.location();
  }
  return "(no error)";
}

// Point target in the sensor frame at range r, azimuth az (clockwise), elevation el.
Vec3d at(double r, double az_deg, double el_deg = 0) {
  const double az = core::deg_to_rad(az_deg), el = core::deg_to_rad(el_deg);
  return r * Vec3d(std::cos(el) * std::cos(az), -std::cos(el) * std::sin(az), std::sin(el));
}

// Velocity of radial speed v at (az, el).
Vec3d radial(double v, double az_deg, double el_deg = 0) { return at(v, az_deg, el_deg); }

struct Processed {
  VirtualArray va;
  MimoSpectra s;
};
Processed run(const MimoConfig& c, const std::vector<MovingPath>& paths, bool noise = false) {
  Processed p{make_virtual_array(c), {}};
  p.s = process_cube(c, p.va, synthesize_chirp_sequence(c, paths, 3, 0, noise));
  return p;
}

std::pair<int, int> rd_peak(const MimoSpectra& s) {
  cv::Point loc;
  cv::minMaxLoc(s.rd_power_w, nullptr, nullptr, nullptr, &loc);
  return {loc.y, loc.x};  // (range bin, Doppler bin)
}

// Doppler bin distance on the circular axis.
double doppler_distance(double a, double b, int k) {
  double d = std::fmod(std::fabs(a - b), k);
  return std::min(d, k - d);
}
}  // namespace

TEST_CASE("ti_awr1443 preset: embedded text, chirp timing, virtual array", "[radar][mimo]") {
  std::ifstream f(std::string(RAYSENSE_SOURCE_DIR) + "/sensors/radar/presets/ti_awr1443.json");
  std::stringstream ss;
  ss << f.rdbuf();
  CHECK(radar_preset_text("ti_awr1443") == ss.str());
  CHECK(mimo_preset_names() == std::vector<std::string>{"ti_awr1443"});
  const MimoConfig c = awr();
  CHECK(c.tx.size() == 3);
  CHECK(c.rx.size() == 4);
  CHECK(c.chirps_per_frame() == 192);
  // Range bin c / (2 S N / f_s): 70 MHz/us x 51.2 us = 3.584 GHz -> 4.18 cm (the "~4 cm" of the
  // design table).
  CHECK(c.range_bin_m() == Approx(core::kSpeedOfLight_m_s / (2 * 70e12 * 256 / 5e6)).epsilon(1e-6));
  // v_max = lambda / (4 T_loop), T_loop = 3 x (57.14 + 7) us.
  CHECK(c.max_velocity_m_s() ==
        Approx(c.dsp_wavelength_m() / (4 * 3 * (57.142857e-6 + 7e-6))).epsilon(1e-6));
  const VirtualArray va = make_virtual_array(c);
  CHECK(va.channels() == 12);
  REQUIRE(va.az_channels.size() == 8);  // TX1 + TX3 x 4 Rx: an 8-element lambda/2 ULA
  for (int ch : va.az_channels) CHECK(ch >= 0);
  CHECK(va.az_spacing_m == Approx(0.0019).epsilon(1e-9));
  CHECK(va.el_pairs.size() == 4);  // TX2's row overlaps 4 azimuth positions
  CHECK(va.el_dz_m == Approx(0.0019).epsilon(1e-9));
}

TEST_CASE("bad MIMO array definitions are InputErrors at their JSON pointer", "[radar][mimo]") {
  // Overlapping elements: TX2 moved onto TX1.
  CHECK(location_of(Json::parse(R"({"array": {"tx": [
      {"name": "TX1", "position_m": [0, 0.0038, 0]}, {"name": "TX2", "position_m": [0, 0.0038, 0]},
      {"name": "TX3", "position_m": [0, -0.0038, 0]}]}})")) == "/array/tx/1/position_m");
  CHECK(location_of(Json::parse(R"({"array": {"rx": [
      {"name": "RX1", "position_m": [0, 0, 0]}, {"name": "RX2", "position_m": [0, 0.0001, 0]}]}})")) ==
        "/array/rx/1/position_m");
  // Zero Tx.
  CHECK(location_of(Json::parse(R"({"array": {"tx": []}})")) == "/array/tx");
  // Unknown name in the TDM order, and a Tx twice per loop.
  CHECK(location_of(Json::parse(R"({"array": {"tdm_order": ["TX1", "TX4", "TX2"]}})")) ==
        "/array/tdm_order/1");
  CHECK(location_of(Json::parse(R"({"array": {"tdm_order": ["TX1", "TX1"]}})")) ==
        "/array/tdm_order/1");
  CHECK(location_of(Json::parse(R"({"array": {"tdm_ordr": ["TX1"]}})")) == "/array/tdm_ordr");
  CHECK(location_of(Json::parse(R"({"chirp_sequence": {"frame_period_s": 0.001}})")) ==
        "/chirp_sequence/frame_period_s");
  // The scanning-radar loader does not list the MIMO preset, and the MIMO loader rejects a
  // scanning preset.
  for (const auto& n : radar_preset_names()) CHECK(n != "ti_awr1443");
  CHECK_THROWS_AS(load_mimo_preset("navtech_cts350x"), InputError);
}

TEST_CASE("moving-path chirps: gridded synthesis matches the exact per-sample formula",
          "[radar][mimo]") {
  const MimoConfig c = awr();
  // Three paths with different delays and rates up to 30 m/s, on every Tx/Rx pair.
  std::vector<MovingPath> paths;
  for (auto [r, v] : {std::pair{2.3, 0.0}, {5.71, 12.0}, {8.02, -30.0}}) {
    auto p = point_target_paths(c, at(r, 10), radial(v, 10), 1.0);
    paths.insert(paths.end(), p.begin(), p.end());
  }
  const ChirpCube cube = synthesize_chirp_sequence(c, paths, 1, 0, false);
  double err2 = 0, ref2 = 0;
  for (int m : {0, 1, 95, 191}) {
    for (int r = 0; r < 4; ++r) {
      std::vector<std::complex<double>> x(c.waveform.samples);
      for (const auto& p : paths)
        if (p.tx == cube.chirp_tx[m] && p.rx == r)
          add_chirp_direct(c.waveform, p, cube.chirp_start_s[m], x.data());
      for (int n = 0; n < c.waveform.samples; ++n) {
        err2 += std::norm(std::complex<double>(cube.at(m, r, n)) - x[n]);
        ref2 += std::norm(x[n]);
      }
    }
  }
  // Residual: the neglected S tau' t^2 term (<= 2 pi x 0.04 rad at 30 m/s over 51 us) and float
  // storage; -20 dB relative RMS bounds it with margin (measured about -30 dB).
  INFO("relative rms error " << 10 * std::log10(err2 / ref2) << " dB");
  CHECK(err2 / ref2 < 1e-2);
}

TEST_CASE("merging indistinguishable paths keeps the frame's signal", "[radar][mimo]") {
  const MimoConfig c = awr();
  // A dense cluster as a diffuse surface of one rigid object gives: 4000 scatterers over 0.1 m of
  // range with radial velocities within 1 mm/s, random complex amplitudes, on every Tx/Rx pair.
  std::vector<MovingPath> paths;
  core::CounterRng rng(5, {1});
  for (int i = 0; i < 4000; ++i) {
    const double r = 5.0 + 0.1 * rng.uniform(), v = -2.0 + 0.001 * rng.uniform();
    auto p = point_target_paths(c, at(r, 15), radial(v, 15), 0.01, 2 * core::kPi * rng.uniform());
    paths.insert(paths.end(), p.begin(), p.end());
  }
  const std::vector<MovingPath> merged = merge_moving_paths(c, paths);
  INFO(paths.size() << " paths merged into " << merged.size());
  CHECK(merged.size() < paths.size() / 4);
  const ChirpCube a = synthesize_chirp_sequence(c, paths, 1, 0, false);
  const ChirpCube b = synthesize_chirp_sequence(c, merged, 1, 0, false);
  double err2 = 0, ref2 = 0;
  for (std::size_t i = 0; i < a.data.size(); ++i) {
    err2 += std::norm(a.data[i] - b.data[i]);
    ref2 += std::norm(a.data[i]);
  }
  // Members' residual phases are below 1/64 cycle (delay cell) and 1/256 cycle (rate cell):
  // RMS phase error < 2 pi / 64 / sqrt(3) = 0.057 rad -> relative power error < -25 dB.
  INFO("relative error " << 10 * std::log10(err2 / ref2) << " dB");
  CHECK(err2 / ref2 < std::pow(10.0, -2.5));
}

TEST_CASE("point target: range, Doppler (both signs, aliasing) and azimuth bins", "[radar][mimo]") {
  const MimoConfig c = awr();
  const double vmax = c.max_velocity_m_s(), vbin = c.velocity_bin_m_s();
  const int kd = c.doppler_fft_size();
  // (range, azimuth, radial velocity); the last beyond +v_max aliases to v - 2 v_max.
  struct Case {
    double r, az, v;
  };
  for (Case k : {Case{4.37, 20.0, 2.1}, Case{6.91, -35.0, -3.3}, Case{3.05, 5.0, vmax + 1.0},
                 Case{7.5, 0.0, -vmax - 0.6}}) {
    INFO("r " << k.r << " az " << k.az << " v " << k.v << " (v_max " << vmax << ")");
    const Processed p = run(c, point_target_paths(c, at(k.r, k.az), radial(k.v, k.az), 1.0));
    const auto [rb, db] = rd_peak(p.s);
    // Closed form: bin = R / dR; Doppler bin = K/2 + v_alias / v_bin with v aliased into
    // [-v_max, v_max) by the PRF of one Tx (1 / T_loop).
    const double v_alias = std::fmod(k.v + 3 * vmax, 2 * vmax) - vmax;
    CHECK(std::fabs(rb - k.r / c.range_bin_m()) <= 1.0);
    CHECK(doppler_distance(db, kd / 2 + v_alias / vbin, kd) <= 1.0);
    const RadarPoint pt = estimate_point(c, p.va, p.s, rb, db);
    CHECK(pt.range_m == Approx(k.r).margin(c.range_bin_m()));
    CHECK(pt.radial_velocity_m_s == Approx(v_alias).margin(vbin));
    if (std::fabs(k.v) < vmax) {
      // Within the array's resolution: asin(lambda / (N d)) of the 8-element ULA is 14.4 deg at
      // broadside; the interpolated peak does far better, require a quarter of it.
      CHECK(core::rad_to_deg(pt.azimuth_rad) == Approx(k.az).margin(14.4 / 4));
      CHECK(pt.has_elevation);
      CHECK(std::fabs(core::rad_to_deg(pt.elevation_rad)) < 14.4 / 2);
    }
  }
}

TEST_CASE("point target elevation from TX2's raised row", "[radar][mimo]") {
  const MimoConfig c = awr();
  const Processed p = run(c, point_target_paths(c, at(5.0, 10, 12), Vec3d::Zero(), 1.0));
  const auto [rb, db] = rd_peak(p.s);
  const RadarPoint pt = estimate_point(c, p.va, p.s, rb, db);
  // The row pair is lambda/2 apart: unambiguous over +-90 deg, resolution ~ asin(1/1) is coarse
  // but a single noise-free target's phase is exact; 1 deg allows the far-field phase-centre
  // approximation of the DSP at 5 m.
  CHECK(core::rad_to_deg(pt.elevation_rad) == Approx(12).margin(1.0));
  CHECK(core::rad_to_deg(pt.azimuth_rad) == Approx(10).margin(1.0));
}

TEST_CASE("virtual-array angle resolution is lambda/(N d), and Rayleigh-limit pair resolved",
          "[radar][mimo]") {
  // Rectangular angle window: the uniform array's first null sits at sin = lambda / (N d).
  const MimoConfig c = awr(Json::parse(R"({"processing": {"angle_window": "rectangular",
                                                          "angle_fft_size": 256}})"));
  const VirtualArray va = make_virtual_array(c);
  const int n = int(va.az_channels.size());
  const double s_rayleigh = c.dsp_wavelength_m() / (n * va.az_spacing_m);
  // Response of the boresight angle bin while the target's azimuth sweeps: its first null is
  // the array's resolution, measured through the simulated per-element geometry.
  double prev = 0, null_sin = 0;
  const double p_bore = [&] {
    const Processed p = run(c, point_target_paths(c, at(5.0, 0), Vec3d::Zero(), 1.0));
    const auto [rb, db] = rd_peak(p.s);
    return angle_spectrum(c, p.va, p.s, rb, db)[c.dsp.angle_fft_size / 2];
  }();
  for (double az = 0.25; az < 25; az += 0.25) {
    const Processed p = run(c, point_target_paths(c, at(5.0, az), Vec3d::Zero(), 1.0));
    const auto [rb, db] = rd_peak(p.s);
    const double pw = angle_spectrum(c, p.va, p.s, rb, db)[c.dsp.angle_fft_size / 2] / p_bore;
    if (az > 0.25 && pw > prev && prev < 1e-2) {  // first minimum after the main lobe
      null_sin = std::sin(core::deg_to_rad(az - 0.25));
      break;
    }
    prev = pw;
  }
  INFO("first null at sin " << null_sin << ", lambda/(N d) = " << s_rayleigh);
  CHECK(null_sin == Approx(s_rayleigh).epsilon(0.10));  // the issue's 10 % bar

  // Two equal targets separated by exactly lambda/(N d), in quadrature (the incoherent case of
  // Rayleigh's criterion; in-phase coherent targets need more separation): two maxima with a
  // dip between them.
  const double az1 = core::rad_to_deg(std::asin(-0.5 * s_rayleigh)),
               az2 = core::rad_to_deg(std::asin(0.5 * s_rayleigh));
  auto paths = point_target_paths(c, at(6.0, az1), Vec3d::Zero(), 1.0, 0.0);
  auto p2 = point_target_paths(c, at(6.0, az2), Vec3d::Zero(), 1.0, core::kPi / 2);
  paths.insert(paths.end(), p2.begin(), p2.end());
  const Processed p = run(c, paths);
  const auto [rb, db] = rd_peak(p.s);
  const std::vector<double> spec = angle_spectrum(c, p.va, p.s, rb, db);
  const int ka = c.dsp.angle_fft_size;
  auto bin_of = [&](double s) { return int(std::lround(ka / 2 + s * ka / s_rayleigh / n)); };
  const int b1 = bin_of(-0.5 * s_rayleigh), b2 = bin_of(0.5 * s_rayleigh);
  double peak1 = 0, peak2 = 0;
  for (int b = b1 - 3; b <= b1 + 3; ++b) peak1 = std::max(peak1, spec[b]);
  for (int b = b2 - 3; b <= b2 + 3; ++b) peak2 = std::max(peak2, spec[b]);
  const double dip = spec[ka / 2];
  INFO("peaks " << peak1 << " " << peak2 << " midpoint " << dip);
  // Resolved: the midpoint lies below both maxima by at least 0.5 dB (uniform aperture: 0.9 dB).
  CHECK(10 * std::log10(std::min(peak1, peak2) / dip) > 0.5);
}

TEST_CASE("MIMO scene render is bit-identical for any thread count", "[radar][mimo]") {
  const MimoConfig c = awr();
  TracingConfig tr = default_mimo_tracing();
  tr.ray_step_az_deg = 0.5;
  tr.ray_step_el_deg = 0.5;
  const trace::TriangleMesh tri = testing::trihedral(0.1f, true);
  core::Pose pose;
  pose.position_m = Vec3d(6, 1, 0);
  pose.orientation =
      core::Quatd::FromTwoVectors(Vec3d(1, 1, 1).normalized(), (-pose.position_m).normalized());
  trace::TraceScene scene({{&tri, {0u}, pose, true}});
  RadarSceneView view;
  view.trace = &scene;
  view.surfaces = std::vector<EmSurface>(1);
  view.object_poses = {pose};
  MimoMotion motion;
  motion.object_velocity_m_s = [](uint32_t) { return Vec3d(-2.0, 0, 0); };
  const MimoSensor sensor(c, tr);
  auto render = [&](int threads) {
    core::ThreadScope scope(threads);
    ChirpCube cube = sensor.render(view, {}, motion, 9, 4);
    const VirtualArray va = make_virtual_array(c);
    return std::make_pair(cube, process_cube(c, va, cube));
  };
  const auto a = render(1), b = render(2);
  REQUIRE(a.first.data.size() == b.first.data.size());
  CHECK(std::memcmp(a.first.data.data(), b.first.data.data(),
                    a.first.data.size() * sizeof(a.first.data[0])) == 0);
  CHECK(cv::norm(a.second.rd_power_w, b.second.rd_power_w, cv::NORM_INF) == 0.0);
  // The trihedral is there, approaching at 2 m/s x cos(angle to its line of sight).
  const auto [rb, db] = rd_peak(a.second);
  const VirtualArray va = make_virtual_array(c);
  const RadarPoint pt = estimate_point(c, va, a.second, rb, db);
  const double los = Vec3d(6, 1, 0).normalized().x();
  CHECK(pt.range_m == Approx(Vec3d(6, 1, 0).norm()).margin(0.1));
  CHECK(pt.radial_velocity_m_s == Approx(-2.0 * los).margin(0.1));
  CHECK(pt.snr_db > 20);

  // Ego motion instead: the trihedral parked, the sensor driving +x at 2 m/s, gives the same
  // relative motion and so the same radial velocity.
  MimoMotion ego;
  ego.sensor_velocity_m_s = Vec3d(2.0, 0, 0);
  const ChirpCube cube_ego = sensor.render(view, {}, ego, 9, 4);
  const MimoSpectra s_ego = process_cube(c, va, cube_ego);
  const auto [rb2, db2] = rd_peak(s_ego);
  CHECK(estimate_point(c, va, s_ego, rb2, db2).radial_velocity_m_s ==
        Approx(-2.0 * los).margin(0.1));
}
