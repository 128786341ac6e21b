// The Embree queries behind the visibility rays an SBR trace logged (trace::RayLog), for the
// benchmarks' bare-Embree replay (`raysense bench`, bench/bench_radar).
#pragma once

#include <vector>

#include "sensors/radar/em_surface.h"
#include "sim/trace/ray_log.h"
#include "sim/trace/trace_scene.h"

namespace raysense::radar {

// Fills log.visibility_intersect / visibility_occluded with the queries the engine issued for
// log.visibility: in a scene with scattering volumes each ray's walk (detail::ray_transmission,
// the engine's own, re-run on the same ray in the same scene: the same queries), otherwise the
// ray itself as one occlusion query. Returns the walks' closest-hit query count.
std::size_t expand_visibility_queries(const trace::TraceScene& scene,
                                      const std::vector<EmSurface>& surfaces, trace::RayLog& log);

}  // namespace raysense::radar
