#include "sim/pipeline/radar_bench.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <memory>
#include <vector>

#include "sensors/radar/ray_replay.h"
#include "sim/core/parallel.h"
#include "sim/pipeline/radar_scene_view.h"
#include "sim/trace/ray_log.h"

namespace raysense::pipeline {
using Clock = std::chrono::steady_clock;

namespace {
double load_1min() {
  std::ifstream f("/proc/loadavg");
  double l = 0;
  f >> l;
  return l;
}
double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}
template <typename F>
double seconds(F&& f) {
  const auto t0 = Clock::now();
  f();
  return std::chrono::duration<double>(Clock::now() - t0).count();
}
}  // namespace

RadarBenchResult bench_radar(const scenes::Scene& scene, std::size_t sensor_index, int repeats) {
  RadarBenchResult r;
  r.threads = core::ThreadScope::max_threads();
  r.repeats = std::max(1, repeats);
  r.load_before = load_1min();
  const radar::RadarSensor sensor = make_radar_sensor(scene, sensor_index);
  std::unique_ptr<RadarSceneBinding> binding;
  r.scene_build_s = seconds([&] {
    binding = std::make_unique<RadarSceneBinding>(scene, sensor_index, sensor.config(), 0.0);
  });
  r.triangles = binding->view().trace->triangle_count();
  const core::Pose pose = binding->sensor_pose(0.0);
  // Static benchmark: no motion sectors, one trace per scan.
  binding->view().set_time = nullptr;
  binding->view().sensor_pose_at = nullptr;
  const trace::TraceScene& tracer = *binding->view().trace;

  // Untimed scan that records every ray the engine casts (also warms caches and allocators).
  trace::RayLog log;
  {
    radar::RadarRenderOptions opt;
    opt.ray_log = &log;
    radar::RadarRenderStats st;
    sensor.render(binding->view(), pose, scene.seed, 0, opt, &st);
    r.engine_closest_hit_queries = st.sbr.closest_hit_rays;
  }
  // The queries behind the visibility rays (each step of a walk through foliage, or one
  // occlusion query), checked against the engine's own count of its closest-hit queries.
  radar::expand_visibility_queries(tracer, binding->view().surfaces, log);
  r.primary.rays = log.primary.size();
  r.bounce.rays = log.bounce.size();
  r.visibility_intersect.rays = log.visibility_intersect.size();
  r.visibility_occluded.rays = log.visibility_occluded.size();
  r.visibility_rays = log.visibility.size();

  std::vector<double> scan, trace_t, weight, signal, raw_p, raw_b, raw_vi, raw_vo;
  auto run_engine = [&] {
    radar::RadarRenderStats st;
    scan.push_back(seconds([&] { sensor.render(binding->view(), pose, scene.seed, 0, {}, &st); }));
    trace_t.push_back(st.trace_s);
    weight.push_back(st.weight_s);
    signal.push_back(st.signal_s);
    r.tubes = st.sbr.tubes;
    r.hits = st.sbr.hits;
    r.paths = st.sbr.paths;
    r.weighted_paths = st.weighted_paths;
  };
  auto run_raw = [&] {
    raw_p.push_back(seconds([&] { tracer.replay_intersect(log.primary); }));
    raw_b.push_back(seconds([&] { tracer.replay_intersect(log.bounce); }));
    raw_vi.push_back(seconds([&] { tracer.replay_intersect(log.visibility_intersect); }));
    raw_vo.push_back(seconds([&] { tracer.replay_occluded(log.visibility_occluded); }));
  };
  // Interleaved, alternating which side goes first, so load drifts hit both alike.
  for (int i = 0; i < r.repeats; ++i) {
    if (i % 2 == 0) {
      run_engine();
      run_raw();
    } else {
      run_raw();
      run_engine();
    }
  }
  r.scan_s = median(scan);
  r.trace_s = median(trace_t);
  r.weight_s = median(weight);
  r.signal_s = median(signal);
  r.primary.raw_s = median(raw_p);
  r.bounce.raw_s = median(raw_b);
  r.visibility_intersect.raw_s = median(raw_vi);
  r.visibility_occluded.raw_s = median(raw_vo);
  r.load_after = load_1min();
  return r;
}

std::string format_radar_bench(const RadarBenchResult& r) {
  std::string out;
  char buf[512];
  auto line = [&](const char* fmt, auto... a) {
    std::snprintf(buf, sizeof buf, fmt, a...);
    out += buf;
  };
  line("threads                     %d (medians of %d interleaved runs, load %.2f -> %.2f)\n",
       r.threads, r.repeats, r.load_before, r.load_after);
  line("triangles                   %zu\n", r.triangles);
  line("scene build                 %.3f s\n", r.scene_build_s);
  line("scan time                   %.1f ms (trace %.1f, weighting+synthesis %.1f, signal %.1f)\n",
       r.scan_s * 1e3, r.trace_s * 1e3, r.weight_s * 1e3, r.signal_s * 1e3);
  line("tubes / hits                %zu / %zu\n", r.tubes, r.hits);
  line("paths / weighted paths      %zu / %zu\n", r.paths, r.weighted_paths);
  line("Embree queries the engine issued, replayed as issued with bare Embree (TBB):\n");
  auto kind = [&](const char* name, const RayKindFigure& k) {
    line("  %-22s %9zu  bare %7.1f ms = %6.2f Mq/s  (%4.1f %% of engine trace time)\n", name,
         k.rays, k.raw_s * 1e3, k.raw_s > 0 ? k.rays / k.raw_s / 1e6 : 0.0,
         100 * k.raw_s / r.trace_s);
  };
  kind("primary   rtcIntersect1", r.primary);
  kind("bounce    rtcIntersect1", r.bounce);
  kind("visib.    rtcIntersect1", r.visibility_intersect);
  kind("visib.    rtcOccluded1", r.visibility_occluded);
  line("  %-22s %9zu  bare %7.1f ms = %6.2f Mq/s\n", "all", r.rays(), r.raw_s() * 1e3,
       r.rays() / r.raw_s() / 1e6);
  line("  (visibility: %zu rays; in scenes with volumes each is a walk of rtcIntersect1)\n",
       r.visibility_rays);
  line("  rtcIntersect1 replayed %zu, counted by the engine %zu (%s)\n",
       r.primary.rays + r.bounce.rays + r.visibility_intersect.rays, r.engine_closest_hit_queries,
       r.primary.rays + r.bounce.rays + r.visibility_intersect.rays == r.engine_closest_hit_queries
           ? "the same"
           : "MISMATCH");
  line("engine                      %.2f Mq/s over its trace time %.1f ms\n",
       r.rays() / r.trace_s / 1e6, r.trace_s * 1e3);
  line("engine / bare Embree        %.1f %% (same queries, same scene, interleaved)\n",
       100 * r.engine_over_raw());
  return out;
}

}  // namespace raysense::pipeline
