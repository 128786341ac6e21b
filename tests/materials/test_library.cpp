// MaterialLibrary loading: strict parsing of bad library files (each error must name the JSON
// pointer of the fault), out-of-band frequencies, merging and look-up.
#include <catch2/catch.hpp>

#include <unistd.h>
#include <cmath>
#include <complex>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include "materials/library.h"
#include "sim/core/error.h"

using namespace raysense::materials;
using raysense::InputError;
using Json = nlohmann::json;

namespace {

// Writes text to a fresh file under the system temp directory and returns its path.
std::string write_temp(const std::string& tag, const std::string& text) {
  static int counter = 0;
  const auto path = std::filesystem::temp_directory_path() /
                    ("raysense_materials_test_" + std::to_string(::getpid()) + "_" +
                     std::to_string(counter++) + "_" + tag + ".json");
  std::ofstream(path) << text;
  return path.string();
}

// A valid one-band material; each bad-input case breaks exactly one thing.
Json valid_material(const std::string& name = "slab") {
  return Json::parse(R"({
    "name": ")" + name +
                     R"(",
    "temperature_K": 290,
    "radar": {
      "model": "itu_p2040",
      "bands": [{"f_lo_ghz": 1, "f_hi_ghz": 100, "a": 5.24, "b": 0, "c": 0.0462, "d": 0.7822}],
      "rms_roughness_m": 0.001, "diffuse_S": 0.3, "source": "test: P.2040 concrete"
    },
    "lwir": {"index": {"n": 1.7, "k": 0.1}, "roughness_alpha": 0.2, "source": "test"}
  })");
}

std::string library_text(const Json& material) {
  return Json{{"materials", Json::array({material})}}.dump(2);
}

// Loads text as a library and returns the InputError message (fails the test if none).
std::string load_error(const std::string& tag, const std::string& text) {
  const std::string path = write_temp(tag, text);
  try {
    MaterialLibrary::load(path);
  } catch (const InputError& e) {
    std::remove(path.c_str());
    CHECK(e.file() == path);  // the message must name the file
    return e.what();
  }
  std::remove(path.c_str());
  FAIL("no InputError for " << tag);
  return "";
}

}  // namespace

TEST_CASE("a valid one-material library loads after the built-in pec") {
  const std::string path = write_temp("valid", library_text(valid_material()));
  const auto lib = MaterialLibrary::load(path);
  std::remove(path.c_str());
  REQUIRE(lib.size() == 2);
  CHECK(lib.names() == std::vector<std::string>{"pec", "slab"});
  CHECK(lib.find("slab") == std::optional<uint32_t>(1));
  CHECK_FALSE(lib.find("nothing").has_value());
  CHECK(lib.by_id(1).pointer == "/materials/0");
  CHECK_THROWS_AS(lib.by_id(2), std::out_of_range);
  CHECK_THROWS_WITH(lib.at("nothing"),
                    Catch::Contains("unknown material \"nothing\"") && Catch::Contains("slab"));
}

TEST_CASE("a frequency outside every band without a rule names the radar block") {
  const std::string path = write_temp("band", library_text(valid_material()));
  const auto lib = MaterialLibrary::load(path);
  std::remove(path.c_str());
  const Material& m = lib.at("slab");
  CHECK_NOTHROW(m.radar_permittivity(100e9));  // the band edge itself is valid
  try {
    m.radar_permittivity(150e9);
    FAIL("expected an InputError");
  } catch (const InputError& e) {
    CHECK(e.location() == "/materials/0/radar");
    const std::string msg = e.what();
    CHECK_THAT(msg, Catch::Contains(path));
    CHECK_THAT(msg, Catch::Contains("/materials/0/radar"));
    CHECK_THAT(msg, Catch::Contains("150 GHz"));
    CHECK_THAT(msg, Catch::Contains("[1, 100] GHz"));
  }
  CHECK_THROWS_AS(m.radar_fresnel(0.5e9, 1.0), InputError);  // below the band too
}

