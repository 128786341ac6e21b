// Google Benchmark of the radar on the street example (scene sensor "radar", Navtech CTS350-X
// preset: 400 azimuth steps, 3 bounces): one full scan with the trace scene prebuilt (scene
// build excluded), split into trace / fused weighting + synthesis / signal chain; the engine
// against bare Embree on exactly the Embree queries it issued (recorded once by kind and query
// type: primary, bounce, visibility walks' rtcIntersect1, visibility rtcOccluded1; replayed
// with TraceScene::replay_*, interleaved with the scans); and the signal
// chain alone (IF synthesis + range FFT + output stage, process_scan on the scan's paths).
// Figures: bench/README.md.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <tuple>
#include <vector>

#include "scenes/scene.h"
#include "sensors/radar/process_scan.h"
#include "sensors/radar/radar_sensor.h"
#include "sensors/radar/ray_replay.h"
#include "sensors/radar/sbr_engine.h"
#include "sim/core/parallel.h"
#include "sim/core/units.h"
#include "sim/pipeline/radar_scene_view.h"

using namespace raysense;

namespace {

struct Street {
  scenes::Scene scene;
  std::size_t index = 0;
  std::unique_ptr<radar::RadarSensor> sensor;
  std::unique_ptr<pipeline::RadarSceneBinding> binding;
  core::Pose pose;
  trace::RayLog rays;  // every ray one scan casts

