// Region features (MATLAB regionprops definitions; thesis appendix A.3).
#include "recognition/features.h"

#include <cmath>
#include <vector>

#include <opencv2/imgproc.hpp>

namespace raysense::recognition {

std::array<const char*, RegionFeatures::kCount> RegionFeatures::names() {
  return {"area",           "filled_area", "convex_area",   "solidity",
          "major_axis",     "minor_axis",  "eccentricity",  "euler_number",
          "equiv_diameter", "perimeter",   "max_amplitude", "mean_amplitude"};
}

std::vector<double> RegionFeatures::values() const {
  return {area_px,      filled_area_px, convex_area_px,
          solidity,     major_axis_px,  minor_axis_px,
          eccentricity, euler_number,   equivalent_diameter_px,
          perimeter_px, max_amplitude,  mean_amplitude};
}

RegionFeatures region_features(const cv::Mat& mask_in, const cv::Mat& amplitude) {
  CV_Assert(mask_in.type() == CV_8U && amplitude.size() == mask_in.size() &&
            amplitude.channels() == 1);
  RegionFeatures f;
  cv::Mat mask = mask_in != 0;
  std::vector<cv::Point> pts;
  cv::findNonZero(mask, pts);
  if (pts.empty()) return f;
  const double n = double(pts.size());
  f.area_px = n;
  // Holes: background components (4-connected, MATLAB's complement connectivity) that do not
  // touch the border. Pad by one pixel so the outside is a single component.
  cv::Mat padded;
  cv::copyMakeBorder(mask, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, 0);
  cv::Mat bg = padded == 0, bg_labels;
  const int bg_count = cv::connectedComponents(bg, bg_labels, 4);
  const int holes = bg_count - 2;  // minus label 0 (foreground) and the outside
  cv::Mat fg_labels;
  const int objects = cv::connectedComponents(padded, fg_labels, 8) - 1;
  f.euler_number = objects - holes;
  const double hole_px =
      double(cv::countNonZero(bg)) - double(cv::countNonZero(bg_labels == bg_labels.at<int>(0, 0)));
  f.filled_area_px = n + hole_px;
  // Convex area: pixels inside the convex hull of the region's pixel centres.
  std::vector<cv::Point> hull;
  cv::convexHull(pts, hull);
  cv::Mat hull_img(mask.size(), CV_8U, cv::Scalar(0));
  cv::fillConvexPoly(hull_img, hull, cv::Scalar(255));
  f.convex_area_px = std::max(double(cv::countNonZero(hull_img | mask)), n);
  f.solidity = n / f.convex_area_px;
  // Second central moments with the 1/12 of a unit pixel added (regionprops).
  double mx = 0, my = 0;
  for (const auto& p : pts) mx += p.x, my += p.y;
  mx /= n, my /= n;
  double uxx = 0, uyy = 0, uxy = 0;
  for (const auto& p : pts) {
    const double dx = p.x - mx, dy = p.y - my;
    uxx += dx * dx, uyy += dy * dy, uxy += dx * dy;
  }
  uxx = uxx / n + 1.0 / 12.0, uyy = uyy / n + 1.0 / 12.0, uxy /= n;
  const double common = std::sqrt((uxx - uyy) * (uxx - uyy) + 4 * uxy * uxy);
  f.major_axis_px = 2 * std::sqrt(2.0) * std::sqrt(uxx + uyy + common);
  f.minor_axis_px = 2 * std::sqrt(2.0) * std::sqrt(std::max(0.0, uxx + uyy - common));
  const double a = 0.5 * f.major_axis_px, b = 0.5 * f.minor_axis_px;
  f.eccentricity = a > 0 ? 2 * std::sqrt(std::max(0.0, a * a - b * b)) / f.major_axis_px : 0;
  f.equivalent_diameter_px = std::sqrt(4 * n / CV_PI);
  // Perimeter: length of the outer and hole boundaries through pixel centres (chain code);
  // close to, not identical with, MATLAB's corner-weighted count.
  std::vector<std::vector<cv::Point>> contours;
  cv::Mat tmp = mask.clone();
  cv::findContours(tmp, contours, cv::RETR_LIST, cv::CHAIN_APPROX_NONE);
  for (const auto& c : contours) f.perimeter_px += cv::arcLength(c, true);
  cv::Mat amp;
  amplitude.convertTo(amp, CV_64F);
  double mn, mxv;
  cv::minMaxLoc(amp, &mn, &mxv, nullptr, nullptr, mask);
  f.max_amplitude = mxv;
  f.mean_amplitude = cv::mean(amp, mask)[0];
  return f;
}

RegionFeatures crop_features(const cv::Mat& crop, const CropFeatureConfig& cfg) {
  CV_Assert(crop.type() == CV_32F);
  cv::Mat mask = crop >= cfg.threshold_grey;
  if (cfg.min_component_px > 1) {
    cv::Mat labels, stats, centroids;
    const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8);
    for (int k = 1; k < n; ++k)
      if (stats.at<int>(k, cv::CC_STAT_AREA) < cfg.min_component_px) mask.setTo(0, labels == k);
  }
  return region_features(mask, crop);
}

}  // namespace raysense::recognition