TEST_CASE("bad library files are InputErrors naming the JSON pointer") {
  SECTION("unknown key in a material") {
    Json m = valid_material();
    m["colour"] = "grey";
    CHECK_THAT(load_error("unknown_key", library_text(m)), Catch::Contains("/materials/0/colour"));
  }
  SECTION("unknown key at the top level") {
    CHECK_THAT(load_error("top_key", R"({"materials": [], "version": 2})"),
               Catch::Contains("/version"));
  }
  SECTION("wrong type") {
    Json m = valid_material();
    m["radar"]["diffuse_S"] = "high";
    CHECK_THAT(load_error("type", library_text(m)),
               Catch::Contains("/materials/0/radar/diffuse_S") && Catch::Contains("a number"));
  }
  SECTION("non-finite number in a file (1e999)") {
    // nlohmann-json 3.11 rejects 1e999 while parsing ("number overflow"), so the error names the
    // file and the offending text rather than a pointer.
    Json m = valid_material();
    m["radar"]["bands"][0]["a"] = 12345.5;
    std::string text = library_text(m);
    text.replace(text.find("12345.5"), 7, "1e999");
    CHECK_THAT(load_error("inf", text), Catch::Contains("1e999"));
  }
  SECTION("non-finite numbers in an already-parsed document (inline scene materials)") {
    // A Json built in memory can hold inf/NaN; merge_json must reject them at their pointer.
    for (double bad : {std::numeric_limits<double>::infinity(), std::nan("")}) {
      Json m = valid_material();
      m["radar"]["bands"][0]["a"] = bad;
      MaterialLibrary lib;
      try {
        lib.merge_json(Json{{"materials", Json::array({m})}}, "scene.json");
        FAIL("expected an InputError");
      } catch (const InputError& e) {
        CHECK(e.location() == "/materials/0/radar/bands/0/a");
        CHECK_THAT(std::string(e.what()),
                   Catch::Contains("scene.json") && Catch::Contains("non-finite"));
      }
      CHECK(lib.size() == 1);
    }
  }
  SECTION("missing required field") {
    Json m = valid_material();
    m["radar"].erase("source");
    CHECK_THAT(load_error("missing", library_text(m)),
               Catch::Contains("/materials/0/radar/source"));
  }
  SECTION("duplicate name within a file") {
    const std::string text =
        Json{{"materials", Json::array({valid_material("twin"), valid_material("twin")})}}.dump();
    const std::string msg = load_error("dup", text);
    CHECK_THAT(msg, Catch::Contains("/materials/1/name") && Catch::Contains("/materials/0"));
  }
  SECTION("redefining the built-in pec") {
    CHECK_THAT(load_error("pec", library_text(valid_material("pec"))),
               Catch::Contains("/materials/0/name") && Catch::Contains("<builtin>"));
  }
  SECTION("inverted band") {
    Json m = valid_material();
    m["radar"]["bands"][0]["f_lo_ghz"] = 100;
    m["radar"]["bands"][0]["f_hi_ghz"] = 10;
    CHECK_THAT(load_error("inverted", library_text(m)),
               Catch::Contains("/materials/0/radar/bands/0/f_hi_ghz"));
  }
  SECTION("overlapping bands") {
    Json m = valid_material();
    Json b = m["radar"]["bands"][0];
    b["f_lo_ghz"] = 50;
    b["f_hi_ghz"] = 200;
    m["radar"]["bands"].push_back(b);
    CHECK_THAT(load_error("overlap", library_text(m)),
               Catch::Contains("/materials/0/radar/bands/1/f_lo_ghz"));
  }
  SECTION("unknown extrapolation rule") {
    Json m = valid_material();
    m["radar"]["extrapolation"] = {{"rule", "linear"}, {"reason", "x"}};
    CHECK_THAT(load_error("rule", library_text(m)),
               Catch::Contains("/materials/0/radar/extrapolation/rule"));
  }
  SECTION("unknown radar model") {
    Json m = valid_material();
    m["radar"]["model"] = "debye";
    CHECK_THAT(load_error("model", library_text(m)), Catch::Contains("/materials/0/radar/model"));
  }
  SECTION("bands given to a pec model") {
    Json m = valid_material();
    m["radar"]["model"] = "pec";
    CHECK_THAT(load_error("pec_bands", library_text(m)),
               Catch::Contains("/materials/0/radar/bands"));
  }
  SECTION("diffuse_S out of range") {
    Json m = valid_material();
    m["radar"]["diffuse_S"] = 1.5;
    CHECK_THAT(load_error("range", library_text(m)),
               Catch::Contains("/materials/0/radar/diffuse_S") && Catch::Contains("1.5"));
  }
  SECTION("negative loss in a permittivity table") {
    Json m = valid_material();
    m["radar"] = {{"model", "tabulated"},
                  {"points", {{{"freq_ghz", 77}, {"eps_real", 3.0}, {"eps_imag", -0.1}}}},
                  {"rms_roughness_m", 0.0},
                  {"diffuse_S", 0.0},
                  {"source", "test"}};
    CHECK_THAT(load_error("loss", library_text(m)),
               Catch::Contains("/materials/0/radar/points/0/eps_imag"));
  }
  SECTION("both a band-averaged index and a table") {
    Json m = valid_material();
    m["lwir"]["index_table"] = Json::array();
    CHECK_THAT(load_error("both", library_text(m)), Catch::Contains("/materials/0/lwir"));
  }
  SECTION("unsorted LWIR table") {
    Json m = valid_material();
    m["lwir"].erase("index");
    m["lwir"]["index_table"] = {{{"wavelength_um", 10}, {"n", 1.5}, {"k", 0.1}},
                                {{"wavelength_um", 9}, {"n", 1.5}, {"k", 0.1}}};
    CHECK_THAT(load_error("unsorted", library_text(m)),
               Catch::Contains("/materials/0/lwir/index_table/1/wavelength_um"));
  }
  SECTION("empty source string") {
    Json m = valid_material();
    m["lwir"]["source"] = "";
    CHECK_THAT(load_error("source", library_text(m)), Catch::Contains("/materials/0/lwir/source"));
  }
  SECTION("JSON syntax error") {
    CHECK_THAT(load_error("syntax", R"({"materials": [)"), Catch::Contains("invalid JSON"));
  }
}

