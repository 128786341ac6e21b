// Dataset orchestration in-process: checksums, shard specs, the turntable kind's output, and a
// stopped-then-resumed run (torn journal line, stray temporary) giving the bytes of one run.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdlib>

#include <opencv2/imgcodecs.hpp>

#include <set>

#include "dataset_test_util.h"
#include "recognition/coco_io.h"
#include "recognition/lwir_stack_io.h"
#include "sim/core/error.h"
#include "sim/core/hash.h"
#include "sim/core/json_io.h"
#include "sim/core/progress.h"
#include "sim/core/run_meta.h"
#include "sim/pipeline/dataset_run.h"

using namespace raysense;
using namespace datasettest;
namespace rec = raysense::recognition;
using core::Json;

namespace {
struct TempDir {
  static inline std::atomic<int> counter{0};
  fs::path path;
  explicit TempDir(const std::string& tag) {
    path = fs::temp_directory_path() /
           ("raysense_dataset_" + tag + "_" + std::to_string(::getpid()) + "_" +
            std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()) + "_" +
            std::to_string(counter++));
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};
pipeline::DatasetRunOptions tiny_run(const fs::path& cfg, const fs::path& out) {
  pipeline::DatasetRunOptions o;
  o.kind = "turntable";
  o.config_file = cfg.string();
  o.out_dir = out.string();
  o.quiet = true;
  return o;
}
}  // namespace

TEST_CASE("FNV-1a 64 matches the published test vectors", "[dataset]") {
  // Vectors from the FNV reference (Noll, "FNV test vectors", isthe.com/chongo/tech/comp/fnv).
  CHECK(core::hex64(core::fnv1a64("")) == "cbf29ce484222325");
  CHECK(core::hex64(core::fnv1a64("a")) == "af63dc4c8601ec8c");
  CHECK(core::hex64(core::fnv1a64("foobar")) == "85944171f73967e8");
}

TEST_CASE("shard specs from flags and from job-array environments", "[dataset]") {
  CHECK(pipeline::parse_shard("3/4", "--shard").index == 3);
  CHECK(pipeline::parse_shard("0/1", "--shard").count == 1);
  for (const char* bad : {"5/4", "4/4", "-1/4", "1/0", "a/b", "1", "/4", "1/", "1/4/2"}) {
    try {
      pipeline::parse_shard(bad, "--shard");
      FAIL("accepted " << bad);
    } catch (const InputError& e) {
      CHECK(e.location() == "--shard");
    }
  }
  ::unsetenv("SLURM_ARRAY_TASK_ID");
  ::unsetenv("SLURM_ARRAY_TASK_MIN");
  ::unsetenv("SLURM_ARRAY_TASK_COUNT");
  ::setenv("JOB_COMPLETION_INDEX", "2", 1);
  ::setenv("RAYSENSE_SHARD_COUNT", "3", 1);
  auto s = pipeline::shard_from_env();
  CHECK((s.index == 2 && s.count == 3));
  ::unsetenv("JOB_COMPLETION_INDEX");
  ::unsetenv("RAYSENSE_SHARD_COUNT");
  ::setenv("SLURM_ARRAY_TASK_ID", "5", 1);
  ::setenv("SLURM_ARRAY_TASK_MIN", "4", 1);
  ::setenv("SLURM_ARRAY_TASK_COUNT", "4", 1);
  s = pipeline::shard_from_env();
  CHECK((s.index == 1 && s.count == 4));
  ::setenv("SLURM_ARRAY_TASK_ID", "9", 1);
  CHECK_THROWS_AS(pipeline::shard_from_env(), InputError);  // 5/4
  ::unsetenv("SLURM_ARRAY_TASK_ID");
  ::unsetenv("SLURM_ARRAY_TASK_MIN");
  ::unsetenv("SLURM_ARRAY_TASK_COUNT");
  CHECK_THROWS_AS(pipeline::shard_from_env(), InputError);
}

