// The optional published backscatter law sigma0(grazing) of a radar material record: its closed
// forms, its strict schema, and the laws the standard library carries.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "materials/library.h"
#include "sim/core/error.h"
#include "sim/core/units.h"

using namespace raysense::materials;
using raysense::InputError;
using Json = nlohmann::json;

namespace {

Json material_with(const Json& backscatter) {
  Json m = Json::parse(R"({
    "name": "road", "temperature_K": 290,
    "radar": {"model": "tabulated", "points": [{"freq_ghz": 77, "eps_real": 5, "eps_imag": 0.25}],
              "extrapolation": {"rule": "nearest_band", "reason": "test"},
              "rms_roughness_m": 0.001, "diffuse_S": 0.4, "source": "test"}
  })");
  m["radar"]["backscatter"] = backscatter;
  return m;
}

Json table_law() {
  return Json::parse(R"({"law": "table", "grazing_deg": [2, 5, 10, 20],
                         "sigma0_db": [-38, -33, -29, -25], "band_ghz": [70, 100],
                         "measured_freq_ghz": 94, "extrapolation": "unscaled", "source": "test"})");
}

const Material& load(MaterialLibrary& lib, const Json& m) {
  lib.merge_json(Json{{"materials", Json::array({m})}}, "lib.json");
  return lib.at("road");
}

std::string error_of(const Json& m) {
  MaterialLibrary lib;
  try {
    lib.merge_json(Json{{"materials", Json::array({m})}}, "lib.json");
  } catch (const InputError& e) {
    return e.what();
  }
  FAIL("no InputError");
  return "";
}

double db(double x) { return 10.0 * std::log10(x); }

}  // namespace

