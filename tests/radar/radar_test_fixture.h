// Shared fixture of the whole-radar tests: a Navtech preset made noise-free in effect (sector
// scans: sector_scan, sensors/radar/scan.h); the minimal world, render helper and measurements are
// validation/radar_world.h's (the validation checks use them with their own radar).
#pragma once

#include <algorithm>
#include <cmath>
#include <optional>

#include "sensors/radar/presets.h"
#include "sensors/radar/radar_sensor.h"
#include "sensors/radar/scan.h"
#include "tests/common/canonical_meshes.h"
#include "validation/radar_world.h"

namespace raysense::testing {
using namespace raysense::radar;
using namespace raysense::validation;
using core::Json;
using core::Vec3d;

// Navtech preset with test overrides: strong transmitter (SNR >> 40 dB, so thermal noise does not
// bias the physics checks), a linear receiver (no ADC saturation: the physics checks read the
// returns' true power), no leakage ring, no empirical background floor, and the given scan.
inline RadarConfig navtech(const Json& extra) {
  Json o = Json::parse(R"({"transmitter": {"power_w": 1000.0}, "leakage": {"enabled": false},
                           "receiver_chain": {"adc_full_scale_dbw": null},
                           "background_clutter": {"enabled": false}})");
  o.merge_patch(extra);
  return load_radar_preset("navtech_cts350x", core::JsonView(o, "test"));
}

}  // namespace raysense::testing