TEST_CASE("merging a second file adds materials, and a clash leaves the library unchanged") {
  const std::string a = write_temp("merge_a", library_text(valid_material("alpha")));
  const std::string b = write_temp(
      "merge_b",
      Json{{"materials", Json::array({valid_material("beta"), valid_material("alpha")})}}.dump());
  const std::string c = write_temp("merge_c", library_text(valid_material("gamma")));
  auto lib = MaterialLibrary::load(a);
  try {
    lib.merge_file(b);
    FAIL("expected a duplicate-name InputError");
  } catch (const InputError& e) {
    CHECK(e.location() == "/materials/1/name");
    CHECK_THAT(std::string(e.what()), Catch::Contains(a));  // names where it was first defined
  }
  CHECK(lib.size() == 2);  // "beta" was not half-added
  CHECK_FALSE(lib.find("beta").has_value());
  lib.merge_file(c);
  CHECK(lib.names() == std::vector<std::string>{"pec", "alpha", "gamma"});
  CHECK(lib.at("gamma").file == c);
  for (const auto& p : {a, b, c}) std::remove(p.c_str());
}

TEST_CASE("a material without an lwir block reports it when asked for an index") {
  Json m = valid_material();
  m.erase("lwir");
  const std::string path = write_temp("nolwir", library_text(m));
  const auto lib = MaterialLibrary::load(path);
  std::remove(path.c_str());
  CHECK_THROWS_WITH(lib.at("slab").lwir_index(10e-6),
                    Catch::Contains("/materials/0") && Catch::Contains("lwir"));
  CHECK_THROWS_AS(lib.at("pec").lwir_index(10e-6), InputError);
}

TEST_CASE("tables without an extrapolation rule reject values outside their range") {
  Json m = valid_material();
  m["radar"] = {{"model", "tabulated"},
                {"points",
                 {{{"freq_ghz", 60}, {"eps_real", 3.0}, {"eps_imag", 0.1}},
                  {{"freq_ghz", 90}, {"eps_real", 2.0}, {"eps_imag", 0.4}}}},
                {"rms_roughness_m", 0.0},
                {"diffuse_S", 0.0},
                {"source", "test"}};
  m["lwir"] = {{"index_table",
                {{{"wavelength_um", 8}, {"n", 1.2}, {"k", 0.1}},
                 {{"wavelength_um", 12}, {"n", 1.6}, {"k", 0.3}}}},
               {"roughness_alpha", 0.0},
               {"source", "test"}};
  const std::string path = write_temp("tables", library_text(m));
  const auto lib = MaterialLibrary::load(path);
  std::remove(path.c_str());
  const Material& s = lib.at("slab");
  // Inside: linear interpolation, 70 GHz is a third of the way (exact arithmetic: 1e-12).
  const auto e70 = s.radar_permittivity(70e9);
  CHECK(e70.real() == Approx(3.0 - 1.0 / 3.0).margin(1e-12));
  CHECK(e70.imag() == Approx(-(0.1 + 0.1)).margin(1e-12));
  CHECK_THROWS_WITH(s.radar_permittivity(150e9),
                    Catch::Contains("/materials/0/radar") && Catch::Contains("[60, 90] GHz"));
  // The exact table ends are valid despite 8e-6 * 1e6 not being exactly 8 in binary.
  CHECK(std::abs(s.lwir_index(8e-6) - std::complex<double>(1.2, 0.1)) < 1e-9);
  CHECK(std::abs(s.lwir_index(12e-6) - std::complex<double>(1.6, 0.3)) < 1e-9);
  CHECK_THROWS_WITH(s.lwir_index(14e-6),
                    Catch::Contains("/materials/0/lwir") && Catch::Contains("14 um"));
  CHECK(s.lwir_index_varies());  // n changes by 0.4 across the table
}

TEST_CASE("the embedded standard library equals materials/library/standard.json",
          "[materials][library]") {
  // Round trip of the compiled-in copy against the file it was built from: same names in the
  // same order, same parameters.
  CHECK(MaterialLibrary::is_embedded(kStandardLibrary));
  CHECK_FALSE(MaterialLibrary::is_embedded("materials/library/standard.json"));
  MaterialLibrary embedded;
  embedded.merge_embedded(kStandardLibrary);
  const MaterialLibrary file =
      MaterialLibrary::load(std::string(RAYSENSE_SOURCE_DIR) + "/materials/library/standard.json");
  REQUIRE(embedded.names() == file.names());
  for (const auto& name : file.names()) {
    INFO(name);
    CHECK(embedded.at(name).temperature_K == file.at(name).temperature_K);
  }
  MaterialLibrary lib;
  try {
    lib.merge_embedded("nosuch");
    FAIL("unknown embedded library accepted");
  } catch (const InputError& e) {
    CHECK_THAT(e.expected(), Catch::Contains("standard"));
  }
}
