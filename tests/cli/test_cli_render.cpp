// End-to-end test of `raysense render` on a small scene written by the test: the RADIATE
// folder layout, image sizes, the run record, determinism across runs and thread counts, the
// --sensor error, render -> detect -> eval, and refusing / --overwrite of a used folder.
#include <signal.h>
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <tuple>
#include <vector>

#include "test_cli_common.h"

using namespace clitest;
using nlohmann::json;

namespace {

// Two square trihedrals (openings toward the radar, yaw 180: their axis is +x) and a car on a
// 60 m plane; one Navtech CTS350-X made cheap: 40 azimuths, coarse 0.2 deg ray grid. With 40
// azimuths column k is centred on 0.45 + 9 k deg clockwise from +x (preset start_az_deg), and the
// beam is 1.8 deg wide both ways, so each trihedral sits on a column centre at the radar's
// height: cr_near 12.0 m away on column 39 (351.45 deg), cr_far 22.0 m away on column 1
// (9.45 deg).
const char* kSmallScene = R"({
  "description": "CLI test: two corner reflectors and a car on a plane",
  "objects": [
    {"name": "ground", "mesh": {"builtin": "plane", "params": {"size_m": [60, 60]}},
     "material": "asphalt"},
    {"name": "cr_near", "mesh": {"builtin": "trihedral_square", "params": {"edge_m": 0.3}},
     "material": "metal", "pose": {"position_m": [11.867, 1.784, 1.7], "yaw_deg": 180}},
    {"name": "cr_far", "mesh": {"builtin": "trihedral_square", "params": {"edge_m": 0.3}},
     "material": "metal", "pose": {"position_m": [21.701, -3.612, 1.7], "yaw_deg": 180}},
    {"name": "car_1", "class": "car", "mesh": {"builtin": "car"}, "material": "car_paint",
     "pose": {"position_m": [-15, 6, 0], "yaw_deg": 90}}
  ],
  "sensors": [
    {"name": "radar", "preset": "navtech_cts350x", "pose": {"position_m": [0, 0, 1.8]},
     "overrides": {"scan": {"azimuth_count": 40, "rotation_rate_hz": 40},
                   "tracing": {"ray_step_az_deg": 0.2, "ray_step_el_deg": 0.2}}},
    {"name": "radar_b", "preset": "navtech_cts350x", "pose": {"position_m": [0, 0, 1.8]},
     "overrides": {"scan": {"azimuth_count": 40, "rotation_rate_hz": 40},
                   "tracing": {"ray_step_az_deg": 0.2, "ray_step_el_deg": 0.2}}}
  ],
  "seed": 11
})";

RunResult render(const fs::path& scene, const fs::path& out, const std::string& global = "-q",
                 const std::string& extra = "") {
  return run_raysense(global + " render " + sh_quote(scene.string()) + " --sensor radar -o " +
                      sh_quote(out.string()) + " " + extra);
}

}  // namespace

