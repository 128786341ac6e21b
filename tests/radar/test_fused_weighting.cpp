// The antenna-gain weighting fused into the NUFFT spreading (RadarSensor::scene_if) against an
// independent route (the explicit weighted paths of scene_paths through the direct-sum
// synthesis), and the elevation gain of a target off boresight against the antenna pattern.
#include <catch2/catch.hpp>

#include <cmath>
#include <complex>
#include <cstdio>
#include <vector>

#include "sensors/radar/if_synthesis.h"
#include "sensors/radar/presets.h"
#include "sensors/radar/radar_sensor.h"
#include "sim/core/units.h"
#include "tests/common/canonical_meshes.h"

#include "radar_test_fixture.h"

using namespace raysense;
using namespace raysense::radar;
using namespace raysense::testing;
using core::Json;
using core::Vec3d;
using cd = std::complex<double>;

namespace {

// The radar's azimuth runs clockwise from +x (toward -y), elevation up.
Vec3d at_az_el(double range_m, double az_deg, double el_deg) {
  const double az = core::deg_to_rad(az_deg), el = core::deg_to_rad(el_deg);
  return range_m * Vec3d(std::cos(el) * std::cos(az), -std::cos(el) * std::sin(az), std::sin(el));
}

struct Comparison {
  std::size_t paths = 0, steps_with_paths = 0;
  double worst_ratio = 0;  // max over (step, rx) of max_n |fused - direct| / (1e-9 sum |a_p|)
  bool silent_steps_zero = true;
};

// Fused scene_if vs. scene_paths (+ system loss, which process_scan applies to explicit paths)
// through synthesize_direct, step by step and receiver by receiver.
//
// Tolerance: the fused route differs from the direct sum only by the gridded NUFFT's kernel error
// (floating-point reordering is ~1e-16). test_if_synthesis.cpp establishes that error below
// -180 dB (1e-9) of the signal for the default sigma = 2, W = 12 (Barnett et al.: ~1e-(W-1)).
// The error is per path, proportional to its amplitude, so the bound used here is 1e-9 times the
// sum of the step's path amplitudes |a_p| (coherent worst case of the per-path errors; it does not
// shrink when paths cancel). A wrong gain, a missed or doubled path, or a path in the wrong step
// is an error of the order of a path's amplitude: orders of magnitude above the bound.
Comparison compare_routes(const World& w, const RadarConfig& cfg, const TracingConfig& tr,
                          std::optional<GroundPlane> ground = {}) {
  Comparison c;
  with_view(
      w,
      [&](RadarSceneView& view) {
        const RadarSensor sensor(cfg, tr);
        RadarRenderStats fused_stats, path_stats;
        const auto fused = sensor.scene_if(view, {}, 7, 0, &fused_stats);
        const auto per_step = sensor.scene_paths(view, {}, 7, 0, &path_stats);
        // With a far-sidelobe floor the fused route counts its common term once per path, the
        // explicit lists once per (path, step).
        if (!cfg.tx_antenna.azimuth.has_floor())
          CHECK(fused_stats.weighted_paths == path_stats.weighted_paths);
        const int n = cfg.waveform.samples, rx_count = int(cfg.receivers.size());
        REQUIRE(int(per_step.size()) == cfg.scan.azimuth_count);
        REQUIRE(fused.size() == per_step.size() * rx_count * n);
        const double loss_amp = core::db_to_amplitude(-cfg.system_loss_db);
        for (std::size_t k = 0; k < per_step.size(); ++k)
          for (int rx = 0; rx < rx_count; ++rx) {
            std::vector<RadarPath> paths;
            double l1 = 0;
            for (RadarPath p : per_step[k]) {
              if (p.rx_index != uint32_t(rx)) continue;
              p.amplitude *= loss_amp;
              l1 += std::abs(p.amplitude);
              paths.push_back(p);
            }
            const cd* x = &fused[(k * rx_count + rx) * n];
            if (paths.empty()) {
              for (int i = 0; i < n; ++i) c.silent_steps_zero = c.silent_steps_zero && x[i] == 0.0;
              continue;
            }
            c.paths += paths.size();
            ++c.steps_with_paths;
            std::vector<cd> direct(n);
            synthesize_direct(cfg.waveform, paths, direct.data());
            double err = 0;
            for (int i = 0; i < n; ++i) err = std::max(err, std::abs(x[i] - direct[i]));
            c.worst_ratio = std::max(c.worst_ratio, err / (1e-9 * l1));
          }
      },
      ground);
  return c;
}

// The preset's azimuth cuts (sinc with a far-sidelobe floor: every path in every step, the
// fused route through its common floor term) or Gaussian cuts without a floor (the log-domain
// gains, and paths beyond the launch extent dropped).
Json azimuth_cuts(bool floored) {
  if (floored) return Json::object();
  const Json gauss = {{"type", "gaussian"}, {"beamwidth_deg", 1.8}, {"sidelobe_floor_db", nullptr}};
  Json o;
  o["transmitter"]["antenna"]["azimuth"] = gauss;
  o["receivers"] =
      Json::array({Json{{"position_m", {0, 0, 0}},
                        {"antenna",
                         {{"azimuth", {{"type", "gaussian"}, {"beamwidth_deg", 1.8}}},
                          {"elevation", {{"type", "gaussian"}, {"beamwidth_deg", 1.8}}},
                          {"efficiency", 0.65}}}}});
  return o;
}

}  // namespace

