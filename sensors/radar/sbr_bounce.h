// The bounce walk shared by the scanning-radar engine (spherical tubes from a point source) and
// the RCS tool (plane-wave tubes): follow one tube through specular reflections, handing each
// hit's footprint and fields to a callback. Internal to sensors/radar.
#pragma once

#include <cmath>

#include "sensors/radar/em_surface.h"
#include "sim/trace/ray_log.h"
#include "sim/trace/trace_scene.h"

namespace raysense::radar::detail {

struct TubeState {
  core::Vec3d origin, d;  // start point and unit direction of the current segment
  CVec3 E;                // complex field vector (unit at launch)
  // Tube edge vectors, transverse to d. Spherical tubes: per metre of unfolded path (the tube
  // widens linearly, image-source geometry survives planar reflections); plane: absolute.
  core::Vec3d edge_a, edge_b;
  bool spherical = true;
  double path_m = 0;  // unfolded path length travelled so far (from the launch point)
};

struct HitContext {
  const trace::Hit* hit;
  int bounce;          // 1 for the first surface
  core::Vec3d r_c, n;  // footprint centre; unit normal facing the incoming ray
  core::Vec3d d_in;    // incoming unit direction
  double cos_i;        // -n.d_in > 0
  double path_m;       // unfolded path length to r_c
  core::Vec3d a, b;    // footprint edge vectors in the facet plane
  double area_m2;
  CVec3 E_in, E_r;  // incident and coherent specularly reflected field (specular_keep applied)
  // Fresnel-reflected power of the smooth interface over the incident power (|Gamma|^2, 1 for
  // PEC): the diffuse lobe scatters diffuse_share of it (EmSurface::diffuse_sigma_per_area).
  double reflectivity = 0;
  const EmSurface* surface;
  double chord_m = 0;  // scattering volumes: path length inside the medium along d_in
};

// Longest path inside a scattering volume that is followed (exp(-2 kappa z) < 1e-6 there for
// foliage's >= 1.5 dB/m) and most crossings per ray. Volumes must be closed meshes wound outward
// (the scene builtins are): the winding tells entry from exit.
constexpr double kMaxVolumeChord_m = 20.0;
constexpr int kMaxVolumeCrossings = 16;

inline bool entering(const trace::Hit& h, const core::Vec3d& d) {
  return h.geometric_normal.cast<double>().dot(d) < 0;  // outward normal per winding
}

// Projects a transverse tube edge onto the facet plane along the ray direction.
inline core::Vec3d project_on_facet(const core::Vec3d& edge, const core::Vec3d& d,
                                    const core::Vec3d& n) {
  return edge - d * (edge.dot(n) / d.dot(n));
}

inline core::Vec3d reflect(const core::Vec3d& v, const core::Vec3d& n) {
  return v - 2.0 * v.dot(n) * n;
}

// Offset along the surface normal that lifts secondary rays off the surface they start on: a few
// float ulps of the coordinates (2^-23 relative), so the hit point's rounding cannot put the new
// origin behind the surface. It must stay tiny: an offset along the ray would skip the short
// bounces near a corner reflector's apex (a 1e-4 relative offset is 8 mm at 80 m).
inline double ray_epsilon(const core::Vec3d& p) {
  return 8.0 * 1.2e-7 * std::max(1.0, p.cwiseAbs().maxCoeff());
}

// Amplitude transmission of a visibility ray through a scene with scattering volumes: 0 when an
// opaque surface blocks it, otherwise exp(-kappa_e L / 2) over the lengths L it runs inside
// volumes (foliage shadows partially). Scenes without volumes use one occlusion query instead.
// `log` (benchmarks) receives every closest-hit query of the walk as cast.
inline double ray_transmission(const trace::TraceScene& scene,
                               const std::vector<EmSurface>& surfaces, const trace::Ray& ray,
                               std::size_t* rays_cast, std::vector<trace::Ray>* log = nullptr) {
  trace::Ray r = ray;
  const core::Vec3d d = ray.direction.cast<double>().normalized();
  double optical = 0;  // kappa_e L summed
  double t_in = -1;    // where the current volume was entered (ray parameter), -1 outside
  double kappa = 0;
  double t_base = 0;  // r's origin along the original ray
  for (int i = 0; i < 2 * kMaxVolumeCrossings; ++i) {
    const trace::Hit h = scene.intersect(r, false);
    if (rays_cast) ++*rays_cast;
    if (log) log->push_back(r);
    if (!h.valid()) break;
    const EmSurface* s = h.material_id < surfaces.size() ? &surfaces[h.material_id] : nullptr;
    if (!s || !s->volume) return 0.0;
    const double t_hit = t_base + h.distance;
    if (entering(h, d)) {
      t_in = t_hit;
      kappa = s->volume->kappa_e_per_m;
    } else if (t_in >= 0) {
      optical += kappa * (t_hit - t_in);
      t_in = -1;
    }
    const double eps = ray_epsilon(h.position.cast<double>());
    t_base = t_hit + eps;
    r.origin = (ray.origin.cast<double>() + t_base * d).cast<float>();
    r.t_near = 0.0f;
    r.t_far = float(double(ray.t_far) - t_base);
    if (!(r.t_far > 0)) break;
  }
  if (t_in >= 0) optical += kappa * (double(ray.t_far) - t_in);  // ends inside a volume
  return std::exp(-0.5 * optical);
}

template <typename OnHit>
void walk_tube(const trace::TraceScene& scene, const std::vector<EmSurface>& surfaces, TubeState t,
               int max_bounces, double min_field, OnHit&& on_hit, std::size_t* rays_cast = nullptr,
               trace::RayLog* log = nullptr, const trace::Hit* first_hit = nullptr) {
  const EmSurface pec_default;
  int crossings = 0;
  for (int bounce = 1; bounce <= max_bounces; ++bounce) {
    trace::Ray ray;
    ray.origin = t.origin.cast<float>();
    ray.direction = t.d.cast<float>();
    ray.t_near = 0.0f;
    // first_hit: the caller already cast this very ray (the adaptive density's probe).
    const bool reuse = bounce == 1 && crossings == 0 && first_hit;
    const trace::Hit hit = reuse ? *first_hit : scene.intersect(ray, false);
    if (!reuse) {
      if (rays_cast) ++*rays_cast;
      if (log) (bounce == 1 ? log->primary : log->bounce).push_back(ray);
    }
    if (!hit.valid()) return;
    HitContext c;
    c.hit = &hit;
    c.bounce = bounce;
    c.r_c = t.origin + double(hit.distance) * t.d;
    c.n = hit.geometric_normal.cast<double>();
    if (c.n.dot(t.d) > 0) c.n = -c.n;  // two-sided: face the incoming ray
    c.d_in = t.d;
    c.cos_i = -c.n.dot(t.d);
    if (c.cos_i < 1e-6) return;  // grazing to float precision: no footprint
    c.path_m = t.path_m + hit.distance;
    const double scale = t.spherical ? c.path_m : 1.0;
    c.a = project_on_facet(t.edge_a * scale, t.d, c.n);
    c.b = project_on_facet(t.edge_b * scale, t.d, c.n);
    c.area_m2 = c.a.cross(c.b).norm();
    c.surface = hit.material_id < surfaces.size() ? &surfaces[hit.material_id] : &pec_default;
    if (c.surface->volume) {
      // A scattering volume has no reflecting interface: the tube goes through, scattering from
      // inside (on_hit) and attenuated over the chord; crossings do not count as bounces.
      if (++crossings > kMaxVolumeCrossings) return;
      --bounce;
      if (!entering(hit, t.d)) {  // leaving a volume whose chord was already accounted for
        t.origin = c.r_c + ray_epsilon(c.r_c) * t.d;
        t.path_m = c.path_m;
        continue;
      }
      trace::Ray inside;
      inside.origin = (c.r_c + ray_epsilon(c.r_c) * t.d).cast<float>();
      inside.direction = t.d.cast<float>();
      inside.t_far = float(kMaxVolumeChord_m);
      const trace::Hit exit = scene.intersect(inside, false);
      if (rays_cast) ++*rays_cast;
      if (log) log->bounce.push_back(inside);
      c.chord_m = exit.valid() ? double(exit.distance) : 0.0;
      c.bounce = bounce + 1;
      c.E_in = t.E;
      c.E_r = CVec3::Zero();
      on_hit(c);
      t.E *= std::exp(-0.5 * c.surface->volume->kappa_e_per_m * c.chord_m);
      if (t.E.norm() < min_field) return;
      // Continue just short of whatever ends the chord (the volume's far side, or an opaque
      // object inside it such as a trunk), so the next query hits it.
      const double advance = std::max(0.0, c.chord_m - 2 * ray_epsilon(c.r_c));
      t.origin = c.r_c + advance * t.d;
      t.path_m = c.path_m + advance;
      continue;
    }
    c.E_in = t.E;
    const CVec3 E_smooth = reflect_field(t.E, t.d, c.n, *c.surface, c.cos_i);
    const double in2 = t.E.squaredNorm();
    c.reflectivity = in2 > 0 ? E_smooth.squaredNorm() / in2 : 0.0;
    // One keep factor per interaction (EmSurface::specular_keep): the specular PO term and the
    // continuation carry the coherent part, the diffuse lobe the rest of the reflected power.
    c.E_r = c.surface->specular_keep(c.cos_i) * E_smooth;
    on_hit(c);
    t.E = c.E_r;
    if (t.E.norm() < min_field) return;
    t.d = reflect(t.d, c.n).normalized();
    t.edge_a = reflect(t.edge_a, c.n);
    t.edge_b = reflect(t.edge_b, c.n);
    t.origin = c.r_c + ray_epsilon(c.r_c) * c.n;  // reflected rays leave on the n side
    t.path_m = c.path_m;
  }
}

}  // namespace raysense::radar::detail