TEST_CASE("render writes a RADIATE-style folder, deterministically", "[cli][render]") {
  TempDir dir("render");
  const fs::path scene = dir / "small.json";
  write_text(scene, kSmallScene);

  const fs::path a = dir / "run_a";
  const RunResult r = render(scene, a, "-q -j 2", "--seed 5");
  INFO(r.out << r.err);
  REQUIRE(r.status == 0);

  // docs/design.md §2 / RADIATE: polar PNG width = azimuths (40 from the override), height = range
  // bins (576 for the CTS350-X, as in RADIATE); 8-bit grey.
  const cv::Mat polar = cv::imread((a / "Navtech_Polar/000001.png").string(), cv::IMREAD_UNCHANGED);
  REQUIRE_FALSE(polar.empty());
  CHECK(polar.rows == 576);
  CHECK(polar.cols == 40);
  CHECK(polar.type() == CV_8UC1);
  // The trihedrals against the radar equation: P_r = P_t G^2 lambda^2 sigma / ((4 pi)^3 R^4) with
  // the preset's P_t = 10 dBm, G ~ 40 dBi (1.8 x 1.8 deg), lambda = 3.9 mm and sigma =
  // 12 pi a^4 / lambda^2 = 43 dBsm (a = 0.3 m) gives about -22 dBW at 12 m and -32 dBW at 22 m,
  // 70-80 dB over the preset's ADC full scale (-102 dBW): both saturate the receiver, and a clipped
  // tone's bin reads its square-wave fundamental, (4 / pi)^2 A^2 = full scale + 2.10 dB
  // (sensors/radar/if_impairments.h). Through the output stage (3.16 levels/dB, 0-level
  // -148.85 dBW, range gain -0.69 dB at 12 m and +0.60 dB at 22 m from the preset's table) that is
  // 152.5 and 156.6 levels in their range bin (R / 0.1736 m: 69 and 127) on their column, far
  // above the background. Tolerance: -3 levels (-1 dB) for the Hann scalloping of a target
  // between bins (<= 0.6 dB at the 1.5x zero-padded FFT) and the noise riding on the clipped
  // samples, +1 level for rounding.
  auto peak_near = [&](int col, double range_m) {
    const int bin = int(std::lround(range_m / 0.173611));
    double hi = 0;
    for (int r = bin - 2; r <= bin + 2; ++r) hi = std::max(hi, double(polar.at<uint8_t>(r, col)));
    return hi;
  };
  const double clipped_db = -102.0 + 20 * std::log10(4 / M_PI) + 148.85;
  for (const auto& [col, range_m, gain_db] : {std::tuple<int, double, double>{39, 12.0, -0.69},
                                              std::tuple<int, double, double>{1, 22.0, 0.60}}) {
    const double want = 3.16 * (clipped_db + gain_db);
    INFO("column " << col << ": peak " << peak_near(col, range_m) << ", saturated level " << want);
    CHECK(peak_near(col, range_m) >= want - 3.0);
    CHECK(peak_near(col, range_m) <= want + 1.0);
  }
  std::vector<uint8_t> background;
  for (int r = 0; r < polar.rows; ++r)
    for (int c = 0; c < polar.cols; ++c)
      if (c != 39 && c != 1) background.push_back(polar.at<uint8_t>(r, c));
  std::nth_element(background.begin(), background.begin() + background.size() / 2,
                   background.end());
  // Elsewhere the 1.8 deg beam at 1.8 m barely lights the asphalt (grazing angles far below
  // its axis), so most pixels hold only the receiver's thermal noise (the preset's fitted
  // clutter texture is off), which real RADIATE frames show at a median grey <= 18 in shadowed
  // sectors and open sky.
  CHECK(int(background[background.size() / 2]) <= 18);
  // Cartesian: sensor at the centre, one pixel per range bin each way: 2 x 576 = 1152.
  const cv::Mat cart =
      cv::imread((a / "Navtech_Cartesian/000001.png").string(), cv::IMREAD_UNCHANGED);
  REQUIRE_FALSE(cart.empty());
  CHECK(cart.rows == 1152);
  CHECK(cart.cols == 1152);
  CHECK(cart.depth() == CV_8U);
  // EXR power frame: check the OpenEXR magic number 0x762f3101.
  const std::string exr = read_text(a / "Navtech_Polar_power/000001.exr");
  REQUIRE(exr.size() > 4);
  CHECK((unsigned char)exr[0] == 0x76);
  CHECK((unsigned char)exr[1] == 0x2f);
  CHECK((unsigned char)exr[2] == 0x31);
  CHECK((unsigned char)exr[3] == 0x01);
  // RADIATE timestamp file: one "Frame: 000001 Time: ..." line for one frame.
  const std::string ts = read_text(a / "Navtech_Polar.txt");
  CHECK(starts_with(ts, "Frame: 000001 Time: "));
  // Annotations: valid JSON, with the one labelled object (car_1).
  const json ann = json::parse(read_text(a / "annotations/annotations.json"));
  REQUIRE(ann.is_array());
  REQUIRE(ann.size() == 1);  // only car_1 has a "class"
  CHECK(ann[0]["class_name"] == "car");
  // RADIATE box = [left, top, width, height] in Cartesian pixels; the sensor is at pixel
  // (576, 576), +x is up, +y is left, 0.175 m per pixel (RADIATE's range bin). car_1 sits at
  // world (-15, 6): centre column 576 - 6/0.175 = 541.7, centre row 576 + 15/0.175 = 661.7.
  const auto& pos = ann[0]["bboxes"][0]["position"];
  const double cx = pos[0].get<double>() + pos[2].get<double>() / 2;
  const double cy = pos[1].get<double>() + pos[3].get<double>() / 2;
  CHECK(cx == Approx(576 - 6 / 0.175).margin(2.0));
  CHECK(cy == Approx(576 + 15 / 0.175).margin(2.0));
  // The run record (DESIGN §2: version, resolved config, seed, command line, wall time) is
  // raysense_run.json; meta.json holds RADIATE's own keys, which its training scripts read.
  const json run = json::parse(read_text(a / "raysense_run.json"));
  CHECK(run.contains("version"));
  CHECK(run.contains("config"));
  CHECK(run.contains("wall_time_s"));
  CHECK(run["status"] == "complete");
  REQUIRE(run.contains("seed"));
  CHECK(run["seed"] == 5);  // --seed 5 overrides the scene's 11
  REQUIRE(run.contains("command_line"));
  CHECK(contains(run["command_line"].dump(), "--seed"));
  const json meta = json::parse(read_text(a / "meta.json"));
  CHECK(meta["name"] == "run_a");
  for (const char* k : {"type", "set", "version"}) CHECK(meta.contains(k));
  CHECK_FALSE(meta.contains("config"));
  // The RADIATE SDK's loader reads the radar clock from Navtech_Cartesian.txt.
  CHECK(read_text(a / "Navtech_Cartesian.txt") == ts);
  CHECK(tmp_files_under(a).empty());

  // Same seed, one thread: byte-identical images (counter-based RNG, docs/design.md §2).
  const fs::path b = dir / "run_b";
  const RunResult rb = render(scene, b, "-q -j 1", "--seed 5");
  INFO(rb.err);
  REQUIRE(rb.status == 0);
  for (const char* f : {"Navtech_Polar/000001.png", "Navtech_Cartesian/000001.png"}) {
    INFO(f);
    CHECK(read_text(a / f) == read_text(b / f));
  }
  CHECK(read_text(a / "Navtech_Polar_power/000001.exr") ==
        read_text(b / "Navtech_Polar_power/000001.exr"));

  // A different seed changes the noise, so the polar image must differ: shows the
  // comparison above can fail.
  const fs::path c = dir / "run_c";
  const RunResult rc = render(scene, c, "-q -j 2", "--seed 6");
  REQUIRE(rc.status == 0);
  CHECK(read_text(a / "Navtech_Polar/000001.png") != read_text(c / "Navtech_Polar/000001.png"));
}

