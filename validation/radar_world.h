// A minimal radar world for the whole-chain checks and tests: canonical targets placed and aimed,
// the radar's scene view built around them, one render, and the measurements the checks take
// (main-lobe power of a point target, -3 dB width of a cut).
#pragma once

#include <algorithm>
#include <cmath>
#include <optional>

#include "sensors/radar/radar_sensor.h"
#include "validation/canonical_meshes.h"

namespace raysense::validation {
using core::Vec3d;
using radar::EmSurface;
using radar::GroundPlane;
using radar::RadarConfig;
using radar::RadarFrame;
using radar::RadarSceneView;
using radar::RadarSensor;
using radar::TracingConfig;

// Square trihedral with its symmetry axis pointing from `apex` toward the sensor at `sensor`.
struct Placed {
  trace::TriangleMesh mesh;
  core::Pose pose;
};
inline Placed trihedral_facing(float a, const Vec3d& apex, const Vec3d& sensor) {
  Placed p{trihedral(a, true), {}};
  p.pose.position_m = apex;
  p.pose.orientation =
      core::Quatd::FromTwoVectors(Vec3d(1, 1, 1).normalized(), (sensor - apex).normalized());
  return p;
}

// Thin square plate of side a at `centre`, its lit face toward a sensor at the origin.
inline Placed plate_facing(float a, const Vec3d& centre) {
  Placed p{plate(a, a), {}};
  p.pose.position_m = centre;
  p.pose.orientation = core::Quatd::FromTwoVectors(Vec3d::UnitX(), -centre.normalized());
  return p;
}

struct World {
  std::vector<Placed> objects;
  std::vector<uint32_t> materials;                              // per object (single part)
  std::vector<EmSurface> surfaces = std::vector<EmSurface>(1);  // 0: PEC
};

// A rough dielectric ground (eps_r 5 - 0.5j, diffuse S 0.4: diffuse scatterers and the
// image-method multipath) as a horizontal size_x_m x size_y_m plate centred at (centre_x_m, 0,
// z_m), added as the world's last object with its own surface; every earlier object keeps
// surface 0 (PEC). Returns the matching ground plane.
inline GroundPlane add_rough_ground(World& w, float size_x_m, float size_y_m, double centre_x_m,
                                    double z_m) {
  w.objects.push_back({plate(size_x_m, size_y_m), {}});
  w.objects.back().pose.orientation = core::Quatd::FromTwoVectors(Vec3d::UnitX(), Vec3d::UnitZ());
  w.objects.back().pose.position_m = Vec3d(centre_x_m, 0, z_m);
  EmSurface rough;
  rough.pec = false;
  rough.eps_r = {5.0, -0.5};
  rough.diffuse_S = 0.4;
  w.surfaces.push_back(rough);
  w.materials.resize(w.objects.size() - 1, 0u);
  w.materials.push_back(uint32_t(w.surfaces.size() - 1));
  GroundPlane g;
  g.z_m = z_m;
  g.object_id = uint32_t(w.objects.size() - 1);
  g.surface = rough;
  return g;
}

// Builds the radar's view of the world (trace scene, surfaces, poses) and hands it to `use`
// while the trace scene is alive.
template <class Use>
inline void with_view(const World& w, Use&& use, std::optional<GroundPlane> ground = {},
                      double attenuation_db_km = 0.0,
                      std::optional<atmosphere::HydrometeorClutter> hydrometeors = {}) {
  std::vector<trace::ObjectGeometry> geo;
  for (std::size_t i = 0; i < w.objects.size(); ++i)
    geo.push_back({&w.objects[i].mesh,
                   {w.materials.empty() ? 0u : w.materials[i]},
                   w.objects[i].pose,
                   false});
  trace::TraceScene scene(geo);
  RadarSceneView view;
  view.trace = &scene;
  view.surfaces = w.surfaces;
  for (auto& o : w.objects) view.object_poses.push_back(o.pose);
  view.ground = ground;
  view.attenuation_db_km = attenuation_db_km;
  view.hydrometeors = hydrometeors;
  use(view);
}

inline RadarFrame render(const World& w, const RadarConfig& cfg, const TracingConfig& tracing,
                         const core::Pose& sensor_pose = {}, std::optional<GroundPlane> ground = {},
                         double attenuation_db_km = 0.0,
                         std::optional<atmosphere::HydrometeorClutter> hydrometeors = {}) {
  RadarFrame f;
  with_view(
      w,
      [&](RadarSceneView& view) { f = RadarSensor(cfg, tracing).render(view, sensor_pose, 7, 0); },
      ground, attenuation_db_km, hydrometeors);
  return f;
}

// Power of the target around range bin `bin` in column `col`: the sum over +-3 bins captures the
// whole Hann main lobe, so it does not depend on where the target falls between bins.
inline double target_power(const RadarFrame& f, int col, int bin) {
  double p = 0;
  for (int r = std::max(0, bin - 3); r <= std::min(f.range_bins - 1, bin + 3); ++r)
    p += f.power_w[0].at<float>(r, col);
  return p;
}

inline TracingConfig fine_tracing(double step_deg, double threshold_db) {
  TracingConfig t;
  t.ray_step_az_deg = step_deg;
  t.ray_step_el_deg = step_deg;
  t.launch_threshold_db = threshold_db;
  t.diffuse = false;
  return t;
}

// -3 dB full width of a sampled cut (power vs angle), linear interpolation in dB.
inline double minus3db_width(const std::vector<double>& ang, const std::vector<double>& p) {
  const auto peak = std::max_element(p.begin(), p.end());
  const std::size_t ip = std::size_t(peak - p.begin());
  const double half = *peak / 2;
  auto cross = [&](int dir) {
    for (std::size_t i = ip; i < p.size() && i > 0; i += dir) {
      const std::size_t j = i + dir;
      if (j >= p.size()) break;
      if (p[j] < half) {
        const double a = 10 * std::log10(p[i] / half), b = 10 * std::log10(p[j] / half);
        return ang[i] + (ang[j] - ang[i]) * a / (a - b);
      }
    }
    return ang[ip];
  };
  return cross(1) - cross(-1);
}

}  // namespace raysense::validation