TEST_CASE("constant-gamma law: sigma0 = gamma sin(psi)") {
  MaterialLibrary lib;
  const Material& m =
      load(lib, material_with(Json::parse(
                    R"({"law": "constant_gamma", "gamma_db": -12, "band_ghz": [70, 100],
                            "measured_freq_ghz": 95, "extrapolation": "unscaled", "source": "t"})")));
  const BackscatterLaw& b = *m.radar->backscatter;
  // By hand: -12 dB + 10 log10(sin 30 deg) = -12 - 3.0103 = -15.0103 dB; sin 90 = 1 -> -12 dB.
  CHECK(db(b.sigma0(raysense::core::deg_to_rad(30))) == Approx(-15.0103).margin(1e-4));
  CHECK(db(b.sigma0(raysense::core::deg_to_rad(90))) == Approx(-12.0).margin(1e-9));
  CHECK(b.sigma0(0.0) == 0.0);
  CHECK(b.applies_at(77e9));
  CHECK_FALSE(b.applies_at(150e9));
}

TEST_CASE("tabulated law: linear in dB inside, constant gamma outside the table") {
  MaterialLibrary lib;
  const BackscatterLaw& b = *load(lib, material_with(table_law())).radar->backscatter;
  auto at_deg = [&](double deg) { return db(b.sigma0(raysense::core::deg_to_rad(deg))); };
  CHECK(at_deg(5) == Approx(-33.0).margin(1e-9));
  CHECK(at_deg(7.5) == Approx(-31.0).margin(1e-9));  // halfway between -33 and -29
  // Below 2 deg: gamma(2 deg) = -38 - 10 log10(sin 2 deg) = -38 + 14.5718 = -23.4282 dB held:
  // sigma0(1 deg) = -23.4282 + 10 log10(sin 1 deg) = -23.4282 - 17.5814 = -41.0096 dB.
  CHECK(at_deg(1) == Approx(-41.0096).margin(1e-3));
  // Above 20 deg: gamma(20) = -25 - 10 log10(sin 20) = -25 + 4.6595; at 90 deg sigma0 = gamma.
  CHECK(at_deg(90) == Approx(-20.3405).margin(1e-3));
}

TEST_CASE("backscatter laws are strict: bad blocks are InputErrors at their pointer") {
  Json bad = table_law();
  bad["colour"] = 1;
  CHECK_THAT(error_of(material_with(bad)),
             Catch::Contains("/materials/0/radar/backscatter/colour"));
  bad = table_law();
  bad["grazing_deg"] = {2, 10, 5, 20};
  CHECK_THAT(error_of(material_with(bad)),
             Catch::Contains("/materials/0/radar/backscatter/grazing_deg"));
  bad = table_law();
  bad["sigma0_db"] = {-38, -33, -29};
  CHECK_THAT(error_of(material_with(bad)), Catch::Contains("/materials/0/radar/backscatter"));
  bad = table_law();
  bad["extrapolation"] = "";
  CHECK_THAT(error_of(material_with(bad)),
             Catch::Contains("/materials/0/radar/backscatter/extrapolation"));
  bad = table_law();
  bad["band_ghz"] = {100, 70};
  CHECK_THAT(error_of(material_with(bad)),
             Catch::Contains("/materials/0/radar/backscatter/band_ghz"));
  bad = table_law();
  bad["law"] = "gamma";
  CHECK_THAT(error_of(material_with(bad)), Catch::Contains("/materials/0/radar/backscatter/law"));
  bad = table_law();
  bad.erase("source");
  CHECK_THAT(error_of(material_with(bad)), Catch::Contains("/materials/0/radar/backscatter"));
}

TEST_CASE("the standard ground materials carry published laws valid at 77 GHz, and targets do not") {
  const MaterialLibrary lib =
      MaterialLibrary::load(std::string(RAYSENSE_SOURCE_DIR) + "/materials/library/standard.json");
  for (const char* name : {"asphalt", "concrete", "grass", "gravel"}) {
    INFO(name);
    const auto& b = lib.at(name).radar->backscatter;
    REQUIRE(b.has_value());
    CHECK(b->applies_at(77e9));
    CHECK_FALSE(b->source.empty());
    // Published mm-wave ground clutter at 10 deg grazing lies between -45 and -10 dB.
    const double s10 = db(b->sigma0(raysense::core::deg_to_rad(10)));
    CHECK(s10 > -45.0);
    CHECK(s10 < -10.0);
  }
  // Canonical targets keep their closed-form RCS: no law on metal, glass or car paint.
  for (const char* name : {"metal", "aluminium", "car_paint", "glass"})
    CHECK_FALSE(lib.at(name).radar->backscatter.has_value());
}

TEST_CASE("volume block: kappa_e and sigma_v from the measured extinction and thick-layer sigma0") {
  Json m = material_with(table_law());
  m["radar"]["volume"] = Json::parse(R"({"extinction_db_per_m": 1.5, "sigma0_thick_db": -10,
      "band_ghz": [70, 100], "measured_freq_ghz": 73, "extrapolation": "unscaled",
      "source": "test"})");
  MaterialLibrary lib;
  const VolumeScattering& v = *load(lib, m).radar->volume;
  // By hand: kappa_e = 1.5 ln(10) / 10 = 0.345388 1/m; sigma_v = 2 kappa_e 10^-1 = 0.0690776.
  CHECK(v.kappa_e_per_m() == Approx(0.345388).epsilon(1e-5));
  CHECK(v.sigma_v_per_m() == Approx(0.0690776).epsilon(1e-5));
  CHECK(v.applies_at(77e9));
  m["radar"]["volume"]["depth_m"] = 2;
  CHECK_THAT(error_of(m), Catch::Contains("/materials/0/radar/volume/depth_m"));
  m["radar"]["volume"].erase("depth_m");
  m["radar"]["volume"]["extinction_db_per_m"] = 0;
  CHECK_THAT(error_of(m), Catch::Contains("/materials/0/radar/volume/extinction_db_per_m"));
}

TEST_CASE("the standard vegetation record is a scattering volume at 77 GHz, not at 150 GHz") {
  const MaterialLibrary lib =
      MaterialLibrary::load(std::string(RAYSENSE_SOURCE_DIR) + "/materials/library/standard.json");
  const auto& v = lib.at("vegetation").radar->volume;
  REQUIRE(v.has_value());
  CHECK(v->applies_at(76.5e9));
  CHECK_FALSE(v->applies_at(150e9));  // the UoB presets keep the Degli-Esposti surface
  // Published 57-73 GHz foliage loss lies in 0.4-2.5 dB/m (Rappaport & Deng 2015 and refs).
  CHECK(v->extinction_db_per_m >= 0.4);
  CHECK(v->extinction_db_per_m <= 2.5);
}
