// Plot module: tick selection against hand-computed 1-2-5 sequences, series landing on the pixels
// the axis mapping predicts, PNG read back with cv::imread, and bad input as InputError with
// nothing written.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>

#include <opencv2/imgcodecs.hpp>

#include "sim/core/error.h"
#include "sim/core/plot.h"

using namespace raysense;
using namespace raysense::core;
namespace fs = std::filesystem;

namespace {
fs::path temp_dir(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("raysense_test_plot_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// First series' colour (matplotlib tab10 blue, BGR).
const cv::Vec3b kBlue(180, 119, 31);

bool near_colour(const cv::Vec3b& p, const cv::Vec3b& c, int tol) {
  return std::abs(p[0] - c[0]) <= tol && std::abs(p[1] - c[1]) <= tol &&
         std::abs(p[2] - c[2]) <= tol;
}

// Rows of column `col` whose pixel is within `tol` of colour c.
std::vector<int> rows_with_colour(const cv::Mat& img, int col, const cv::Vec3b& c, int tol) {
  std::vector<int> rows;
  for (int r = 0; r < img.rows; ++r)
    if (near_colour(img.at<cv::Vec3b>(r, col), c, tol)) rows.push_back(r);
  return rows;
}
}  // namespace

TEST_CASE("nice_ticks: linear axes on a 1-2-5 step, hand-computed", "[plot]") {
  // [0, 10], at most 8 intervals: raw step 1.25 -> 2.
  AxisTicks t = nice_ticks(0, 10, false, 8);
  CHECK(t.values == std::vector<double>{0, 2, 4, 6, 8, 10});
  CHECK(t.labels == std::vector<std::string>{"0", "2", "4", "6", "8", "10"});
  CHECK(t.lo == 0);
  CHECK(t.hi == 10);

  // [-3.7, 12.2]: raw 1.99 -> 2; outer ticks -4 and 14 cover the data.
  t = nice_ticks(-3.7, 12.2, false, 8);
  REQUIRE(t.values.size() == 10);
  CHECK(t.lo == -4);
  CHECK(t.hi == 14);
  CHECK(t.labels.front() == "-4");

  // [0.13, 0.87]: raw 0.0925 -> 0.1; labels with one decimal.
  t = nice_ticks(0.13, 0.87, false, 8);
  REQUIRE(t.values.size() == 9);
  CHECK(t.lo == Approx(0.1).epsilon(1e-12));
  CHECK(t.hi == Approx(0.9).epsilon(1e-12));
  CHECK(t.labels[0] == "0.1");
  CHECK(t.labels[8] == "0.9");

  // A single value is widened by 10 %: [4.5, 5.5], raw 0.125 -> 0.2, outer ticks 4.4 and 5.6.
  t = nice_ticks(5, 5, false, 8);
  CHECK(t.lo == Approx(4.4).epsilon(1e-12));
  CHECK(t.hi == Approx(5.6).epsilon(1e-12));
  CHECK(t.labels.front() == "4.4");
}

TEST_CASE("nice_ticks: log axes in decades or 1-2-5 multiples, hand-computed", "[plot]") {
  AxisTicks t = nice_ticks(1, 1000, true, 8);
  CHECK(t.values == std::vector<double>{1, 10, 100, 1000});
  CHECK(t.labels == std::vector<std::string>{"1", "10", "100", "1000"});
  // Twelve decades over at most 8 ticks: every second decade.
  t = nice_ticks(1, 1e12, true, 8);
  REQUIRE(t.values.size() == 7);
  CHECK(t.values[1] == Approx(1e2));
  CHECK(t.hi == Approx(1e12));
  // Under two decades: 1-2-5 multiples from the one just below 3 to the one just above 70.
  t = nice_ticks(3, 70, true, 8);
  REQUIRE(t.values.size() == 6);
  const double expect[] = {2, 5, 10, 20, 50, 100};
  for (int i = 0; i < 6; ++i) CHECK(t.values[i] == Approx(expect[i]).epsilon(1e-12));
  CHECK_THROWS_AS(nice_ticks(0, 10, true), InputError);
  CHECK_THROWS_AS(nice_ticks(NAN, 10, false), InputError);
}

TEST_CASE("line plot: a horizontal line lands on the row its value maps to", "[plot]") {
  const fs::path d = temp_dir("hline");
  PlotSpec spec;
  spec.title = "test";
  spec.x_label = "x (m)";
  spec.y_label = "y (dB)";
  spec.series.push_back({"", {0, 10}, {3, 3}});   // the line under test
  spec.series.push_back({"", {0, 10}, {0, 10}});  // sets the axes to [0, 10] x [0, 10]
  const std::string png = (d / "p.png").string();
  write_line_plot(png, spec);
  const PlotFrame f = line_plot_frame(png, spec);
  REQUIRE(f.y.lo == 0);
  REQUIRE(f.y.hi == 10);
  // y = 3 is 30 % up the data area from its bottom edge.
  CHECK(f.row(3) == Approx(f.top + 0.7 * f.height));
  CHECK(f.col(10) == Approx(f.left + f.width));

  const cv::Mat img = cv::imread(png, cv::IMREAD_COLOR);
  REQUIRE(!img.empty());
  CHECK(img.cols == spec.width_px);
  CHECK(img.rows == spec.height_px);
  // At x = 7 the diagonal is at y = 7, far away: the only blue pixels in that column are the
  // 2 px line at row(3) (anti-aliasing spreads it by at most one row either side).
  const int col = int(std::lround(f.col(7)));
  const std::vector<int> rows = rows_with_colour(img, col, kBlue, 60);
  REQUIRE(!rows.empty());
  for (int r : rows) CHECK(std::abs(r - f.row(3)) <= 1.5);
}

TEST_CASE("line plot: log axis mapping and NaN points skipped", "[plot]") {
  const fs::path d = temp_dir("lognan");
  PlotSpec spec;
  spec.log_y = true;
  spec.series.push_back({"", {0, 5, 10}, {1, NAN, 100}});
  const std::string png = (d / "p.png").string();
  write_line_plot(png, spec);
  const PlotFrame f = line_plot_frame(png, spec);
  CHECK(f.y.lo == Approx(1));
  CHECK(f.y.hi == Approx(100));
  CHECK(f.row(10) == Approx(f.top + 0.5 * f.height));  // one decade of two
  const cv::Mat img = cv::imread(png, cv::IMREAD_COLOR);
  REQUIRE(!img.empty());
  // The NaN breaks the line: nothing blue in the middle column, the end points are drawn.
  CHECK(rows_with_colour(img, int(std::lround(f.col(5))), kBlue, 60).empty());
  CHECK(!rows_with_colour(img, int(std::lround(f.col(0))) + 1, kBlue, 60).empty());
}

TEST_CASE("line plot: a labelled series gets a legend entry in the free corner", "[plot]") {
  const fs::path d = temp_dir("legend");
  PlotSpec spec;
  // Data along the bottom and on the falling diagonal: the top-right corner is the free one.
  spec.series.push_back({"", {0, 10}, {0, 0}});
  spec.series.push_back({"", {0, 10}, {10, 0}});
  auto blue_in_corner = [&](const std::string& png) {
    const PlotFrame f = line_plot_frame(png, spec);
    const cv::Mat img = cv::imread(png, cv::IMREAD_COLOR);
    int n = 0;
    for (int r = f.top; r < f.top + 40; ++r)
      for (int c = f.left + f.width - 150; c < f.left + f.width - 60; ++c)
        n += near_colour(img.at<cv::Vec3b>(r, c), kBlue, 30);
    return n;
  };
  const std::string plain = (d / "plain.png").string(), labelled = (d / "labelled.png").string();
  write_line_plot(plain, spec);
  spec.series[0].label = "floor";
  write_line_plot(labelled, spec);
  CHECK(blue_in_corner(plain) == 0);
  CHECK(blue_in_corner(labelled) > 10);
}

TEST_CASE("polar plot: a constant radial value lands on its ring, 0 deg up, clockwise", "[plot]") {
  const fs::path d = temp_dir("polar");
  PolarPlotSpec spec;
  spec.title = "RCS";
  spec.radial_label = "dBsm";
  spec.r_min = -40;
  spec.r_max = 10;
  PlotSeries s;
  for (int a = 0; a <= 360; ++a) {
    s.x.push_back(a);
    s.y.push_back(-15);  // half way out
  }
  spec.series.push_back(s);
  const std::string png = (d / "p.png").string();
  write_polar_plot(png, spec);
  const PolarFrame f = polar_plot_frame(png, spec);
  CHECK(f.r.lo == -40);
  CHECK(f.r.hi == 10);
  double px, py;
  f.point(90, -15, px, py);  // clockwise from up: 90 deg is to the right of the centre
  CHECK(px == Approx(f.cx + 0.5 * f.radius_px));
  CHECK(py == Approx(f.cy));
  f.point(0, -100, px, py);  // below r_min: at the centre
  CHECK(px == Approx(f.cx));
  CHECK(py == Approx(f.cy));
  const cv::Mat img = cv::imread(png, cv::IMREAD_COLOR);
  REQUIRE(img.rows == 800);
  REQUIRE(img.cols == 800);
  f.point(90, -15, px, py);
  CHECK(near_colour(img.at<cv::Vec3b>(int(std::lround(py)), int(std::lround(px))), kBlue, 60));
  f.point(180, -15, px, py);  // straight down
  CHECK(near_colour(img.at<cv::Vec3b>(int(std::lround(py)), int(std::lround(px))), kBlue, 60));
}

TEST_CASE("plots: bad input is an InputError and writes nothing", "[plot]") {
  const fs::path d = temp_dir("bad");
  const std::string png = (d / "p.png").string();
  auto fails = [&](const PlotSpec& s) {
    CHECK_THROWS_AS(write_line_plot(png, s), InputError);
    CHECK(!fs::exists(png));
  };
  PlotSpec s;
  fails(s);  // no series
  s.series.push_back({"a", {0, 1, 2}, {0, 1}});
  fails(s);  // x and y of different lengths
  s.series[0] = {"a", {0, 1}, {NAN, NAN}};
  fails(s);  // nothing finite
  s.series[0] = {"a", {0, 1}, {-1, 0}};
  s.log_y = true;
  fails(s);  // nothing positive on a log axis
  s.log_y = false;
  s.width_px = 100;
  fails(s);  // too small
  s.width_px = 960;
  CHECK_THROWS_AS(write_line_plot("", s), InputError);

  PolarPlotSpec p;
  CHECK_THROWS_AS(write_polar_plot(png, p), InputError);
  p.series.push_back({"", {0, 90}, {1, 2}});
  p.r_min = 5;
  p.r_max = 1;
  CHECK_THROWS_AS(write_polar_plot(png, p), InputError);
  CHECK(!fs::exists(png));
}

TEST_CASE("line plot: fixed axis ends widen the axes, and with both axes given, no data is valid",
          "[plot]") {
  const fs::path d = temp_dir("fixed");
  PlotSpec spec;
  spec.x_min = spec.y_min = 0.0;
  spec.x_max = spec.y_max = 1.0;
  spec.series.push_back({"", {0.4, 0.6}, {0.5, 0.7}});
  const std::string png = (d / "p.png").string();
  PlotFrame f = line_plot_frame(png, spec);
  CHECK(f.x.lo == 0);
  CHECK(f.x.hi == Approx(1.0));
  CHECK(f.y.hi == Approx(1.0));
  spec.series[0].x.clear();
  spec.series[0].y.clear();
  write_line_plot(png, spec);  // e.g. a precision-recall plot of a run without detections
  CHECK(!cv::imread(png, cv::IMREAD_COLOR).empty());
}
