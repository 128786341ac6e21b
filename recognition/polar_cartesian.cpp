// The polar → Cartesian remap (polar_cartesian.h).
#include "recognition/polar_cartesian.h"

#include <cmath>

#include <opencv2/imgproc.hpp>

#include "sim/core/parallel.h"

namespace raysense::recognition {

Point2 metres_to_pixel(Point2 p, const CartesianGrid& c) {
  return {c.centre_px() - p.y / c.cell_m, c.centre_px() - p.x / c.cell_m};
}
Point2 pixel_to_metres(Point2 uv, const CartesianGrid& c) {
  return {(c.centre_px() - uv.y) * c.cell_m, (c.centre_px() - uv.x) * c.cell_m};
}

cv::Mat polar_to_cartesian(const cv::Mat& polar, const PolarGrid& p, const CartesianGrid& c) {
  const int cols = polar.cols;
  // A full scan gets column 0 appended after the last so interpolation wraps through 360°.
  cv::Mat src;
  if (p.full_rotation)
    cv::hconcat(polar, polar.col(0), src);
  else
    src = polar;
  const int n = c.size_px;
  cv::Mat map_x(n, n, CV_32F), map_y(n, n, CV_32F);
  // Rows in parallel (each pixel's value depends only on its own coordinates): a 300 GHz frame's
  // Cartesian image is 4096 x 4096 pixels, an atan2 and a hypot each.
  core::parallel_for_chunks(std::size_t(n), 64, [&](std::size_t v0, std::size_t v1) {
    for (int v = int(v0); v < int(v1); ++v) {
      for (int u = 0; u < n; ++u) {
        const Point2 m = pixel_to_metres({double(u), double(v)}, c);
        const double az_deg = std::atan2(-m.y, m.x) * (180.0 / CV_PI);  // clockwise from +x
        double col;
        if (p.full_rotation) {
          double d = std::fmod(az_deg - p.first_azimuth_deg, 360.0);
          if (d < 0.0) d += 360.0;
          col = d / p.azimuth_step_deg;
        } else {
          // Signed offset from column 0 on the branch nearest the sector's middle.
          const double span = (cols - 1) * p.azimuth_step_deg;
          double d = az_deg - p.first_azimuth_deg;
          d -= 360.0 * std::round((d - 0.5 * span) / 360.0);
          col = p.azimuth_step_deg != 0.0 ? d / p.azimuth_step_deg : 0.0;
          if (col < -0.5 || col > cols - 0.5) col = -10.0;  // outside the sector -> border (0)
        }
        map_x.at<float>(v, u) = float(col);
        map_y.at<float>(v, u) = float(std::hypot(m.x, m.y) / p.range_bin_m);
      }
    }
  });
  cv::Mat out;
  cv::remap(src, out, map_x, map_y, cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(0));
  return out;
}

}  // namespace raysense::recognition
