// Radar performance on a reference scene (`raysense bench`, bench/): the full scan split into
// trace / fused weighting + synthesis / signal chain, and the engine against bare Embree on
// exactly the Embree queries the engine issued (recorded once, replayed by kind and query type),
// the two interleaved run by run so machine load affects both alike. Figures are medians over the
// repetitions.
#pragma once

#include <string>

#include "scenes/scene.h"

namespace raysense::pipeline {

struct RayKindFigure {
  std::size_t rays = 0;  // Embree queries of this kind the engine issued in one scan
  double raw_s = 0;      // median bare-Embree replay time of exactly those queries
};

struct RadarBenchResult {
  int threads = 0, repeats = 0;
  double load_before = 0, load_after = 0;  // 1-minute load average (/proc/loadavg)
  std::size_t triangles = 0;
  double scene_build_s = 0;
  double scan_s = 0, trace_s = 0, weight_s = 0, signal_s = 0;  // medians
  std::size_t tubes = 0, hits = 0, paths = 0, weighted_paths = 0;
  // rtcIntersect1: primary, bounce, the visibility walks' steps (scenes with volumes);
  // rtcOccluded1: visibility in scenes without volumes (trace::RayLog).
  RayKindFigure primary, bounce, visibility_intersect, visibility_occluded;
  std::size_t visibility_rays = 0;             // visibility rays behind those queries
  std::size_t engine_closest_hit_queries = 0;  // the engine's own count (SbrStats), the check
  std::size_t rays() const {
    return primary.rays + bounce.rays + visibility_intersect.rays + visibility_occluded.rays;
  }
  double raw_s() const {
    return primary.raw_s + bounce.raw_s + visibility_intersect.raw_s + visibility_occluded.raw_s;
  }
  // Engine speed relative to bare Embree on the same queries: raw replay time / engine trace
  // time.
  double engine_over_raw() const { return raw_s() / trace_s; }
};

RadarBenchResult bench_radar(const scenes::Scene& scene, std::size_t sensor_index, int repeats);
std::string format_radar_bench(const RadarBenchResult& r);

}  // namespace raysense::pipeline
