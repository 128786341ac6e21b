#include "sim/pipeline/dataset_radar.h"

#include "sensors/radar/presets.h"
#include "sim/core/error.h"
#include "sim/pipeline/radar_products.h"
#include "sim/pipeline/radar_scene_view.h"
#include "sim/pipeline/render_frame.h"

namespace raysense::pipeline {
using core::Json;

Json DatasetRadar::resolved() const {
  return Json{{"preset", preset}, {"overrides", overrides}, {"tracing", tracing}};
}

DatasetRadar parse_dataset_radar(const core::JsonView& v, const std::string& default_preset) {
  v.check_keys({"preset", "overrides", "tracing"});
  DatasetRadar r;
  r.preset = v.string_or("preset", default_preset);
  bool known = false;
  for (const auto& n : radar::radar_preset_names()) known = known || n == r.preset;
  if (!known) {
    std::string names;
    for (const auto& n : radar::radar_preset_names()) names += (names.empty() ? "" : ", ") + n;
    v.fail_at("preset", "\"" + r.preset + "\"", "a radar preset: " + names);
  }
  if (auto o = v.child_opt("overrides")) {
    o->require_object();
    r.overrides = o->raw();
  }
  r.config = radar::load_radar_preset(
      r.preset, core::JsonView(r.overrides, v.file(), v.pointer_of("overrides")));
  if (auto t = v.child_opt("tracing")) {
    radar::parse_tracing(*t);
    r.tracing = t->raw();
  }
  return r;
}

Json radar_sensor_json(const DatasetRadar& radar, const Json& pose_json, const Json& extra) {
  Json ov = radar.overrides;
  ov.merge_patch(extra);
  if (!radar.tracing.empty()) ov["tracing"] = radar.tracing;
  return Json{{"name", "radar"}, {"preset", radar.preset}, {"pose", pose_json}, {"overrides", ov}};
}

RenderedScan render_radar_scan(const scenes::Scene& scene, uint64_t seed, uint64_t scan_index) {
  // The one per-frame radar render (render_frame.h), as `raysense render` does it.
  RadarFrameRender r = render_radar_frame(scene, 0, scan_index, seed, false);
  RenderedScan s;
  s.config = make_radar_sensor(scene, 0).config();
  s.t_mid_s = r.time_s + 0.5 * r.period_s;
  s.sensor_pose = r.sensor_pose;
  s.labels = std::move(r.labels);
  s.frame = std::move(r.frame);
  return s;
}

cv::Mat cartesian_of(const RenderedScan& s, int rx, const recognition::CartesianGrid& grid) {
  return recognition::polar_to_cartesian(s.frame.polar_u8.at(std::size_t(rx)),
                                         radiate_layout(s.config).polar, grid);
}

}  // namespace raysense::pipeline
