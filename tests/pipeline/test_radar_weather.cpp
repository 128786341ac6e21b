// Weather reaches the radar through the real scene path: a scene's "environment" ->
// atmosphere::weather_for_environment -> RadarSceneBinding (attenuation at the preset's frequency
// and polarisation) -> the rendered frame. Also: the detector's grey-level scale is the preset's.
#include <catch2/catch.hpp>

#include <cmath>

#include "recognition/detector.h"
#include "scenes/scene.h"
#include "sensors/radar/presets.h"
#include "sim/core/units.h"
#include "sim/pipeline/radar_scene_view.h"

using namespace raysense;

namespace {

// A 5 cm square trihedral (symmetry axis +x, turned by yaw 180 to face the radar at the origin)
// 50 m out on boresight (range bin 288 centre), and a one-azimuth Navtech sector scan with a
// strong transmitter (SNR >> 40 dB), fine tubes, no leakage / floor / volume clutter.
core::Json scene_doc(const core::Json& environment) {
  const double R = 288 * 0.173611;
  return core::Json{{"environment", environment},
                    {"objects",
                     {{{"name", "cr"},
                       {"mesh", {{"builtin", "trihedral_square"}, {"params", {{"edge_m", 0.05}}}}},
                       {"material", "metal"},
                       {"pose", {{"position_m", {R, 0, 0}}, {"yaw_deg", 180}}}}}},
                    {"sensors",
                     {{{"name", "radar"},
                       {"preset", "navtech_cts350x"},
                       {"overrides",
                        {{"transmitter", {{"power_w", 1000.0}}},
                         // A linear receiver: the 1 kW trihedral would saturate the preset's
                         // ADC and hide the attenuation under the clipped full scale.
                         {"receiver_chain", {{"adc_full_scale_dbw", nullptr}}},
                         {"leakage", {{"enabled", false}}},
                         {"background_clutter", {{"enabled", false}}},
                         {"scan",
                          {{"mode", "sector"},
                           {"start_az_deg", 0.0},
                           {"stop_az_deg", 0.0},
                           {"azimuth_count", 1},
                           {"scan_rate_deg_s", 1.0}}},
                         {"tracing",
                          {{"ray_step_az_deg", 0.002},
                           {"ray_step_el_deg", 0.002},
                           {"launch_threshold_db", -1.0},
                           {"volume_clutter", false}}}}}}}}};
}

// Hann main-lobe power (+-3 bins) of the trihedral, as tests/radar/radar_test_fixture.h sums it.
double trihedral_power(const scenes::Scene& scene) {
  const radar::RadarSensor sensor = pipeline::make_radar_sensor(scene, 0);
  pipeline::RadarSceneBinding binding(scene, 0, sensor.config(), 0.0);
  const radar::RadarFrame f = sensor.render(binding.view(), binding.sensor_pose(0.0), 7, 0);
  double p = 0;
  for (int r = 288 - 3; r <= 288 + 3; ++r) p += f.power_w[0].at<float>(r, 0);
  return p;
}

}  // namespace

TEST_CASE("rain in the scene file costs the trihedral 2 gamma R (ITU-R P.838-3)",
          "[pipeline][radar][weather]") {
  // Independent reference: P.838-3 horizontal coefficients at 77 GHz, k = 1.132, alpha = 0.718
  // (docs/physics_reference.md, "Atmosphere"): gamma = k R^alpha = 11.43 dB/km at 25 mm/h. The
  // preset's centre frequency (76.4 GHz) changes gamma by < 0.5 % (< 0.006 dB here). Gas
  // attenuation is the same in both scenes (same air temperature, humidity, pressure) and
  // cancels. The triple-bounce path is 2R plus a few cm inside the trihedral (< 0.002 dB); the
  // render is otherwise identical (same seed): 0.01 dB covers those (measured 0.004 dB).
  const double R_m = 288 * 0.173611, gamma_db_km = 1.132 * std::pow(25.0, 0.718);
  const scenes::Scene clear = scenes::parse_scene(scene_doc({{"weather", "sunny"}}), "clear.json");
  const scenes::Scene rain =
      scenes::parse_scene(scene_doc({{"weather", "rain"}, {"rain_rate_mm_h", 25.0}}), "rain.json");
  const double loss_db = 10 * std::log10(trihedral_power(clear) / trihedral_power(rain));
  INFO("loss " << loss_db << " dB, 2 gamma R " << 2 * gamma_db_km * R_m / 1000 << " dB");
  CHECK(loss_db == Approx(2 * gamma_db_km * R_m / 1000).margin(0.01));
}

TEST_CASE("the detector's dB per grey level is the Navtech preset's calibrated output stage",
          "[pipeline][conventions]") {
  // One constant for one radar: recognition (which must not depend on sensors) restates it, and
  // this check keeps the two equal; `raysense detect` reads it from the preset directly.
  const radar::RadarConfig navtech = radar::load_radar_preset("navtech_cts350x");
  CHECK(recognition::DetectorConfig{}.db_per_count ==
        Approx(1.0 / navtech.output.scale_per_db).epsilon(1e-12));
}
