// The radar of a dataset config ({"preset", "overrides", "tracing"}), checked strictly at the
// config's JSON pointers, and one rendered scan of a generated scene with that radar.
#pragma once

#include <cstdint>
#include <string>

#include "recognition/polar_cartesian.h"
#include "recognition/radiate_io.h"
#include "scenes/scene.h"
#include "sensors/radar/radar_frame.h"
#include "sensors/radar/radar_sensor.h"
#include "sim/core/json_io.h"

namespace raysense::pipeline {

struct DatasetRadar {
  std::string preset;
  core::Json overrides = core::Json::object();  // merge patch on the preset
  core::Json tracing = core::Json::object();    // radar::parse_tracing keys
  radar::RadarConfig config;                    // preset + overrides, parsed
  core::Json resolved() const;
};

// Parses v = {"preset", "overrides", "tracing"} (all optional but preset's default).
DatasetRadar parse_dataset_radar(const core::JsonView& v, const std::string& default_preset);

// The scene-file "sensors" entry for this radar at `pose_json`, with `extra_overrides` (a merge
// patch the kind computes, e.g. a scan sector) applied after the user's overrides.
core::Json radar_sensor_json(const DatasetRadar& radar, const core::Json& pose_json,
                             const core::Json& extra_overrides = core::Json::object());

// Scan number `scan_index` of scene sensor 0: it starts at scan_index x scan period (the engine
// times every azimuth step from the scan number, so actors and ego move during the scan as on
// the rotating sensor); the noise is keyed by (seed, scan_index).
struct RenderedScan {
  radar::RadarFrame frame;
  radar::RadarConfig config;  // as rendered (preset + overrides)
  core::Pose sensor_pose;
  double t_mid_s = 0;
  // Body labels where the scan shows each object (radiate_labels_as_traced).
  std::vector<recognition::RadiateLabel> labels;
};
RenderedScan render_radar_scan(const scenes::Scene& scene, uint64_t seed, uint64_t scan_index);

// Receiver rx of a scan remapped to a Cartesian grid (sensor at its centre, +x up).
cv::Mat cartesian_of(const RenderedScan& s, int rx, const recognition::CartesianGrid& grid);

}  // namespace raysense::pipeline
