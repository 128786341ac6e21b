// The Embree queries an engine issued, by kind and by query type, so a benchmark can replay
// exactly those calls with bare Embree (TraceScene::replay_intersect / replay_occluded) and
// compare like with like. Every query is logged as the Ray it was cast with (origin, direction,
// t_near, t_far); the engines cast with the default context (no filter, no flags).
#pragma once

#include <vector>

#include "sim/trace/ray.h"

namespace raysense::trace {

struct RayLog {
  // Closest-hit queries (rtcIntersect1).
  std::vector<Ray> primary;  // first query of each tube (and the adaptive density's probes)
  std::vector<Ray> bounce;   // after a reflection, and the chord through a scattering volume
  // Visibility rays (toward a receiver, ground-image legs) as the engine asked for them. Each is
  // one occlusion query, or, in a scene with scattering volumes, a walk of closest-hit queries
  // past each volume face; the engine logs the ray, not its queries (logging inside the walk
  // would change the code of its hot loop), and radar::expand_visibility_queries fills the two
  // lists below with the queries it issued for them.
  std::vector<Ray> visibility;
  std::vector<Ray> visibility_intersect;  // rtcIntersect1: every step of every walk
  std::vector<Ray> visibility_occluded;   // rtcOccluded1

  std::size_t intersect_queries() const {
    return primary.size() + bounce.size() + visibility_intersect.size();
  }
  std::size_t queries() const { return intersect_queries() + visibility_occluded.size(); }
  void append(const RayLog& o) {
    auto cat = [](std::vector<Ray>& a, const std::vector<Ray>& b) {
      a.insert(a.end(), b.begin(), b.end());
    };
    cat(primary, o.primary);
    cat(bounce, o.bounce);
    cat(visibility, o.visibility);
    cat(visibility_intersect, o.visibility_intersect);
    cat(visibility_occluded, o.visibility_occluded);
  }
};

}  // namespace raysense::trace
