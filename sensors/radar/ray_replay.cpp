#include "sensors/radar/ray_replay.h"

#include <algorithm>

#include "sensors/radar/sbr_bounce.h"

namespace raysense::radar {

std::size_t expand_visibility_queries(const trace::TraceScene& scene,
                                      const std::vector<EmSurface>& surfaces, trace::RayLog& log) {
  log.visibility_intersect.clear();
  log.visibility_occluded.clear();
  // The engine's test (trace_paths): any volume surface makes every visibility ray a walk.
  const bool volumes = std::any_of(surfaces.begin(), surfaces.end(),
                                   [](const EmSurface& s) { return s.volume.has_value(); });
  if (!volumes) {
    log.visibility_occluded = log.visibility;
    return 0;
  }
  std::size_t cast = 0;
  for (const trace::Ray& r : log.visibility)
    detail::ray_transmission(scene, surfaces, r, &cast, &log.visibility_intersect);
  return cast;
}

}  // namespace raysense::radar