  Street() {
    scene = scenes::load_scene(std::string(RAYSENSE_SOURCE_DIR) + "/scenes/examples/street.json");
    index = *scene.find_sensor("radar");
    sensor = std::make_unique<radar::RadarSensor>(pipeline::make_radar_sensor(scene, index));
    binding = std::make_unique<pipeline::RadarSceneBinding>(scene, index, sensor->config(), 0.0);
    pose = binding->sensor_pose(0.0);
    // Static scan as in `raysense bench`: one trace of the whole ring, no motion sectors.
    binding->view().set_time = nullptr;
    binding->view().sensor_pose_at = nullptr;
    radar::RadarRenderOptions opt;
    opt.ray_log = &rays;
    sensor->render(binding->view(), pose, scene.seed, 0, opt);
    radar::expand_visibility_queries(tracer(), binding->view().surfaces, rays);
  }
  const trace::TraceScene& tracer() { return *binding->view().trace; }
};

Street& street() {
  static Street s;
  return s;
}

// Bare-Embree replay of one scan's Embree queries as issued, seconds per kind.
struct Replay {
  double primary = 0, bounce = 0, visibility_intersect = 0, visibility_occluded = 0;
  double total() const { return primary + bounce + visibility_intersect + visibility_occluded; }
};
Replay replay(Street& s) {
  auto time = [](auto&& f) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  Replay r;
  r.primary = time([&] { s.tracer().replay_intersect(s.rays.primary); });
  r.bounce = time([&] { s.tracer().replay_intersect(s.rays.bounce); });
  r.visibility_intersect = time([&] { s.tracer().replay_intersect(s.rays.visibility_intersect); });
  r.visibility_occluded = time([&] { s.tracer().replay_occluded(s.rays.visibility_occluded); });
  return r;
}

// Arg: threads.
void BM_RadarScan(benchmark::State& state) {
  core::ThreadScope threads(int(state.range(0)));
  Street& s = street();
  radar::RadarRenderStats sum, last;
  Replay raw_sum;
  uint64_t frame = 0;
  for (auto _ : state) {
    radar::RadarRenderStats st;
    radar::RadarFrame f =
        s.sensor->render(s.binding->view(), s.pose, s.scene.seed, frame++, {}, &st);
    benchmark::DoNotOptimize(f);
    // The same rays with bare Embree, interleaved with the scans (not in the scan's time).
    state.PauseTiming();
    const Replay r = replay(s);
    state.ResumeTiming();
    raw_sum.primary += r.primary;
    raw_sum.bounce += r.bounce;
    raw_sum.visibility_intersect += r.visibility_intersect;
    raw_sum.visibility_occluded += r.visibility_occluded;
    sum.trace_s += st.trace_s;
    sum.weight_s += st.weight_s;
    sum.signal_s += st.signal_s;
    last = st;
  }
  const double n = double(state.iterations());
  const double rays = double(s.rays.queries());
  state.counters["azimuths"] = double(s.sensor->config().scan.azimuth_count);
  state.counters["trace_ms"] = 1e3 * sum.trace_s / n;
  state.counters["weight_ms"] = 1e3 * sum.weight_s / n;
  state.counters["signal_ms"] = 1e3 * sum.signal_s / n;
  state.counters["primary_rays"] = double(s.rays.primary.size());
  state.counters["bounce_rays"] = double(s.rays.bounce.size());
  state.counters["vis_rays"] = double(s.rays.visibility.size());
  state.counters["vis_intersect_queries"] = double(s.rays.visibility_intersect.size());
  state.counters["vis_occluded_queries"] = double(s.rays.visibility_occluded.size());
  state.counters["paths"] = double(last.sbr.paths);
  state.counters["weighted_paths"] = double(last.weighted_paths);
  state.counters["raw_primary_ms"] = 1e3 * raw_sum.primary / n;
  state.counters["raw_bounce_ms"] = 1e3 * raw_sum.bounce / n;
  state.counters["raw_vis_intersect_ms"] = 1e3 * raw_sum.visibility_intersect / n;
  state.counters["raw_vis_occluded_ms"] = 1e3 * raw_sum.visibility_occluded / n;
  state.counters["engine_rays_per_s"] = rays * n / sum.trace_s;
  state.counters["raw_rays_per_s"] = rays * n / raw_sum.total();
  state.counters["engine_over_raw"] = raw_sum.total() / sum.trace_s;
}
BENCHMARK(BM_RadarScan)
    ->Arg(1)
    ->Arg(2)
    ->ArgName("threads")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(0.5);

// Bare Embree on the engine's recorded queries of one kind. Args: kind (0 primary, 1 bounce,
// 2 visibility walks' rtcIntersect1, 3 visibility rtcOccluded1), threads.
void BM_Replay(benchmark::State& state) {
  core::ThreadScope threads(int(state.range(1)));
  Street& s = street();
  const int kind = int(state.range(0));
  const auto& rays = kind == 0   ? s.rays.primary
                     : kind == 1 ? s.rays.bounce
                     : kind == 2 ? s.rays.visibility_intersect
                                 : s.rays.visibility_occluded;
  std::size_t n = 0;
  for (auto _ : state) {
    n = kind == 3 ? s.tracer().replay_occluded(rays) : s.tracer().replay_intersect(rays);
    benchmark::DoNotOptimize(n);
  }
  state.counters["rays"] = double(rays.size());
  state.counters["hit_fraction"] = rays.empty() ? 0.0 : double(n) / double(rays.size());
  state.counters["rays_per_s"] =
      benchmark::Counter(double(rays.size()), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_Replay)
    ->ArgsProduct({{0, 1, 2, 3}, {1, 2}})
    ->ArgNames({"kind", "threads"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(0.5);

// Trace + gain weighting only (RadarSensor::scene_paths). Arg: threads.
void BM_ScenePaths(benchmark::State& state) {
  core::ThreadScope threads(int(state.range(0)));
  Street& s = street();
  std::size_t paths = 0;
  for (auto _ : state) {
    const auto p = s.sensor->scene_paths(s.binding->view(), s.pose, s.scene.seed, 0);
    paths = 0;
    for (const auto& az : p) paths += az.size();
    benchmark::DoNotOptimize(paths);
  }
  state.counters["weighted_paths"] = double(paths);
}
BENCHMARK(BM_ScenePaths)
    ->Arg(1)
    ->Arg(2)
    ->ArgName("threads")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(0.5);

// The SBR trace alone (radar::trace_paths over the whole ring, as one static scan traces it):
// the engine's side of the engine-vs-Embree ratio, and the target to profile it. Arg: threads.
void BM_TracePaths(benchmark::State& state) {
  core::ThreadScope threads(int(state.range(0)));
  Street& s = street();
  radar::SbrConfig sbr = s.sensor->sbr_config(s.pose, s.scene.seed);
  sbr.ground = s.binding->view().ground;
  const radar::TubeGrid grid = s.sensor->tube_grid(0, s.sensor->config().scan.azimuth_count, true);
  const auto& view = s.binding->view();
  radar::SbrStats st;
  for (auto _ : state) {
    const auto paths =
        radar::trace_paths(*view.trace, view.surfaces, view.object_poses, sbr, grid, &st);
    benchmark::DoNotOptimize(paths.data());
  }
  state.counters["paths"] = double(st.paths);
  // The Embree queries of the same ring (the logged scan's; visibility walks' steps are in
  // closest_hit_rays, so closest_hit_rays + visibility_rays would count them twice).
  const double queries = double(s.rays.queries());
  state.counters["queries"] = queries;
  state.counters["queries_per_s"] =
      benchmark::Counter(queries, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_TracePaths)
    ->Arg(1)
    ->Arg(2)
    ->ArgName("threads")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(0.5);

// The signal chain alone: process_scan on the scan's weighted paths. Arg: threads.
void BM_ProcessScan(benchmark::State& state) {
  core::ThreadScope threads(int(state.range(0)));
  Street& s = street();
  static const auto paths = s.sensor->scene_paths(s.binding->view(), s.pose, s.scene.seed, 0);
  uint64_t frame = 0;
  for (auto _ : state) {
    radar::RadarFrame f = radar::process_scan(s.sensor->config(), paths, s.scene.seed, frame++);
    benchmark::DoNotOptimize(f);
  }
  std::size_t n = 0;
  for (const auto& az : paths) n += az.size();
  state.counters["weighted_paths"] = double(n);
}
BENCHMARK(BM_ProcessScan)
    ->Arg(1)
    ->Arg(2)
    ->ArgName("threads")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(0.5);

// The directive diffuse lobe's normalisation: once per material (set_directive_lobe, a
// hemisphere integral per degree of incidence) and per hit (lobe_integral, a table lookup). The
// per-hit integral it replaced took ~107 us per call and ~80 % of the street scan's trace CPU.
void BM_DirectiveLobeTabulate(benchmark::State& state) {
  for (auto _ : state) {
    radar::EmSurface s;
    s.set_directive_lobe(3.0);
    benchmark::DoNotOptimize(s.lobe_integral_by_deg.data());
  }
}
BENCHMARK(BM_DirectiveLobeTabulate)->Unit(benchmark::kMillisecond);

void BM_DirectiveLobeLookup(benchmark::State& state) {
  radar::EmSurface s;
  s.set_directive_lobe(3.0);
  double theta = 0.0, sum = 0.0;
  for (auto _ : state) {
    theta = theta > 1.5 ? 0.0 : theta + 0.001;
    sum += s.lobe_integral(theta);
  }
  benchmark::DoNotOptimize(sum);
}
BENCHMARK(BM_DirectiveLobeLookup);

}  // namespace

BENCHMARK_MAIN();
