// The bad-input table of issue 17: every input below must end in one line
// `error: ...found ..., expected ...` with exit code 2, within 10 s, with no crash trace and
// nothing written into the output folder it names. Inputs that used to crash, abort, write
// into `/`, allocate gigabytes or pass silently are all here.
#include <catch2/catch.hpp>

#include <chrono>
#include <string>
#include <vector>

#include "test_cli_common.h"

using namespace clitest;

namespace {

struct BadInput {
  const char* what;
  std::string args;  // after `raysense`; {T} is the temp folder, {O} the output folder
};

std::string expand(std::string s, const fs::path& t, const fs::path& o) {
  for (std::size_t p; (p = s.find("{T}")) != std::string::npos;) s.replace(p, 3, t.string());
  for (std::size_t p; (p = s.find("{O}")) != std::string::npos;) s.replace(p, 3, o.string());
  return s;
}

// A small valid scene with one radar; `extra` is spliced into the sensor, `object_extra` into
// the crate object, `top_extra` into the top level.
std::string scene_text(const std::string& sensor_extra = "", const std::string& object_extra = "",
                       const std::string& top_extra = "",
                       const std::string& preset = "navtech_cts350x") {
  return R"({)" + top_extra + R"(
  "materials": ["standard"],
  "objects": [
    {"name": "ground", "mesh": {"builtin": "plane", "params": {"size_m": [40, 40]}},
     "material": "asphalt"},
    {"name": "crate", "mesh": {"builtin": "box", "params": {"size_m": [2, 1, 1]}},
     "material": "wood", "pose": {"position_m": [10, 0, 0]})" +
         object_extra + R"(}
  ],
  "sensors": [{"name": "radar", "preset": ")" +
         preset + R"(", "pose": {"position_m": [0, 0, 1.8]})" + sensor_extra + R"(}]
})";
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  return s.replace(s.find(from), from.size(), to);
}

// A binary PLY whose header claims 10^9 vertices and faces, padded to ~2.2 kB (issue 17: 62 s
// and 11.6 GB before the error).
std::string huge_ply() {
  std::string s =
      "ply\nformat binary_little_endian 1.0\nelement vertex 1000000000\nproperty float x\n"
      "property float y\nproperty float z\nelement face 1000000000\n"
      "property list uchar int vertex_indices\nend_header\n";
  return s + std::string(2200 - s.size(), '\0');
}

}  // namespace

