// The realism rows of the validation report (validation/check_realism.h) judge a sequence against
// real Navtech frames: real frames judged against themselves must pass every row (the check does
// not reject real captures), and the same frames brightened by 30 grey (one output-stage offset
// error of ~10 dB at 3.16 grey/dB) must fail the background-median row and the rows it moves.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <filesystem>
#include <string>

#include "sim/core/error.h"
#include "sim/core/image_io.h"
#include "validation/check_realism.h"

using namespace raysense;
using raysense::InputError;
namespace fs = std::filesystem;

namespace {
const validation::CheckRow& row(const validation::CheckReport& r, const std::string& prefix) {
  for (const auto& x : r.rows)
    if (x.name.rfind(prefix, 0) == 0) return x;
  FAIL("no row " << prefix);
  throw;  // unreachable
}
}  // namespace

TEST_CASE("realism rows: real frames pass against themselves, a 30-grey offset fails",
          "[validation][realism]") {
  const std::string real = std::string(RAYSENSE_SOURCE_DIR) + "/validation/data/radiate_fog_6_0";
  // Frames 1-9 as the simulated sequence and as the real spread: every mean lies in [min, max].
  const validation::CheckReport self = validation::check_realism(real, real, {1, 9}, std::nullopt);
  for (const auto& r : self.rows) {
    INFO(r.name << ": " << r.value << " vs " << r.reference << " " << r.unit);
    CHECK(r.pass);
  }
  CHECK(self.pass());
  CHECK(self.rows.size() == 10);
  REQUIRE(self.plots.size() == 1);
  CHECK(self.plots[0].line.series.size() == 2);

  // The same frames, 30 grey brighter where not clipped: a copy of the folder's polar frames.
  const fs::path dir =
      fs::temp_directory_path() / ("raysense_check_realism_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::copy(real, dir, fs::copy_options::recursive);
  for (const auto& e : fs::directory_iterator(dir / "Navtech_Polar")) {
    if (e.path().extension() != ".png") continue;
    cv::Mat img = core::read_png(e.path().string());
    img += cv::Scalar(30);  // saturates at 255
    core::write_png(e.path().string(), img);
  }
  const validation::CheckReport bright =
      validation::check_realism(real, dir.string(), {6, 9}, std::nullopt);
  fs::remove_all(dir);
  CHECK_FALSE(bright.pass());
  CHECK_FALSE(row(bright, "background median").pass);
  CHECK(row(bright, "background median").value ==
        Approx(row(self, "background median").value + 30).margin(1.0));
  CHECK_FALSE(row(bright, "background zeros").pass);  // no zeros left
  // The compared frames may not be the output-stage fit's calibration frames.
  CHECK_THROWS_AS(validation::check_realism(real, real, {4, 9}), InputError);
}
