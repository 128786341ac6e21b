// `raysense sweep` end to end: a bad config is one error line naming the sweep file and the JSON
// pointer, exit 2, nothing written; a good one writes results.csv, plots, meta.json and the run
// record; shards run as separate processes merge into the bytes of one run.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include "test_cli_common.h"

using namespace clitest;
using Json = nlohmann::json;

namespace {
std::string q(const fs::path& p) { return sh_quote(p.string()); }

Json bandwidth_example() {
  return Json::parse(read_text(fs::path(RAYSENSE_SOURCE_DIR) / "scenes/sweeps/bandwidth.json"));
}
}  // namespace

TEST_CASE("sweep: bad configs exit 2 with the pointer, nothing written", "[cli][sweep]") {
  TempDir t("sweep_bad");
  struct Case {
    const char* what;
    void (*edit)(Json&);
    const char* pointer;
  };
  const Case cases[] = {
      {"unknown pointer", [](Json& d) { d["axes"][0]["pointer"] = "/sensor/waveform/nope_hz"; },
       "/axes/0/pointer"},
      {"empty axis", [](Json& d) { d["axes"][0]["values"] = Json::array(); }, "/axes/0/values"},
      {"wrong type", [](Json& d) { d["axes"][0]["values"][0] = true; }, "/axes/0/values/0"},
      {"unknown key", [](Json& d) { d["base"]["sensors"] = Json::array(); }, "/base/sensors"},
  };
  for (const Case& c : cases) {
    INFO(c.what);
    Json d = bandwidth_example();
    c.edit(d);
    write_text(t / "sweep.json", d.dump());
    const RunResult r = run_raysense("sweep " + q(t / "sweep.json") + " -o " + q(t / "out"));
    CHECK(r.status == 2);
    CHECK(starts_with(r.err, "error: " + (t / "sweep.json").string() + ": " + c.pointer + ":"));
    CHECK_FALSE(looks_like_crash(r.err));
    CHECK_FALSE(fs::exists(t / "out"));
  }
}

TEST_CASE("sweep: 2 shards as processes merged = one run, and outputs present", "[cli][sweep]") {
  TempDir t("sweep_shards");
  Json d = bandwidth_example();
  d["axes"][0]["values"] = {1e9, 2e9, 4e9};
  d["measure"] = {{{"type", "rcs"},
                   {"target", {{"kind", "trihedral"}, {"rcs_dbsm", 0}}},
                   {"az_deg", {0, 10, 20}}}};
  write_text(t / "sweep.json", d.dump());
  const std::string cfg = q(t / "sweep.json");
  REQUIRE(run_raysense("sweep " + cfg + " -o " + q(t / "one") + " -q").status == 0);
  for (const char* f : {"results.csv", "meta.json", "raysense_run.json", "plots/rcs_rcs_dbsm.png"})
    CHECK(fs::exists(t / "one" / f));
  CHECK(contains(read_text(t / "one" / "raysense_run.json"), "complete"));
  for (int i = 0; i < 2; ++i)
    REQUIRE(run_raysense("sweep " + cfg + " --shard " + std::to_string(i) + "/2 -o " +
                         q(t / ("s" + std::to_string(i))) + " -q")
                .status == 0);
  REQUIRE(run_raysense("sweep merge " + q(t / "s0") + " " + q(t / "s1") + " -o " + q(t / "merged") +
                       " -q")
              .status == 0);
  for (const char* f : {"results.csv", "meta.json"})
    CHECK(read_text(t / "merged" / f) == read_text(t / "one" / f));
  // Again into the same folder: refused without --overwrite (exit 2), accepted with it.
  CHECK(run_raysense("sweep " + cfg + " -o " + q(t / "one") + " -q").status == 2);
  CHECK(run_raysense("sweep " + cfg + " -o " + q(t / "one") + " -q --overwrite").status == 0);
}