TEST_CASE("bad inputs: exit 2, found/expected, nothing written, fast", "[cli][bad_inputs]") {
  TempDir t("bad");
  const fs::path out = t / "out";
  fs::create_directories(out);
  write_text(t / "ok.json", scene_text());
  write_text(t / "deep.json", std::string(100000, '[') + std::string(100000, ']'));
  write_text(t / "dup_seed.json", scene_text("", "", R"("seed": 1, "seed": 2,)"));
  write_text(t / "dup_material.json", scene_text("", R"(, "material": "brick")"));
  write_text(t / "far.json", replaced(scene_text(), "[10, 0, 0]", "[1e308, 0, 0]"));
  write_text(t / "yaw.json", replaced(scene_text(), "\"position_m\": [10",
                                      "\"yaw_deg\": 1e300, \"position_m\": [10"));
  write_text(t / "preset.json", scene_text("", "", "", "navtek"));
  write_text(t / "f0.json", scene_text(R"(, "overrides": {"waveform": {"f0_hz": 1.2e12}})"));
  write_text(t / "chirps.json",
             scene_text(R"(, "overrides": {"waveform": {"chirps_per_azimuth": 4294967297}})"));
  write_text(t / "library.json", replaced(scene_text(), "\"standard\"", "\"nosuchlibrary\""));
  write_text(t / "material.json", replaced(scene_text(), "\"wood\"", "\"unobtainium\""));
  write_text(t / "syntax.json", "{\"objects\": [");
  write_text(t / "huge.ply", huge_ply());
  write_text(t / "garbage.ply",
             "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
             "property float y\nproperty float z\nelement face 1\n"
             "property list uchar int vertex_indices\nend_header\n"
             "0 0 0\n1 0 zz\n0 1 0\n3 0 1 7\n");
  fs::create_directories(t / "data");
  // Detections for eval's output checks: written outside the output folder before the table.
  const RunResult det = run_raysense("-q detect validation/data/radiate_fog_6_0 --frames 1 -o " +
                                     sh_quote((t / "det.json").string()));
  REQUIRE(det.status == 0);

  const std::string fog = "validation/data/radiate_fog_6_0";
  std::vector<BadInput> table = {
      {"scene nested 100 000 levels deep (was SIGSEGV)", "scene check {T}/deep.json"},
      {"render -o \"\" (wrote into /)", "render {T}/ok.json --sensor radar -o ''"},
      {"render -o /", "render {T}/ok.json --sensor radar -o /"},
      {"PLY header claiming 1e9 vertices (was 62 s, 11.6 GB)",
       "rcs {T}/huge.ply --freq-ghz 10 -o {O}/a.csv"},
      {"corrupt PLY body (assimp throws)", "rcs {T}/garbage.ply --freq-ghz 10 -o {O}/a.csv"},
      {"rcs --freq-ghz nan (was exit 0)", "rcs builtin:sphere --freq-ghz nan -o {O}/a.csv"},
      {"rcs --freq-ghz -3", "rcs builtin:sphere --freq-ghz -3 -o {O}/a.csv"},
      {"rcs --freq-ghz 1e-30", "rcs builtin:sphere --freq-ghz 1e-30 -o {O}/a.csv"},
      {"rcs --freq-ghz 1e400", "rcs builtin:sphere --freq-ghz 1e400 -o {O}/a.csv"},
      {"rcs --az-deg 0:1e308:1e-300 (was an empty CSV)",
       "rcs builtin:sphere --freq-ghz 10 --az-deg 0:1e308:1e-300 -o {O}/a.csv"},
      {"rcs --az-deg 0:10:1e-9 (too many steps)",
       "rcs builtin:sphere --freq-ghz 10 --az-deg 0:10:1e-9 -o {O}/a.csv"},
      {"rcs --el-deg 1000", "rcs builtin:sphere --freq-ghz 10 --el-deg 1000 -o {O}/a.csv"},
      {"rcs --rx-el-deg nan", "rcs builtin:sphere --freq-ghz 10 --rx-el-deg nan -o {O}/a.csv"},
      {"rcs --max-bounces 0", "rcs builtin:sphere --freq-ghz 10 --max-bounces 0 -o {O}/a.csv"},
      {"rcs --rays-per-wavelength inf",
       "rcs builtin:sphere --freq-ghz 10 --rays-per-wavelength inf -o {O}/a.csv"},
      {"rcs --pol XY", "rcs builtin:sphere --freq-ghz 10 --pol XY -o {O}/a.csv"},
      {"rcs --foo (unknown flag)", "rcs builtin:sphere --freq-ghz 10 --foo -o {O}/a.csv"},
      {"rcs without --freq-ghz", "rcs builtin:sphere -o {O}/a.csv"},
      {"rcs -o into a missing folder", "rcs builtin:sphere --freq-ghz 10 -o {O}/nodir/a.csv"},
      {"rcs -o an existing folder", "rcs builtin:sphere --freq-ghz 10 -o {O}"},
      {"-j 100000", "-j 100000 rcs builtin:sphere --freq-ghz 10 -o {O}/a.csv"},
      {"-j -1", "-j -1 rcs builtin:sphere --freq-ghz 10 -o {O}/a.csv"},
      {"-j abc after the subcommand", "rcs builtin:sphere --freq-ghz 10 -o {O}/a.csv -j abc"},
      {"unknown command", "rendr {T}/ok.json"},
      {"render --frames 99999999999",
       "render {T}/ok.json --sensor radar -o {O}/r --frames 99999999999"},
      {"render --frames 0", "render {T}/ok.json --sensor radar -o {O}/r --frames 0"},
      {"render --frame 3 (unknown flag)", "render {T}/ok.json --sensor radar -o {O}/r --frame 3"},
      {"render --start-time-s nan",
       "render {T}/ok.json --sensor radar -o {O}/r --start-time-s nan"},
      {"render --start-time-s 1e400",
       "render {T}/ok.json --sensor radar -o {O}/r --start-time-s 1e400"},
      {"render --seed -5", "render {T}/ok.json --sensor radar -o {O}/r --seed -5"},
      {"render --sensor unknown", "render {T}/ok.json --sensor lidar -o {O}/r"},
      {"radar override f0_hz 1.2e12 (P.676 range)", "render {T}/f0.json --sensor radar -o {O}/r"},
      {"override chirps_per_azimuth 2^32+1 (was truncated to 1)",
       "render {T}/chirps.json --sensor radar -o {O}/r"},
      {"unknown preset in scene check", "scene check {T}/preset.json"},
      {"duplicate \"seed\"", "scene check {T}/dup_seed.json"},
      {"duplicate \"material\" in one object", "scene check {T}/dup_material.json"},
      {"position_m 1e308", "scene check {T}/far.json"},
      {"yaw_deg 1e300", "scene check {T}/yaw.json"},
      {"unknown material library", "scene check {T}/library.json"},
      {"unknown material", "scene check {T}/material.json"},
      {"JSON syntax error", "scene check {T}/syntax.json"},
      {"missing scene file", "scene check {T}/nosuch.json"},
      {"scene view --normals into a missing folder (first output was left)",
       "scene view {T}/ok.json -o {O}/d.png --normals {O}/nodir/n.png"},
      {"eval --plot into a missing folder (the CSV was left)",
       "eval --pred {T}/det.json --gt " + fog + " --csv {O}/ok.csv --plot {O}/nodir/x.png"},
      {"eval --iou nan", "eval --pred {T}/det.json --gt " + fog + " --iou nan -o {O}/m.json"},
      {"detect --pfa 2", "detect " + fog + " --pfa 2 -o {O}/d.json"},
      {"detect --min-points 0", "detect " + fog + " --min-points 0 -o {O}/d.json"},
      {"detect --frames -1", "detect " + fog + " --frames -1 -o {O}/d.json"},
      {"detect -o into a missing folder", "detect " + fog + " -o {O}/nodir/d.json"},
      {"atten snow:1000", "atten --freq-ghz 77 --weather snow:1000"},
      {"atten --freq-ghz 2000", "atten --freq-ghz 2000"},
      {"atten --range-m -1", "atten --freq-ghz 77 --range-m -1"},
      {"augment --count 0", "augment {T}/ok.json --range-m 10 --new-range-m 20 --count 0 -o {O}/a"},
      {"train --lr -1 (was a LibTorch trace)", "train {T}/data --lr -1 -o {O}/m.pt"},
      {"train --lr nan", "train {T}/data --lr nan -o {O}/m.pt"},
      {"train --epochs 0", "train {T}/data --epochs 0 -o {O}/m.pt"},
      {"train --batch 0", "train {T}/data --batch 0 -o {O}/m.pt"},
      {"train --momentum 1.5", "train {T}/data --momentum 1.5 -o {O}/m.pt"},
      {"train missing data folder", "train {T}/nodata -o {O}/m.pt"},
      {"bench --repeats 0", "bench --repeats 0"},
  };
#ifdef RAYSENSE_TEST_HAVE_CNN
  // Only a LibTorch build checks `predict`'s inputs (without it every learning command is one
  // refusal, exit 2: tests/cli/test_cli_learn_dispatch.cpp).
  table.push_back({"predict with a model that is not a LibTorch archive",
                   "predict {T}/ok.json {T}/data -o {O}/p.json"});
  table.push_back(
      {"predict missing crops folder", "predict {T}/ok.json {T}/nocrops -o {O}/p.json"});
#endif
  REQUIRE(table.size() >= 40);
  for (const auto& c : table) {
    const std::string args = expand(c.args, t.path(), out);
    INFO(c.what << "\n  raysense " << args);
    const auto t0 = std::chrono::steady_clock::now();
    const RunResult r = run_raysense(args);
    const double secs =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    INFO("stderr: " << r.err);
    CHECK(r.status == 2);
    CHECK(starts_with(r.err, "error: "));
    CHECK(contains(r.err, "found "));
    CHECK(contains(r.err, ", expected "));
    CHECK_FALSE(looks_like_crash(r.err));
    CHECK(secs < 10.0);  // issue 17: no input may cost more than 10 s before its error
    CHECK(files_under(out).empty());
    for (const auto& p : fs::directory_iterator(out)) fs::remove_all(p.path());
  }
  // `-o ""` once wrote frames and meta.json into the root folder.
  CHECK_FALSE(fs::exists("/Navtech_Polar"));
}

