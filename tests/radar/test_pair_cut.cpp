// The pair cut (TracingConfig::pair_cut_db): (path, azimuth step) pairs whose antenna-weighted
// power is surely below -60 dB re a range bin's thermal noise are not spread. Checked against
// the uncut weighting on a rough-ground street patch with bright targets, at the preset's own
// transmitter power (so most diffuse paths are near the noise and the cut matters): the scene
// signal may change only far below the noise, and the 8-bit output hardly at all.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <vector>

#include "sensors/radar/range_processing.h"
#include "sim/core/units.h"

#include "radar_test_fixture.h"

using namespace raysense;
using namespace raysense::radar;
using namespace raysense::testing;
using core::Json;
using core::Vec3d;
using cd = std::complex<double>;

namespace {

Vec3d at_az(double range_m, double az_deg, double z_m) {
  const double az = core::deg_to_rad(az_deg);
  return Vec3d(range_m * std::cos(az), -range_m * std::sin(az), z_m);
}

}  // namespace

TEST_CASE("the pair cut changes the scene signal only far below the thermal noise",
          "[radar][pair_cut]") {
  const bool floored = GENERATE(true, false);
  INFO((floored ? "preset sinc cuts with the far-sidelobe floor" : "sinc cuts without a floor"));
  // The preset's own 10 mW (the fixture's 1 kW would lift every path 50 dB over the noise).
  Json o = sector_scan(-18, 18, 41);
  o["transmitter"]["power_w"] = 0.01;
  if (!floored) {
    const Json sinc = {{"type", "sinc"}, {"beamwidth_deg", 1.8}, {"sidelobe_floor_db", nullptr}};
    o["transmitter"]["antenna"]["azimuth"] = sinc;
    o["receivers"] =
        Json::array({Json{{"position_m", {0, 0, 0}},
                          {"antenna",
                           {{"azimuth", {{"type", "sinc"}, {"beamwidth_deg", 1.8}}},
                            {"elevation", {{"type", "gaussian"}, {"beamwidth_deg", 1.8}}},
                            {"efficiency", 0.65}}}}});
  }
  const RadarConfig cfg = navtech(o);
  World w;
  // Bright targets (their sidelobe pairs must all stay) over rough ground 1.8 m below (the
  // diffuse paths the cut thins out); the ground also makes the image-method multipath.
  w.objects.push_back(trihedral_facing(0.1f, at_az(25, 0.45, 0), Vec3d::Zero()));
  w.objects.push_back(trihedral_facing(0.05f, at_az(42, -7.0, 0), Vec3d::Zero()));
  w.objects.push_back(plate_facing(0.3f, at_az(33, 9.0, 0.2)));
  const GroundPlane g = add_rough_ground(w, 60, 60, 35, -1.8);
  TracingConfig cut;
  cut.ray_step_az_deg = cut.ray_step_el_deg = 0.1;
  cut.diffuse_cell_m = 0.25;
  REQUIRE(cut.pair_cut_db == -60.0);  // the default is what is checked
  TracingConfig full = cut;
  full.pair_cut_db = -300.0;

  std::vector<cd> if_cut, if_full;
  RadarRenderStats st_cut, st_full;
  RadarFrame f_cut, f_full;
  with_view(
      w,
      [&](RadarSceneView& view) {
        if_cut = RadarSensor(cfg, cut).scene_if(view, {}, 7, 0, &st_cut);
        if_full = RadarSensor(cfg, full).scene_if(view, {}, 7, 0, &st_full);
        f_cut = RadarSensor(cfg, cut).render(view, {}, 7, 0);
        f_full = RadarSensor(cfg, full).render(view, {}, 7, 0);
      },
      g);
  // With the floor every path is weighted over the whole launch extent (+-11 deg): the cut must
  // remove most of those pairs here (otherwise this test shows nothing). Without it the launch
  // threshold already gates them, and paths near the noise keep their sidelobes.
  std::printf("pair cut (%s): weighted pairs %zu -> %zu (%.1f %%)\n",
              floored ? "floored" : "no floor", st_full.weighted_paths, st_cut.weighted_paths,
              100.0 * double(st_cut.weighted_paths) / double(st_full.weighted_paths));
  if (floored)
    CHECK(st_cut.weighted_paths < st_full.weighted_paths / 2);
  else
    CHECK(st_cut.weighted_paths < st_full.weighted_paths);

  // The difference signal, range-processed as the sensor does, against one bin's noise power.
  const RangeProcessor dsp(cfg.waveform, cfg.processing);
  const double noise_bin_w = dsp.noise_bin_power_w(cfg.noise_power_per_sample_w());
  const int n = cfg.waveform.samples, bins = dsp.range_bins();
  REQUIRE(if_cut.size() == if_full.size());
  double worst_db = -400, worst_signal_db = -400;
  std::vector<cd> d(n), x(n);
  std::vector<double> p_diff(bins), p_sig(bins);
  for (int k = 0; k < cfg.scan.azimuth_count; ++k) {
    for (int i = 0; i < n; ++i) {
      d[i] = if_cut[std::size_t(k) * n + i] - if_full[std::size_t(k) * n + i];
      x[i] = if_full[std::size_t(k) * n + i];
    }
    std::fill(p_diff.begin(), p_diff.end(), 0.0);
    std::fill(p_sig.begin(), p_sig.end(), 0.0);
    dsp.accumulate_power(d.data(), p_diff.data());
    dsp.accumulate_power(x.data(), p_sig.data());
    for (int b = 1; b < bins; ++b) {
      worst_db = std::max(worst_db, 10 * std::log10(p_diff[b] / noise_bin_w + 1e-40));
      worst_signal_db = std::max(worst_signal_db, 10 * std::log10(p_sig[b] / noise_bin_w));
    }
  }
  std::printf("pair cut: strongest bin %.1f dB re noise; worst change %.1f dB re noise\n",
              worst_signal_db, worst_db);
  CHECK(worst_signal_db > 60.0);  // bright targets: their sidelobes are far above the cut
  // -60 dB per pair; -30 dB leaves room for ~1000 cut pairs in one bin (incoherent sum), or
  // 30 pieces of one surface cell adding coherently. A wrongly cut main lobe or sidelobe of a
  // target would show at tens of dB above the noise.
  CHECK(worst_db < -30.0);

  // The rendered 8-bit frames (same noise draws): a change of -30 dB re noise moves a bin's power
  // by at most 0.55 dB where the scene is at the noise (|1 + 10^(-30/20)|^2), i.e. under 2 grey
  // at 3.16 grey/dB, and by far less elsewhere; as the change is mostly much smaller, a pixel
  // flips by 1 grey only when its power sits close to a quantisation step. Tolerance: 1 grey,
  // in at most 1 % of the pixels (measured: 0.24 % floored, 0.004 % without the floor).
  int changed = 0, worst_grey = 0;
  for (int k = 0; k < f_cut.azimuth_count; ++k)
    for (int b = 0; b < f_cut.range_bins; ++b) {
      const int dg = std::abs(int(f_cut.polar_u8[0].at<uint8_t>(b, k)) -
                              int(f_full.polar_u8[0].at<uint8_t>(b, k)));
      changed += dg > 0;
      worst_grey = std::max(worst_grey, dg);
    }
  std::printf("pair cut: %d of %d output pixels changed, by at most %d grey\n", changed,
              f_cut.azimuth_count * f_cut.range_bins, worst_grey);
  CHECK(worst_grey <= 1);
  CHECK(changed <= f_cut.azimuth_count * f_cut.range_bins / 100);
}
