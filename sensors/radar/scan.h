// Mechanical scan: full 360 deg rotation or a sector, the azimuth of each step and the time it
// is acquired at. Azimuth 0 = sensor +x, increasing clockwise seen from above (docs/design.md §2).
#pragma once

#include "sim/core/json_io.h"

namespace raysense::radar {

struct ScanConfig {
  bool full_rotation = true;
  double start_az_deg = 0.0;    // azimuth of step 0
  double stop_az_deg = 0.0;     // sector only: azimuth of the last step (inclusive)
  int azimuth_count = 0;        // steps per scan
  double rotation_rate_hz = 0;  // full: revolutions per second
  double scan_rate_deg_s = 0;   // sector: antenna angular rate while sweeping
  double flyback_time_s = 0.0;  // sector only: dead time between sweeps
  // The antenna turns while it transmits a step's chirps: its sinc azimuth cuts are averaged
  // over the angle swept by the chirps (parse_radar_config sets PatternCut::dwell_smear_deg;
  // Gaussian and tabulated cuts are taken as already measured on the turning antenna).
  bool integrate_rotation = false;

  double azimuth_step_deg() const;
  double azimuth_deg(int step) const;  // in [0, 360) for a full scan
  double azimuth_rad(int step) const;
  // The step whose azimuth is nearest to az_deg (a sector's end step beyond its ends).
  int nearest_step(double az_deg) const;
  double azimuth_time_s() const;  // dwell of one azimuth step
  double scan_period_s() const;   // one scan (frame) including flyback
  // Start of the acquisition of step `step` in frame `frame` (frames back to back from t = 0).
  double acquisition_time_s(uint64_t frame, int step) const;
  void check() const;  // InputError at "/key"
};

// {"mode": "full"|"sector", "azimuth_count", "start_az_deg", "stop_az_deg" (sector),
//  "rotation_rate_hz" (full) | "scan_rate_deg_s" + optional "flyback_time_s" (sector),
//  optional "integrate_rotation" (bool, default false)}
ScanConfig parse_scan(const core::JsonView& v);

// {"scan": a sector from start to stop azimuth (inclusive) in azimuth_count steps at 1 deg/s}: a
// merge patch for a radar config (presets.h overrides, validation::reference_radar) that tests
// and single-frame checks aim with. The rate only sets acquisition times.
core::Json sector_scan(double start_az_deg, double stop_az_deg, int azimuth_count);

}  // namespace raysense::radar