TEST_CASE("bad inputs: the message names the place and suggests the flag", "[cli][bad_inputs]") {
  TempDir t("badmsg");
  write_text(t / "dup.json", R"({"objects": [{"name": "a", "name": "b"}]})");
  const RunResult dup = run_raysense("scene check " + sh_quote((t / "dup.json").string()));
  CHECK(dup.status == 2);
  CHECK_THAT(dup.err, Catch::Contains("/objects/0/name: found duplicate key \"name\""));
  const RunResult typo = run_raysense("rcs builtin:sphere --freq-gz 10 -o x.csv");
  CHECK(typo.status == 2);
  CHECK_THAT(typo.err, Catch::Contains("--freq-gz: found unknown flag"));
  CHECK_THAT(typo.err, Catch::Contains("did you mean --freq-ghz?"));
  const RunResult cmd = run_raysense("rendr x");
  CHECK_THAT(cmd.err, Catch::Contains("did you mean render?"));
  const RunResult nan = run_raysense("rcs builtin:sphere --freq-ghz nan -o x.csv");
  CHECK_THAT(nan.err, Catch::StartsWith("error: --freq-ghz: found \"nan\", expected"));
  write_text(t / "preset.json", scene_text("", "", "", "navtek"));
  const RunResult preset = run_raysense("scene check " + sh_quote((t / "preset.json").string()));
  CHECK_THAT(preset.err, Catch::Contains("/sensors/0/preset: found unknown preset \"navtek\""));
  CHECK_THAT(preset.err, Catch::Contains("navtech_cts350x"));  // the known presets are listed
  write_text(t / "f0.json", scene_text(R"(, "overrides": {"waveform": {"f0_hz": 1.2e12}})"));
  const RunResult f0 = run_raysense("render " + sh_quote((t / "f0.json").string()) +
                                    " --sensor radar -o " + sh_quote((t / "r").string()));
  CHECK(f0.status == 2);
  CHECK_THAT(f0.err, Catch::Contains("/sensors/0/overrides/waveform/f0_hz: found"));
}

