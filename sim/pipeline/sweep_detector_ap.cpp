// The detector_ap sweep measure (sweep_detector_ap.h).
#include "sim/pipeline/sweep_detector_ap.h"

#include <limits>

#include "recognition/metrics.h"
#include "sim/core/error.h"
#include "sim/core/rng.h"
#include "sim/pipeline/dataset_radar.h"
#include "sim/pipeline/radar_job.h"
#include "sim/pipeline/radar_products.h"
#include "sim/pipeline/radar_scene_view.h"

namespace raysense::pipeline {
namespace {

namespace rec = recognition;
using core::Json;

// Scenario `sequence` with the base scene laid over it.
Json street_scene(const SweepConfig& c, const SweepPoint& p, const SweepMeasure& m,
                  std::size_t sequence, double duration_s) {
  Json scene =
      scenes::sample_street_scene(m.scenario, c.seed, sequence, m.weather, duration_s).scene;
  scene["seed"] = c.seed;  // as the radiate dataset seeds its scenes
  for (const auto& [key, value] : p.doc.at("scene").items()) {
    if (key == "objects") {
      for (const Json& o : value) scene["objects"].push_back(o);
    } else if (key == "trajectory") {
      scene["trajectory"].merge_patch(value);
    } else if (key != "description") {
      scene[key] = value;
    }
  }
  return scene;
}

// The detector's polar geometry of a full-rotation scan of this radar (RADIATE conventions).
rec::RadiateGeometry detector_geometry(const radar::RadarConfig& cfg) {
  const rec::RadiateLayout layout = radiate_layout(cfg);
  rec::RadiateGeometry g;
  g.range_res_m = layout.polar.range_bin_m;
  g.azimuths = cfg.scan.azimuth_count;
  g.range_bins = cfg.range_bins();
  g.cartesian_size_px = layout.cartesian.size_px;
  g.azimuth_offset_cols = layout.polar.first_azimuth_deg / layout.polar.azimuth_step_deg;
  return g;
}

}  // namespace

std::vector<SweepRow> detector_ap_rows(const SweepConfig& c, const SweepPoint& p,
                                       const SweepMeasure& m, bool render_it) {
  // The point's radar, parsed with a first scenario (the base scene may hold no objects); the
  // scenarios are then sampled for the scan period it gives.
  SweepPoint q = p;
  q.doc["scene"] = street_scene(c, p, m, 0, 1.0);
  const radar::RadarConfig cfg =
      make_radar_sensor(scene_for_point(c, q, Json::array()), 0).config();
  if (!cfg.scan.full_rotation)
    throw InputError(c.file, m.pointer + "/type", "\"detector_ap\" with a sector scan",
                     "a full-rotation scan (the detector reads 360 deg polar frames)");
  rec::DetectorConfig det = m.detector;
  if (!m.detector_db_per_count) det.db_per_count = 1.0 / cfg.output.scale_per_db;
  const rec::RadiateGeometry g = detector_geometry(cfg);
  const rec::CartesianGrid grid = radiate_layout(cfg).cartesian;
  const double duration_s = cfg.scan.scan_period_s() * m.frames_per_sequence;
  std::vector<rec::ScoredBox> preds, truth;
  int frame = 0;
  for (std::size_t s = 0; s < std::size_t(m.sequences); ++s) {
    q.doc["scene"] = street_scene(c, p, m, s, duration_s);
    const scenes::Scene scene = scene_for_point(c, q, Json::array());
    if (!render_it) continue;
    // Radar noise keyed per sequence, as the radiate dataset keys it.
    const uint64_t seq_seed = core::hash_keys(c.seed, {uint64_t(s)})[0];
    for (int k = 0; k < m.frames_per_sequence; ++k, ++frame) {
      const RenderedScan r = render_radar_scan(scene, seq_seed, uint64_t(k));
      for (const rec::Detection& d : rec::detect_polar(r.frame.polar_u8.at(0), g, det))
        preds.push_back({frame, d.box_px, d.score, "object"});
      for (const rec::RadiateLabel& l : r.labels)
        if (const auto b = rec::radiate_box(l, grid))
          truth.push_back({frame, rec::radiate_to_pixel_box(*b), 1.0, "object"});
    }
  }
  if (!render_it) return {};
  const rec::PrResult pr = rec::evaluate_detections(preds, truth, m.iou);
  const double precision = pr.predictions > 0 ? double(pr.true_positives) / double(pr.predictions)
                                              : std::numeric_limits<double>::quiet_NaN();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  return {{p.index, m.name, "ap_all_point", "", nan, pr.ap_all_point, "1"},
          {p.index, m.name, "ap_11point", "", nan, pr.ap_11point, "1"},
          {p.index, m.name, "recall", "", nan, pr.final_recall(), "1"},
          {p.index, m.name, "precision", "", nan, precision, "1"},
          {p.index, m.name, "ground_truths", "", nan, double(pr.ground_truths), "count"},
          {p.index, m.name, "predictions", "", nan, double(pr.predictions), "count"},
          {p.index, m.name, "true_positives", "", nan, double(pr.true_positives), "count"}};
}

}  // namespace raysense::pipeline
