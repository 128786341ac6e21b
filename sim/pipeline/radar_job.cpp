// Radar render job (radar_job.h).
#include "sim/pipeline/radar_job.h"

#include <chrono>
#include <cmath>
#include <map>

#include "recognition/frame_files.h"
#include "sim/core/atomic_file.h"
#include "sim/core/error.h"
#include "sim/core/progress.h"
#include "sim/core/units.h"
#include "sim/pipeline/output_folder.h"
#include "sim/pipeline/radar_products.h"
#include "sim/pipeline/radar_scene_view.h"

namespace raysense::pipeline {

namespace rec = raysense::recognition;

rec::RadiateLabel radar_footprint_label(rec::RadiateLabel l, const radar::PointSpreadWidths& psf) {
  const double r_m = std::hypot(l.centre_m.x, l.centre_m.y);
  const double a = l.heading_rad - std::atan2(l.centre_m.y, l.centre_m.x);
  const double p = 0.5 * psf.range_m, q = 0.5 * r_m * psf.azimuth_rad;
  const double c = std::abs(std::cos(a)), s = std::abs(std::sin(a));
  l.length_m += 2.0 * (p * c + q * s);
  l.width_m += 2.0 * (p * s + q * c);
  return l;
}

std::vector<rec::RadiateLabel> radiate_labels(const std::vector<scenes::GroundTruthObject>& truth,
                                              const core::Pose& sp,
                                              const radar::PointSpreadWidths* footprint) {
  const double sensor_yaw = scenes::yaw_of(sp.orientation);
  std::vector<rec::RadiateLabel> out;
  for (const auto& g : truth) {
    const core::Vec3d local =
        sp.to_local(core::Vec3d(g.bev.centre_xy_m.x(), g.bev.centre_xy_m.y(), sp.position_m.z()));
    rec::RadiateLabel l{g.name,         g.class_label, {local.x(), local.y()},
                        g.bev.length_m, g.bev.width_m, g.bev.angle_rad - sensor_yaw};
    out.push_back(footprint ? radar_footprint_label(l, *footprint) : l);
  }
  return out;
}

std::vector<rec::RadiateLabel> radiate_labels_as_traced(const scenes::Scene& scene,
                                                        std::size_t sensor_index,
                                                        const radar::RadarSensor& sensor,
                                                        bool dynamic, uint64_t frame_index) {
  const radar::ScanConfig& scan = sensor.config().scan;
  const double t_mid = sensor.trace_time_s(false, frame_index, 0);    // the whole scan's mid-time
  std::map<double, std::vector<scenes::GroundTruthObject>> truth_at;  // one per sector time
  auto truth = [&](double t) -> const std::vector<scenes::GroundTruthObject>& {
    auto it = truth_at.find(t);
    if (it == truth_at.end()) it = truth_at.emplace(t, scene.ground_truth(t)).first;
    return it->second;
  };
  std::vector<rec::RadiateLabel> out;
  for (std::size_t i = 0; i < truth(t_mid).size(); ++i) {
    // The object's step fixes the time, the time moves the object: two passes settle it
    // except within one sector-time's motion of a sector edge, where either side is right.
    double t = t_mid;
    for (int pass = 0; pass < 2; ++pass) {
      const core::Pose pose = scene.sensor_pose_at(sensor_index, t);
      const core::Vec2d c = truth(t)[i].bev.centre_xy_m;
      const core::Vec3d local = pose.to_local(core::Vec3d(c.x(), c.y(), pose.position_m.z()));
      // Scan azimuth: clockwise from the sensor's +x seen from above (scan.h).
      const double az_deg = core::rad_to_deg(std::atan2(-local.y(), local.x()));
      const double t_next = sensor.trace_time_s(dynamic, frame_index, scan.nearest_step(az_deg));
      if (t_next == t) break;
      t = t_next;
    }
    out.push_back(radiate_labels({truth(t)[i]}, scene.sensor_pose_at(sensor_index, t)).at(0));
  }
  return out;
}

rec::RadiateMeta radiate_meta(const scenes::Scene& scene) {
  rec::RadiateMeta m;
  const std::string& w = scene.environment.weather;
  m.type = w;
  m.set = (w == "rain" || w == "fog" || w == "snow") ? "train_good_and_bad_weather"
                                                     : "train_good_weather";
  return m;
}

namespace {
core::Json run_config(const scenes::Scene& scene, const RadarJobOptions& opt,
                      const radar::RadarSensor& sensor, double attenuation_db_km) {
  return {{"scene", scene.file},
          {"sensor", opt.sensor_name},
          {"radar", sensor.config().resolved},
          {"frames", opt.frames},
          {"start_time_s", opt.start_time_s},
          {"attenuation_db_km", attenuation_db_km},
          {"tracing", radar::to_json(sensor.tracing())},
          {"outputs", radar_outputs_json(sensor.config())}};
}

core::Json stats_json(const radar::RadarRenderStats& s) {
  return {{"tubes", s.sbr.tubes},
          {"hits", s.sbr.hits},
          {"visibility_rays", s.sbr.visibility_rays},
          {"paths", s.sbr.paths},
          {"weighted_paths", s.weighted_paths},
          {"trace_s", s.trace_s},
          {"weight_s", s.weight_s},
          {"signal_s", s.signal_s}};
}
}  // namespace

RadarJobResult run_radar_job(const scenes::Scene& scene, std::size_t sensor_index,
                             const RadarJobOptions& opt) {
  const auto t_start = std::chrono::steady_clock::now();
  if (opt.frames < 1)
    throw InputError("", "--frames", std::to_string(opt.frames), "at least 1 frame");
  const radar::RadarSensor sensor = make_radar_sensor(scene, sensor_index);
  const radar::RadarConfig& cfg = sensor.config();
  const uint64_t seed = opt.seed.value_or(scene.seed);
  const double period_s = cfg.scan.scan_period_s();
  RadarSceneBinding binding(scene, sensor_index, cfg, opt.start_time_s);

  // Every input is checked; from here on the folder is written.
  const std::string out = opt.out_dir;
  prepare_output_folder(out, opt.overwrite);
  RunRecord record(out, run_config(scene, opt, sensor, binding.view().attenuation_db_km), seed);
  rec::RadiateSequenceWriter radiate(out, radiate_layout(cfg), radiate_meta(scene));
  core::make_directories(out + "/Navtech_Polar_power");
  if (opt.raw_if) core::make_directories(out + "/raw_if");
  if (opt.oxford) core::make_directories(out + "/oxford_polar");

  RadarJobResult result;
  core::Progress progress("radar " + opt.sensor_name, std::size_t(opt.frames), opt.quiet);
  for (int f = 0; f < opt.frames; ++f) {
    const double t0 = opt.start_time_s + f * period_s;
    const double t_mid = t0 + 0.5 * period_s;
    const core::Pose pose = binding.sensor_pose(t_mid);
    radar::RadarRenderOptions ro;
    ro.keep_raw_if = opt.raw_if;
    // The frame index in the RNG keys is the absolute scan number, so frame k renders the same
    // whether it is rendered alone or in a sequence.
    const uint64_t frame_index = uint64_t(std::llround(t0 / period_s));
    const radar::RadarFrame frame =
        sensor.render(binding.view(), pose, seed, frame_index, ro, &result.stats);
    const int n = radiate.add_frame(
        frame.polar_u8[0], t0,
        radiate_labels_as_traced(scene, sensor_index, sensor, binding.dynamic(), frame_index));
    write_polar_power_exr(rec::frame_file(out + "/Navtech_Polar_power", n, "exr"), frame);
    if (opt.raw_if) write_raw_if_npy(rec::frame_file(out + "/raw_if", n, "npy"), frame);
    if (opt.oxford)
      write_oxford_polar_png(rec::frame_file(out + "/oxford_polar", n, "png"), frame, 0,
                             int64_t(t0 * 1e6));
    ++result.frames;
    progress.advance();
  }
  progress.finish();
  radiate.finish();
  result.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  record.complete(stats_json(result.stats), result.wall_time_s);
  return result;
}

}  // namespace raysense::pipeline
