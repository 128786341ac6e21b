// The engine's ray log (trace::RayLog) with its visibility rays expanded into their queries
// (expand_visibility_queries), what `raysense bench` replays on bare Embree, holds every Embree
// query the engine issues: checked against the engine's own query counters, which are
// incremented at the casts independently of the log.
#include <catch2/catch.hpp>

#include <vector>

#include "sensors/radar/ray_replay.h"
#include "sensors/radar/sbr_engine.h"
#include "sim/core/units.h"
#include "tests/radar/radar_test_fixture.h"

using namespace raysense;
using namespace raysense::testing;

namespace {

// Rough ground seen from 1.8 m, optionally behind a 1 m thick foliage hedge (x = 6..7 m).
struct Traced {
  SbrStats stats;
  trace::RayLog log;
  std::vector<ScatterPath> paths, paths_unlogged;
};
Traced trace_world(bool hedge) {
  World w;
  const GroundPlane ground = add_rough_ground(w, 80.0f, 80.0f, 20.0, 0.0);
  if (hedge) {
    EmSurface foliage;
    foliage.pec = false;
    foliage.volume = EmSurface::Volume{0.35, 0.05};  // 1.5 dB/m extinction
    w.surfaces.push_back(foliage);
    w.objects.push_back({closed_box(Vec3f(6, -12, 0), Vec3f(7, 12, 3)), {}});
    w.materials.push_back(uint32_t(w.surfaces.size() - 1));
  }
  SbrConfig sbr;
  sbr.sensor_pose.position_m = Vec3d(0, 0, 1.8);
  sbr.max_bounces = 2;
  sbr.seed = 3;
  sbr.ground = ground;
  TubeGrid grid;
  grid.az_min_rad = core::deg_to_rad(-10.0);
  grid.az_max_rad = core::deg_to_rad(10.0);
  grid.el_min_rad = core::deg_to_rad(-7.5);
  grid.el_max_rad = core::deg_to_rad(-3.0);
  grid.step_az_rad = grid.step_el_rad = core::deg_to_rad(0.2);
  Traced t;
  with_view(w, [&](RadarSceneView& v) {
    t.paths = trace_paths(*v.trace, v.surfaces, v.object_poses, sbr, grid, &t.stats, &t.log);
    expand_visibility_queries(*v.trace, v.surfaces, t.log);
    t.paths_unlogged = trace_paths(*v.trace, v.surfaces, v.object_poses, sbr, grid);
  });
  return t;
}

void check_logging_changes_nothing(const Traced& t) {
  REQUIRE(t.paths.size() == t.paths_unlogged.size());
  std::size_t same = 0;
  for (std::size_t i = 0; i < t.paths.size(); ++i)
    same += t.paths[i].delay_s == t.paths_unlogged[i].delay_s &&
            t.paths[i].amplitude == t.paths_unlogged[i].amplitude;
  CHECK(same == t.paths.size());
}

}  // namespace

TEST_CASE("the ray log holds every Embree query the engine issues, by query type",
          "[radar][ray_log]") {
  SECTION("without volumes: one occlusion query per visibility ray") {
    const Traced t = trace_world(false);
    INFO("closest-hit " << t.stats.closest_hit_rays << ", visibility " << t.stats.visibility_rays);
    REQUIRE(t.stats.visibility_rays > 1000);
    CHECK(t.log.intersect_queries() == t.stats.closest_hit_rays);
    CHECK(t.log.visibility_intersect.empty());
    CHECK(t.log.visibility_occluded.size() == t.stats.visibility_rays);
    CHECK(t.log.visibility.size() == t.stats.visibility_rays);
    check_logging_changes_nothing(t);
  }
  SECTION("with a foliage volume: every step of every visibility walk, as a closest-hit query") {
    const Traced t = trace_world(true);
    INFO("closest-hit " << t.stats.closest_hit_rays << ", visibility " << t.stats.visibility_rays
                        << " rays in " << t.log.visibility_intersect.size() << " queries");
    REQUIRE(t.stats.visibility_rays > 1000);
    // Every rtcIntersect1 the engine counted (primary, bounce, volume chords, walk steps).
    CHECK(t.log.intersect_queries() == t.stats.closest_hit_rays);
    CHECK(t.log.visibility_occluded.empty());
    CHECK(t.log.visibility.size() == t.stats.visibility_rays);
    // A walk is one query for a ray that crosses nothing and three (entry face, exit face,
    // beyond) for a ray from the ground behind the hedge: more queries than rays, and at most
    // 1 + 2 x the most crossings per ray.
    CHECK(t.log.visibility_intersect.size() > t.stats.visibility_rays);
    CHECK(t.log.visibility_intersect.size() <= 33 * t.stats.visibility_rays);
    check_logging_changes_nothing(t);
  }
}