TEST_CASE("fused gain weighting of scene_if matches scene_paths through the direct sum",
          "[radar][synthesis][fused]") {
  const bool floored = GENERATE(true, false);
  INFO((floored ? "preset sinc cuts with a far-sidelobe floor" : "Gaussian cuts, no floor"));
  SECTION("sector scan: trihedrals, a plate, one target high in elevation, rough ground") {
    // 7 steps 1 deg apart: every path is seen by ~5 steps (the -25 dB extent is +-2.6 deg).
    Json o = azimuth_cuts(floored);  // keeps its null (floor removal) for the preset merge
    o.merge_patch(sector_scan(-3, 3, 7));
    const RadarConfig cfg = navtech(o);
    World w;
    w.objects.push_back(trihedral_facing(0.1f, at_az_el(25, 0.7, 0), Vec3d::Zero()));
    w.objects.push_back(trihedral_facing(0.1f, at_az_el(40, -1.1, 1.3), Vec3d::Zero()));
    w.objects.push_back(plate_facing(0.3f, at_az_el(32, -2.0, -0.5)));
    // Rough dielectric ground 1.5 m below (diffuse scatterers and the image-method multipath).
    const GroundPlane g = add_rough_ground(w, 30, 20, 45, -1.5);
    TracingConfig tr;
    tr.ray_step_az_deg = tr.ray_step_el_deg = 0.05;
    tr.diffuse_cell_m = 0.5;
    const Comparison c = compare_routes(w, cfg, tr, g);
    std::printf(
        "fused vs direct, sector: %zu weighted paths in %zu steps, worst error %.3g x bound\n",
        c.paths, c.steps_with_paths, c.worst_ratio);
    CHECK(c.steps_with_paths == 7);
    CHECK(c.paths > 7 * 100);  // a real scene, not a handful of paths
    CHECK(c.worst_ratio < 1.0);
    CHECK(c.silent_steps_zero);
  }
  SECTION("full rotation: targets across 0 deg use the ring's wrap-around ranges") {
    const RadarConfig cfg = navtech(azimuth_cuts(floored));  // the preset's 400-step ring
    World w;
    w.objects.push_back(trihedral_facing(0.1f, at_az_el(20, 0.3, 0), Vec3d::Zero()));
    w.objects.push_back(trihedral_facing(0.1f, at_az_el(35, -1.5, -1.0), Vec3d::Zero()));
    TracingConfig tr = fine_tracing(0.05, -25.0);
    const Comparison c = compare_routes(w, cfg, tr);
    std::printf(
        "fused vs direct, ring: %zu weighted paths in %zu steps, worst error %.3g x bound\n",
        c.paths, c.steps_with_paths, c.worst_ratio);
    // Both sides of 0 deg (steps 0.45 deg + 0.9 k): at least 3 steps each way; with the floor
    // every step of the ring sees both targets.
    CHECK(c.steps_with_paths >= (floored ? 400u : 6u));
    CHECK(c.worst_ratio < 1.0);
    CHECK(c.silent_steps_zero);
  }
}

