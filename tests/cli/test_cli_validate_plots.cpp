// End-to-end tests of `raysense validate` (the physics report), `rcs --plot` and `atten --plot`.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "test_cli_common.h"

using namespace clitest;

TEST_CASE("validate --quick passes and writes report.md, report.json and readable plots",
          "[cli][validate]") {
  TempDir dir("validate");
  const fs::path out = dir / "report";
  const RunResult r = run_raysense("-q validate --quick -o " + sh_quote(out.string()));
  INFO(r.out << r.err);
  REQUIRE(r.status == 0);
  REQUIRE(fs::exists(out / "report.md"));
  REQUIRE(fs::exists(out / "report.json"));
  const auto doc = nlohmann::json::parse(read_text(out / "report.json"));
  CHECK(doc.at("pass") == true);
  CHECK(doc.at("effort") == "quick");
  // Every check of the report ran and each names its plots, which read back as images.
  CHECK(doc.at("checks").size() == 16);
  int plots = 0;
  for (const auto& c : doc.at("checks")) {
    CHECK(!c.at("rows").empty());
    for (const auto& p : c.at("plots")) {
      const cv::Mat img = cv::imread((out / p.get<std::string>()).string(), cv::IMREAD_COLOR);
      CHECK(!img.empty());
      ++plots;
    }
  }
  CHECK(plots >= 15);
  const std::string md = read_text(out / "report.md");
  CHECK(contains(md, "All checks pass"));
  CHECK(contains(md, "](plots/rcs_plate.png)"));
  CHECK(contains(r.out, "rcs_plate"));  // the console table
  CHECK(contains(r.out, "PASS"));
  CHECK(read_text(out / "raysense_run.json").find("\"complete\"") != std::string::npos);
  CHECK(tmp_files_under(dir.path()).empty());
}

TEST_CASE("validate refuses an earlier report without --overwrite and an unknown check id",
          "[cli][validate][errors]") {
  TempDir dir("validate_again");
  const fs::path out = dir / "r";
  REQUIRE(run_raysense("-q validate --quick --only planck -o " + sh_quote(out.string())).status ==
          0);
  const RunResult again =
      run_raysense("-q validate --quick --only planck -o " + sh_quote(out.string()));
  CHECK(again.status == 2);
  CHECK(contains(again.err, "-o"));
  CHECK(run_raysense("-q validate --quick --only planck --overwrite -o " + sh_quote(out.string()))
            .status == 0);
  const fs::path fresh = dir / "fresh";
  const RunResult bad =
      run_raysense("-q validate --only no_such_check -o " + sh_quote(fresh.string()));
  CHECK(bad.status == 2);
  CHECK(contains(bad.err, "--only"));
  CHECK(contains(bad.err, "no_such_check"));
  CHECK_FALSE(fs::exists(fresh));  // nothing written
}

TEST_CASE("rcs --plot writes a polar PNG, and a bad plot path exits 2 before any output",
          "[cli][rcs][plot]") {
  TempDir dir("rcs_plot");
  const fs::path csv = dir / "rcs.csv", png = dir / "rcs.png";
  const RunResult r =
      run_raysense("-q rcs builtin:trihedral_square --freq-ghz 79 --az-deg -30:30:10 -o " +
                   sh_quote(csv.string()) + " --plot " + sh_quote(png.string()));
  INFO(r.err);
  REQUIRE(r.status == 0);
  const cv::Mat img = cv::imread(png.string(), cv::IMREAD_COLOR);
  REQUIRE(!img.empty());
  CHECK(img.cols == 800);
  CHECK(img.rows == 800);
  const fs::path csv2 = dir / "rcs2.csv";
  const RunResult bad =
      run_raysense("-q rcs builtin:trihedral_square --freq-ghz 79 -o " + sh_quote(csv2.string()) +
                   " --plot " + sh_quote((dir / "missing" / "x.png").string()));
  CHECK(bad.status == 2);
  CHECK(contains(bad.err, "--plot"));
  CHECK_FALSE(fs::exists(csv2));
}

TEST_CASE("atten --plot writes attenuation vs frequency, and a bad plot path exits 2",
          "[cli][atten][plot]") {
  TempDir dir("atten_plot");
  const fs::path png = dir / "atten.png";
  const RunResult r =
      run_raysense("atten --freq-ghz 79 --weather rain:25 --plot " + sh_quote(png.string()));
  INFO(r.err);
  REQUIRE(r.status == 0);
  const cv::Mat img = cv::imread(png.string(), cv::IMREAD_COLOR);
  REQUIRE(!img.empty());
  CHECK(img.cols == 960);
  const RunResult bad =
      run_raysense("atten --freq-ghz 79 --plot " + sh_quote((dir / "missing" / "a.png").string()));
  CHECK(bad.status == 2);
  CHECK(contains(bad.err, "--plot"));
  CHECK(files_under(dir.path()).size() == 1);  // only the first plot
}