TEST_CASE("render --sensor with an unknown name exits 2 listing the scene's sensors",
          "[cli][render][errors]") {
  TempDir dir("render_bad");
  const fs::path scene = dir / "small.json";
  write_text(scene, kSmallScene);
  const fs::path out = dir / "out";
  const RunResult r = run_raysense("-q render " + sh_quote(scene.string()) + " --sensor nope -o " +
                                   sh_quote(out.string()));
  INFO(r.err);
  CHECK(r.status == 2);
  CHECK(starts_with(r.err, "error:"));
  CHECK(contains(r.err, "--sensor"));
  CHECK(contains(r.err, "nope"));
  CHECK(contains(r.err, "radar"));  // the scene's sensors are "radar" and "radar_b"
  CHECK(contains(r.err, "radar_b"));
  CHECK_FALSE(looks_like_crash(r.err));
  CHECK(files_under(out).empty());
  CHECK(tmp_files_under(dir.path()).empty());

  const RunResult f = render(scene, dir / "out2", "-q", "--frames 0");
  INFO(f.err);
  CHECK(f.status == 2);
  CHECK(contains(f.err, "--frames"));
  CHECK(files_under(dir / "out2").empty());
}

namespace {
// The same objects seen by the full CTS350-X scan (400 azimuths: the size `detect` expects of a
// RADIATE folder) with a coarse ray grid.
std::string full_scan_scene() {
  json j = json::parse(kSmallScene);
  j["sensors"] = json::parse(R"([{"name": "radar", "preset": "navtech_cts350x",
    "pose": {"position_m": [0, 0, 1.8]},
    "overrides": {"tracing": {"ray_step_az_deg": 0.3, "ray_step_el_deg": 0.3}}}])");
  return j.dump();
}
}  // namespace

TEST_CASE("render -> detect -> eval on what render wrote", "[cli][render][roundtrip]") {
  TempDir dir("render_detect_eval");
  const fs::path scene = dir / "full.json";
  write_text(scene, full_scan_scene());
  const fs::path out = dir / "seq";
  const RunResult r = render(scene, out, "-q", "--frames 2");
  INFO(r.out << r.err);
  REQUIRE(r.status == 0);
  const fs::path det = dir / "d.json";
  const RunResult d = run_raysense("-q detect " + sh_quote(out.string()) + " -o " +
                                   sh_quote(det.string()) + " --eps-m 1.0 --min-points 5");
  INFO(d.out << d.err);
  REQUIRE(d.status == 0);
  CHECK(contains(d.out, "2 frame(s)"));
  const RunResult e =
      run_raysense("-q eval --pred " + sh_quote(det.string()) + " --gt " + sh_quote(out.string()));
  INFO(e.out << e.err);
  REQUIRE(e.status == 0);
  CHECK(contains(e.out, "frames 2"));
  CHECK(contains(e.out, "ground truths 2"));          // car_1 in both frames
  CHECK(e.err.find("warning") == std::string::npos);  // raysense reads its own files cleanly

  // Rendering into the used folder refuses (exit 2, -o named, nothing changed) ...
  const std::string record = read_text(out / "raysense_run.json");
  const RunResult again = render(scene, out, "-q", "--frames 1");
  INFO(again.err);
  CHECK(again.status == 2);
  CHECK(starts_with(again.err, "error:"));
  CHECK(contains(again.err, "-o"));
  CHECK(contains(again.err, "--overwrite"));
  CHECK(read_text(out / "raysense_run.json") == record);
  CHECK(fs::exists(out / "Navtech_Polar/000002.png"));
  // ... and --overwrite replaces the old output entirely: frame 2 of the first run is gone.
  const RunResult over = render(scene, out, "-q", "--frames 1 --overwrite");
  INFO(over.err);
  CHECK(over.status == 0);
  CHECK_FALSE(fs::exists(out / "Navtech_Polar/000002.png"));
  CHECK_FALSE(fs::exists(out / "Navtech_Cartesian/000002.png"));
  CHECK(read_text(out / "Navtech_Polar.txt").find("000002") == std::string::npos);
  CHECK(tmp_files_under(out).empty());
}

