// Canonical shapes built directly (independent of scenes/ builtins), so the ray casting and RCS
// checks compare with closed forms on geometry the check itself controls. Used by the validation
// checks and the trace/radar tests.
#pragma once

#include <cmath>

#include "sim/trace/mesh.h"

namespace raysense::validation {
using core::Vec3f;
using trace::TriangleMesh;

// Thin plate w (along y) x h (along z) in the plane x = 0, one-sided winding (normal +x).
inline TriangleMesh plate(float w, float h) {
  TriangleMesh m;
  m.vertices = {{0, -w / 2, -h / 2}, {0, w / 2, -h / 2}, {0, w / 2, h / 2}, {0, -w / 2, h / 2}};
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  return m;
}

inline void add_quad(TriangleMesh& m, Vec3f a, Vec3f b, Vec3f c, Vec3f d) {
  const uint32_t i = uint32_t(m.vertices.size());
  m.vertices.insert(m.vertices.end(), {a, b, c, d});
  m.triangles.push_back({i, i + 1, i + 2});
  m.triangles.push_back({i, i + 2, i + 3});
}

// Closed axis-aligned box [lo, hi] wound outward (scattering volumes need a closed mesh whose
// winding tells entry from exit).
inline TriangleMesh closed_box(const Vec3f& lo, const Vec3f& hi) {
  TriangleMesh m;
  auto v = [&](int i) {
    return Vec3f(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), i & 4 ? hi.z() : lo.z());
  };
  add_quad(m, v(0), v(2), v(3), v(1));  // z = lo, normal -z
  add_quad(m, v(4), v(5), v(7), v(6));  // z = hi, normal +z
  add_quad(m, v(0), v(1), v(5), v(4));  // y = lo, normal -y
  add_quad(m, v(2), v(6), v(7), v(3));  // y = hi, normal +y
  add_quad(m, v(0), v(4), v(6), v(2));  // x = lo, normal -x
  add_quad(m, v(1), v(3), v(7), v(5));  // x = hi, normal +x
  return m;
}

// Right-angle dihedral opening toward +x: corner line along z through the origin, plates of
// width w at +-45 deg from the x axis, height h.
inline TriangleMesh dihedral(float w, float h) {
  TriangleMesh m;
  const float c = w * std::sqrt(0.5f);
  add_quad(m, {0, 0, -h / 2}, {c, c, -h / 2}, {c, c, h / 2}, {0, 0, h / 2});
  add_quad(m, {0, 0, -h / 2}, {0, 0, h / 2}, {c, -c, h / 2}, {c, -c, -h / 2});
  return m;
}

// Trihedral corner at the origin with faces in the x=0, y=0, z=0 planes: triangular (legs a)
// or square (a x a). Symmetry axis (1,1,1)/sqrt(3).
inline TriangleMesh trihedral(float a, bool square) {
  TriangleMesh m;
  auto face = [&](Vec3f u, Vec3f v) {
    const uint32_t i = uint32_t(m.vertices.size());
    m.vertices.push_back({0, 0, 0});
    m.vertices.push_back(a * u);
    if (square) m.vertices.push_back(a * (u + v));
    m.vertices.push_back(a * v);
    if (square) {
      m.triangles.push_back({i, i + 1, i + 2});
      m.triangles.push_back({i, i + 2, i + 3});
    } else {
      m.triangles.push_back({i, i + 1, i + 2});
    }
  };
  face(Vec3f::UnitX(), Vec3f::UnitY());
  face(Vec3f::UnitY(), Vec3f::UnitZ());
  face(Vec3f::UnitZ(), Vec3f::UnitX());
  return m;
}

// Icosphere-like sphere by octahedron subdivision, radius r, outward winding.
inline TriangleMesh sphere(double r, int levels) {
  using V = Eigen::Vector3d;
  std::vector<V> v = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  std::vector<std::array<uint32_t, 3>> t = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
                                            {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  for (int l = 0; l < levels; ++l) {
    std::vector<std::array<uint32_t, 3>> next;
    for (auto& tri : t) {
      uint32_t mid[3];
      for (int e = 0; e < 3; ++e) {
        v.push_back((v[tri[e]] + v[tri[(e + 1) % 3]]).normalized());
        mid[e] = uint32_t(v.size() - 1);
      }
      next.push_back({tri[0], mid[0], mid[2]});
      next.push_back({mid[0], tri[1], mid[1]});
      next.push_back({mid[2], mid[1], tri[2]});
      next.push_back({mid[0], mid[1], mid[2]});
    }
    t.swap(next);
  }
  TriangleMesh m;
  for (auto& p : v) m.vertices.push_back((r * p.normalized()).cast<float>());
  m.triangles = t;
  return m;
}

// Closed cylinder, axis z, centred at the origin, `segments` facets around.
inline TriangleMesh cylinder(float radius, float length, int segments) {
  TriangleMesh m;
  for (int i = 0; i < segments; ++i) {
    const double a0 = 2 * M_PI * i / segments, a1 = 2 * M_PI * (i + 1) / segments;
    const Vec3f p0(radius * std::cos(a0), radius * std::sin(a0), 0);
    const Vec3f p1(radius * std::cos(a1), radius * std::sin(a1), 0);
    const Vec3f up(0, 0, length / 2);
    add_quad(m, p0 - up, p1 - up, p1 + up, p0 + up);
    const uint32_t c = uint32_t(m.vertices.size());
    m.vertices.insert(m.vertices.end(), {-up, p0 - up, p1 - up, up, p0 + up, p1 + up});
    m.triangles.push_back({c, c + 2, c + 1});
    m.triangles.push_back({c + 3, c + 4, c + 5});
  }
  return m;
}

}  // namespace raysense::validation
