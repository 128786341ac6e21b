// Whole-radar determinism: frames are bit-identical for any thread count. The whole-chain physics
// (R^-4, radar equation, range resolution, beam cut, sidelobes, speckle, two-ray) are the checks
// of validation/checks_radar.cpp, asserted in tests/validation.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "sensors/radar/presets.h"
#include "sensors/radar/radar_sensor.h"
#include "sim/core/parallel.h"
#include "sim/core/units.h"
#include "tests/common/canonical_meshes.h"

using namespace raysense;
using namespace raysense::radar;
using core::Json;
using core::Vec3d;

#include "radar_test_fixture.h"

using namespace raysense::testing;

TEST_CASE("radar frames are bit-identical for 1 and 2 threads") {
  const RadarConfig cfg = navtech(sector_scan(-5, 5, 12));
  World w;
  w.objects.push_back(trihedral_facing(0.1f, Vec3d(20, 1, 0), Vec3d::Zero()));
  w.objects.push_back({testing::plate(100, 100), {}});
  w.objects[1].pose.orientation = core::Quatd::FromTwoVectors(Vec3d::UnitX(), Vec3d::UnitZ());
  w.objects[1].pose.position_m = Vec3d(0, 0, -1.5);
  // A foliage crown (scattering volume) in the beam, so volume cells and partially shadowing
  // visibility rays are covered too.
  w.objects.push_back({testing::sphere(1.0, 2), {}});
  w.objects[2].pose.position_m = Vec3d(15, -1, 0);
  w.materials = {0, 1, 2};
  EmSurface rough;
  rough.pec = false;
  rough.eps_r = {5.0, -0.5};
  rough.diffuse_S = 0.4;
  // Ground with a sigma0 law as well as Degli-Esposti (the law near backscatter).
  materials::BackscatterLaw law;
  law.gamma_db = -20.0;
  law.f_lo_ghz = 70.0;
  law.f_hi_ghz = 100.0;
  rough.backscatter = law;
  w.surfaces.push_back(rough);
  EmSurface foliage = rough;
  foliage.backscatter.reset();
  foliage.volume = EmSurface::Volume{0.35, 0.07};
  w.surfaces.push_back(foliage);
  TracingConfig tr;
  RadarFrame a, b;
  {
    core::ThreadScope one(1);
    a = render(w, cfg, tr);
  }
  {
    core::ThreadScope two(2);
    b = render(w, cfg, tr);
  }
  REQUIRE(a.power_w[0].size() == b.power_w[0].size());
  CHECK(std::memcmp(a.power_w[0].data, b.power_w[0].data, a.power_w[0].total() * sizeof(float)) ==
        0);
  CHECK(std::memcmp(a.polar_u8[0].data, b.polar_u8[0].data, a.polar_u8[0].total()) == 0);
}