TEST_CASE("turntable: crops per class and receiver, CSV index, object at the crop centre",
          "[dataset]") {
  TempDir t("tt");
  write_text(t.path / "tt.json", tiny_turntable_config());
  const auto r = pipeline::run_dataset(tiny_run(t.path / "tt.json", t.path / "out"));
  CHECK(r.complete);
  CHECK(r.frames_total == 6);
  CHECK(r.frames_rendered == 6);
  const std::string csv = read_bytes(t.path / "out" / "index.csv");
  CHECK(std::count(csv.begin(), csv.end(), '\n') == 1 + 6 * 3);
  int crops = 0;
  for (const char* cls : {"trolley", "traffic_cone", "stuffed_dog"})
    for (const auto& e : fs::directory_iterator(t.path / "out" / "images" / cls)) {
      const cv::Mat img = cv::imread(e.path().string(), cv::IMREAD_UNCHANGED);
      REQUIRE(img.type() == CV_8UC1);
      CHECK((img.rows == 40 && img.cols == 40));
      ++crops;
      if (std::string(cls) != "trolley") continue;
      // The metal trolley is the strongest scatterer in the crop; the crop is centred on it
      // (turntable at 2.0 m), so its brightest pixel lies within the trolley's 0.95 m extent of
      // the centre, i.e. within 0.5 m = 20 cells of it (the crop is 1 m, 40 cells).
      cv::Point at;
      double mx = 0;
      cv::minMaxLoc(img, nullptr, &mx, nullptr, &at);
      CHECK(mx > 0);
      CHECK(std::abs(at.x - 19.5) <= 20);
      CHECK(std::abs(at.y - 19.5) <= 20);
    }
  CHECK(crops == 18);
  // A rerun finds everything done and leaves every byte as it was.
  const auto before = snapshot(t.path / "out");
  const auto again = pipeline::run_dataset(tiny_run(t.path / "tt.json", t.path / "out"));
  CHECK(again.frames_rendered == 0);
  CHECK(again.frames_skipped == 6);
  CHECK(snapshot(t.path / "out") == before);
}

TEST_CASE("a stopped run with a torn journal line and a stray temporary resumes to the same bytes",
          "[dataset]") {
  TempDir t("resume");
  write_text(t.path / "tt.json", tiny_turntable_config());
  pipeline::run_dataset(tiny_run(t.path / "tt.json", t.path / "one"));
  auto o = tiny_run(t.path / "tt.json", t.path / "two");
  o.max_new_frames = 2;
  const auto part = pipeline::run_dataset(o);
  CHECK_FALSE(part.complete);
  CHECK(part.frames_rendered == 2);
  CHECK_FALSE(fs::exists(t.path / "two" / "index.csv"));
  // As after kill -9: half a journal line, a temporary, and files of a frame whose journal line
  // was never written (frame 5's crop with wrong bytes).
  {
    std::ofstream j(t.path / "two" / ".journal.jsonl", std::ios::app | std::ios::binary);
    j << "{\"frame\": 4, \"files\": [{\"pa";
  }
  write_text(t.path / "two" / "images" / "stuffed_dog" / "x.png.999.tmp", "partial");
  write_text(t.path / "two" / "images" / "stuffed_dog" / "stuffed_dog_2m_az001_rx1.png", "junk");
  o.max_new_frames = 0;
  const auto rest = pipeline::run_dataset(o);
  CHECK(rest.complete);
  CHECK(rest.frames_skipped == 2);
  CHECK(rest.frames_rendered == 4);
  CHECK(snapshot(t.path / "two") == snapshot(t.path / "one"));
}

TEST_CASE("a folder holding another dataset is refused before anything is written", "[dataset]") {
  TempDir t("other");
  write_text(t.path / "tt.json", tiny_turntable_config());
  auto o = tiny_run(t.path / "tt.json", t.path / "out");
  o.max_new_frames = 1;
  pipeline::run_dataset(o);
  const auto before = snapshot(t.path / "out");
  o.seed = 99;  // another seed = another dataset
  try {
    pipeline::run_dataset(o);
    FAIL("accepted a folder of another dataset");
  } catch (const InputError& e) {
    CHECK(e.location() == "-o");
  }
  CHECK(snapshot(t.path / "out") == before);
}

namespace {
// Rewrites a folder's meta.json as another build of raysense would have written it.
void stamp_version(const fs::path& dir, const std::string& version) {
  Json meta = core::load_json_file((dir / "meta.json").string());
  meta["version"] = version;
  core::write_json_file((dir / "meta.json").string(), meta);
}
// Every file's bytes but meta.json's (which records the builds that wrote the folder).
std::map<std::string, std::string> snapshot_but_meta(const fs::path& dir) {
  auto s = snapshot(dir);
  s.erase("meta.json");
  return s;
}
}  // namespace