TEST_CASE("render killed with SIGKILL at three moments: valid record, no orphan after re-run",
          "[cli][render][crash]") {
  TempDir dir("render_kill");
  const fs::path scene = dir / "small.json";
  write_text(scene, kSmallScene);
  const fs::path out = dir / "seq";
  // Three moments across the run (start-up, first frames, late frames) of a 6-frame render;
  // whatever was reached, the assertions below must hold.
  for (int delay_ms : {150, 600, 1500}) {
    INFO("killed after " << delay_ms << " ms");
    const pid_t pid = ::fork();
    REQUIRE(pid >= 0);
    if (pid == 0) {
      std::freopen("/dev/null", "w", stdout);
      std::freopen("/dev/null", "w", stderr);
      ::execl(RAYSENSE_EXE, RAYSENSE_EXE, "-q", "render", scene.c_str(), "--sensor", "radar", "-o",
              out.c_str(), "--frames", "6", "--overwrite", static_cast<char*>(nullptr));
      ::_exit(127);
    }
    ::usleep(useconds_t(delay_ms) * 1000);
    ::kill(pid, SIGKILL);
    int status = 0;
    ::waitpid(pid, &status, 0);
    // Every JSON file left is whole (temporary + rename); the record, if written, says the run
    // did not finish (or finished before the kill).
    for (const auto& p : files_under(out))
      if (p.extension() == ".json") {
        INFO(p.string());
        CHECK_NOTHROW(json::parse(read_text(p)));
      }
    if (fs::exists(out / "raysense_run.json")) {
      const std::string st = json::parse(read_text(out / "raysense_run.json"))["status"];
      CHECK((st == "running" || st == "complete"));
    }
  }
  // The re-run removes the killed runs' temporaries and output and completes.
  const RunResult r = render(scene, out, "-q", "--frames 2 --overwrite");
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK(tmp_files_under(out).empty());
  CHECK(json::parse(read_text(out / "raysense_run.json"))["status"] == "complete");
  CHECK_FALSE(fs::exists(out / "Navtech_Polar/000003.png"));
  CHECK(fs::exists(out / "Navtech_Cartesian/000002.png"));
}

TEST_CASE("eval reads the real RADIATE annotations with [] frames, as the dataset ships them",
          "[cli][eval][formats]") {
  TempDir dir("eval_real_empty");
  // fog_6_0's annotations with the bus's frame 3 and a tenth frame of both objects marked [].
  json ann = json::parse(read_text(fs::path(RAYSENSE_SOURCE_DIR) /
                                   "validation/data/radiate_fog_6_0/annotations/annotations.json"));
  ann[0]["bboxes"][2] = json::array();
  for (auto& o : ann) o["bboxes"].push_back(json::array());
  const fs::path gt = dir / "annotations.json";
  write_text(gt, ann.dump());
  // A detection file listing frames 1-10 with no detections: every ground truth is a miss.
  json det = {{"frames", json::array()}};
  for (int f = 1; f <= 10; ++f)
    det["frames"].push_back({{"frame", f}, {"detections", json::array()}});
  const fs::path pred = dir / "d.json";
  write_text(pred, det.dump());
  const RunResult e =
      run_raysense("-q eval --pred " + sh_quote(pred.string()) + " --gt " + sh_quote(gt.string()));
  INFO(e.out << e.err);
  REQUIRE(e.status == 0);
  CHECK(contains(e.out, "frames 10"));
  CHECK(contains(e.out, "ground truths 17"));  // 18 boxes of frames 1-9 less the bus's frame 3
}