TEST_CASE("global flags are accepted after the subcommand", "[cli][bad_inputs]") {
  TempDir t("global");
  const fs::path csv = t / "a.csv";
  const RunResult r =
      run_raysense("rcs builtin:sphere --freq-ghz 10 -o " + sh_quote(csv.string()) + " -q -j 1");
  CHECK(r.status == 0);
  CHECK(r.err.empty());  // -q took effect: no progress output
  CHECK(fs::exists(csv));
}

TEST_CASE("detect on degenerate clusters does not abort (was rotatingCalipers)",
          "[cli][bad_inputs]") {
  TempDir t("degenerate");
  for (const char* eps : {"1.0", "1.2"}) {
    const fs::path out = t / (std::string("d") + eps + ".json");
    const RunResult r =
        run_raysense("-q detect validation/data/radiate_fog_6_0 --eps-m " + std::string(eps) +
                     " --min-points 5 -o " + sh_quote(out.string()));
    INFO(r.err);
    CHECK(r.status == 0);
    CHECK(fs::exists(out));
  }
}

TEST_CASE("an example scene copied to another folder still loads", "[cli][bad_inputs]") {
  // "materials": ["standard"] is compiled in: no path relative to the source tree.
  TempDir t("copied");
  fs::copy_file(fs::path(RAYSENSE_SOURCE_DIR) / "scenes/examples/street.json", t / "street.json");
  const std::string cmd = "cd " + sh_quote(t.path().string()) + " && " + sh_quote(RAYSENSE_EXE) +
                          " scene check street.json >/dev/null 2>&1";
  CHECK(std::system(cmd.c_str()) == 0);
  // `raysense bench` without a scene uses the compiled-in street example, from any folder.
  const std::string bench = "cd " + sh_quote(t.path().string()) + " && " + sh_quote(RAYSENSE_EXE) +
                            " -q bench --repeats 1 >/dev/null 2>&1";
  CHECK(std::system(bench.c_str()) == 0);
}