TEST_CASE("a dataset started by another build (new commit) resumes, and meta.json lists both",
          "[dataset]") {
  TempDir t("rebuild");
  write_text(t.path / "tt.json", tiny_turntable_config());
  pipeline::run_dataset(tiny_run(t.path / "tt.json", t.path / "one"));
  auto o = tiny_run(t.path / "tt.json", t.path / "two");
  o.max_new_frames = 2;
  pipeline::run_dataset(o);
  stamp_version(t.path / "two", "0.0.0-older-commit");
  o.max_new_frames = 0;
  const auto rest = pipeline::run_dataset(o);
  CHECK(rest.complete);
  CHECK(rest.frames_skipped == 2);  // the other build's frames are kept
  CHECK(rest.frames_rendered == 4);
  CHECK(snapshot_but_meta(t.path / "two") == snapshot_but_meta(t.path / "one"));
  const Json one = core::load_json_file((t.path / "one" / "meta.json").string());
  const Json two = core::load_json_file((t.path / "two" / "meta.json").string());
  CHECK(pipeline::output_identity(two) == pipeline::output_identity(one));
  CHECK(two["version"] == "0.0.0-older-commit");
  CHECK(two[pipeline::kOtherVersions] == Json::array({core::tool_version()}));
  CHECK_FALSE(one.contains(pipeline::kOtherVersions));
  // A folder of another layout (format) is still refused, untouched.
  Json old_format = two;
  old_format["format"] = pipeline::kDatasetFormat + 1;
  core::write_json_file((t.path / "two" / "meta.json").string(), old_format);
  const auto before = snapshot(t.path / "two");
  CHECK_THROWS_AS(pipeline::run_dataset(o), InputError);
  CHECK(snapshot(t.path / "two") == before);
}

TEST_CASE("shards rendered by different builds merge, and the merged meta.json lists both",
          "[dataset]") {
  TempDir t("shard_builds");
  write_text(t.path / "tt.json", tiny_turntable_config());
  pipeline::run_dataset(tiny_run(t.path / "tt.json", t.path / "one"));
  std::vector<std::string> shards;
  for (int i = 0; i < 2; ++i) {
    auto o = tiny_run(t.path / "tt.json", t.path / ("s" + std::to_string(i)));
    o.shard = {i, 2};
    pipeline::run_dataset(o);
    shards.push_back(o.out_dir);
  }
  stamp_version(t.path / "s1", "0.0.0-rerun-after-rebuild");
  const auto merged = pipeline::merge_dataset_shards(shards, (t.path / "m").string(), true);
  CHECK(merged.complete);
  CHECK(snapshot_but_meta(t.path / "m") == snapshot_but_meta(t.path / "one"));
  const Json m = core::load_json_file((t.path / "m" / "meta.json").string());
  CHECK(m["version"] == core::tool_version());
  CHECK(m[pipeline::kOtherVersions] == Json::array({"0.0.0-rerun-after-rebuild"}));
}

TEST_CASE("pol_lwir: frames renamed into sequences, COCO assembled, read back", "[dataset]") {
  TempDir t("lwir");
  write_text(t.path / "lw.json", R"({"seed": 3, "sequences": 2, "frames_per_sequence": 2,
    "weather": {"sunny": 1, "night": 1}, "scenario": {"layouts": {"straight": 1}, "actors": [3, 4]}})");
  pipeline::DatasetRunOptions o;
  o.kind = "pol_lwir";
  o.config_file = (t.path / "lw.json").string();
  o.out_dir = (t.path / "out").string();
  o.quiet = true;
  const auto r = pipeline::run_dataset(o);
  REQUIRE(r.complete);
  int sequences = 0;
  std::set<std::string> weathers;
  for (const auto& e : fs::directory_iterator(t.path / "out")) {
    if (!e.is_directory()) continue;
    ++sequences;
    weathers.insert(e.path().filename().string().substr(0, 5));
    CHECK(rec::list_lwir_frames(e.path().string()) == std::vector<int>{1, 2});
    for (int f : {1, 2}) CHECK_NOTHROW(rec::read_lwir_frame(e.path().string(), f));
    const auto coco = rec::read_coco(rec::lwir_coco_path(e.path().string()));
    CHECK(coco.images.size() == 2);
    CHECK(coco.categories.size() == 8);
    // No staging folder is left behind.
    for (const auto& s : fs::directory_iterator(e.path()))
      CHECK(s.path().filename().string().rfind(".staging", 0) == std::string::npos);
  }
  CHECK(sequences == 2);
  CHECK(weathers == std::set<std::string>{"sunny", "night"});  // 1:1 shares over 2 sequences
}
