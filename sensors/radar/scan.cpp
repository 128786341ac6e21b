// Scan geometry and timing.
#include "sensors/radar/scan.h"

#include <algorithm>
#include <cmath>

#include "sensors/radar/config_util.h"
#include "sim/core/error.h"
#include "sim/core/units.h"

namespace raysense::radar {

double ScanConfig::azimuth_step_deg() const {
  if (full_rotation) return 360.0 / azimuth_count;
  return azimuth_count > 1 ? (stop_az_deg - start_az_deg) / (azimuth_count - 1) : 0.0;
}

double ScanConfig::azimuth_deg(int step) const {
  const double a = start_az_deg + step * azimuth_step_deg();
  if (!full_rotation) return a;
  const double w = std::fmod(a, 360.0);
  return w < 0.0 ? w + 360.0 : w;
}

double ScanConfig::azimuth_rad(int step) const { return core::deg_to_rad(azimuth_deg(step)); }

int ScanConfig::nearest_step(double az_deg) const {
  const double step_deg = azimuth_step_deg();
  if (step_deg == 0.0) return 0;
  const double k = std::round((az_deg - start_az_deg) / step_deg);
  if (full_rotation) {
    const long n = azimuth_count, m = long(k) % n;
    return int(m < 0 ? m + n : m);
  }
  return int(std::clamp(k, 0.0, double(azimuth_count - 1)));
}

double ScanConfig::azimuth_time_s() const {
  if (full_rotation) return 1.0 / (rotation_rate_hz * azimuth_count);
  // A one-step sector dwells for one nominal step of 1 deg's worth of travel at the scan rate.
  const double step = azimuth_count > 1 ? std::abs(azimuth_step_deg()) : 1.0;
  return step / scan_rate_deg_s;
}

double ScanConfig::scan_period_s() const {
  if (full_rotation) return 1.0 / rotation_rate_hz;
  return azimuth_count * azimuth_time_s() + flyback_time_s;
}

double ScanConfig::acquisition_time_s(uint64_t frame, int step) const {
  return static_cast<double>(frame) * scan_period_s() + step * azimuth_time_s();
}

void ScanConfig::check() const {
  if (azimuth_count < 1 || azimuth_count > 100000) {
    throw InputError("", "/azimuth_count", std::to_string(azimuth_count),
                     "an integer in [1, 100000]");
  }
  if (full_rotation) {
    if (!(rotation_rate_hz > 0.0)) {
      throw InputError("", "/rotation_rate_hz", core::Json(rotation_rate_hz).dump(),
                       "a rotation rate > 0 Hz");
    }
    return;
  }
  if (!(scan_rate_deg_s > 0.0)) {
    throw InputError("", "/scan_rate_deg_s", core::Json(scan_rate_deg_s).dump(),
                     "a scan rate > 0 deg/s");
  }
  if (!(std::abs(stop_az_deg - start_az_deg) <= 360.0) ||
      (azimuth_count > 1 && stop_az_deg == start_az_deg)) {
    throw InputError("", "/stop_az_deg", core::Json(stop_az_deg).dump(),
                     "a sector end != start_az_deg, at most 360 deg from it");
  }
  if (!(flyback_time_s >= 0.0)) {
    throw InputError("", "/flyback_time_s", core::Json(flyback_time_s).dump(), "a time >= 0 s");
  }
}

ScanConfig parse_scan(const core::JsonView& v) {
  const std::string mode = v.string("mode");
  ScanConfig s;
  if (mode == "full") {
    detail::check_section_keys(
        v, {"mode", "azimuth_count", "start_az_deg", "rotation_rate_hz", "integrate_rotation"});
    s.full_rotation = true;
    s.rotation_rate_hz = v.number("rotation_rate_hz");
  } else if (mode == "sector") {
    detail::check_section_keys(v, {"mode", "azimuth_count", "start_az_deg", "stop_az_deg",
                                   "scan_rate_deg_s", "flyback_time_s", "integrate_rotation"});
    s.full_rotation = false;
    s.stop_az_deg = v.number("stop_az_deg");
    s.scan_rate_deg_s = v.number("scan_rate_deg_s");
    s.flyback_time_s = v.number_or("flyback_time_s", 0.0);
  } else {
    v.fail_at("mode", "\"" + mode + "\"", "\"full\" or \"sector\"");
  }
  s.azimuth_count = static_cast<int>(detail::integer_in(v, "azimuth_count", 1, 100000));
  s.integrate_rotation = v.boolean_or("integrate_rotation", false);
  s.start_az_deg = v.number_in_or("start_az_deg", -360.0, 360.0, 0.0);
  try {
    s.check();
  } catch (const InputError& e) {
    throw e.with_prefix(v.file(), v.pointer());
  }
  return s;
}

core::Json sector_scan(double start_az_deg, double stop_az_deg, int azimuth_count) {
  return {{"scan",
           {{"mode", "sector"},
            {"start_az_deg", start_az_deg},
            {"stop_az_deg", stop_az_deg},
            {"azimuth_count", azimuth_count},
            {"scan_rate_deg_s", 1.0}}}};
}

}  // namespace raysense::radar