TEST_CASE("a target off boresight in elevation is weighted by the two-way elevation pattern",
          "[radar][fused]") {
  // Same trihedral at the same slant range, on boresight and 1.2 deg up (two-way -10.7 dB for the
  // 1.8 deg Gaussian cuts): the power ratio must be G_t,el(e) G_r,el(e), read from the antenna
  // pattern itself. Both azimuth-cut kinds, since the Gaussian one weights in the log domain.
  const bool sinc_az = GENERATE(false, true);
  Json o = sector_scan(0, 0, 1);
  if (sinc_az) {
    const Json sinc_cut = {{"type", "sinc"}, {"beamwidth_deg", 1.8}};
    o["transmitter"]["antenna"]["azimuth"] = sinc_cut;
    o["receivers"] =
        Json::array({Json{{"position_m", {0, 0, 0}},
                          {"antenna",
                           {{"azimuth", sinc_cut},
                            {"elevation", {{"type", "gaussian"}, {"beamwidth_deg", 1.8}}},
                            {"efficiency", 0.65}}}}});
  }
  const RadarConfig cfg = navtech(o);
  const int bin = 173;  // 30 m, on a bin centre
  const double range_m = bin * cfg.range_bin_m(), el_deg = 1.2;
  // 0.002 deg tubes: ~48 across the 5 cm trihedral (0.1 deg at 30 m). Launch down to -8 dB (the
  // high target's one-way gain is -5.4 dB); elevations limited to around each target. The power
  // is the mean over four phases of the tube grid (0, 1/4, 1/2, 3/4 of a tube): one phase alone
  // moves the boresight return by up to +-0.07 dB (a grid row along the trihedral's edges).
  auto power = [&](double e_deg) {
    World w;
    w.objects.push_back(trihedral_facing(0.05f, at_az_el(range_m, 0, e_deg), Vec3d::Zero()));
    TracingConfig tr = fine_tracing(0.002, -8.0);
    double sum = 0;
    for (int j = 0; j < 4; ++j) {
      tr.el_min_deg = e_deg - 0.2 - j * 0.0005;
      tr.el_max_deg = e_deg + 0.2;
      sum += target_power(render(w, cfg, tr), 0, bin);
    }
    return sum / 4;
  };
  const double e = core::deg_to_rad(el_deg);
  const double expect_db = cfg.tx_antenna.elevation.relative_gain_db(e) +
                           cfg.receivers[0].antenna.elevation.relative_gain_db(e);
  const double measured_db = 10 * std::log10(power(el_deg) / power(0.0));
  INFO((sinc_az ? "sinc" : "gaussian")
       << " azimuth: measured " << measured_db << " dB, pattern " << expect_db << " dB");
  // Measured within 0.02 dB. 0.2 dB bounds what is left of the tube-grid phase (+-0.07 dB for
  // one phase) and the second-order effect of the gain's variation across the trihedral (~+-0.9 dB
  // two-way over its +-0.05 deg, weighted symmetrically about the apex direction). Dropping the
  // elevation gain would read 0 dB instead of -10.7 dB.
  CHECK(expect_db == Approx(-10.7).margin(0.1));
  CHECK(std::fabs(measured_db - expect_db) < 0.2);
}
