// Hand-crafted region features of thesis appendix A (150 GHz object recognition), computed
// as MATLAB regionprops defines them: area, filled area, convex area, solidity, major/minor
// axis length and eccentricity of the ellipse with the same normalised second central moments,
// Euler number (8-connected objects minus 4-connected holes), equivalent diameter, perimeter,
// maximum and mean amplitude over the region.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace raysense::recognition {

struct RegionFeatures {
  double area_px = 0, filled_area_px = 0, convex_area_px = 0, solidity = 0;
  double major_axis_px = 0, minor_axis_px = 0, eccentricity = 0;
  double euler_number = 0, equivalent_diameter_px = 0, perimeter_px = 0;
  double max_amplitude = 0, mean_amplitude = 0;
  static constexpr int kCount = 12;
  static std::array<const char*, kCount> names();
  std::vector<double> values() const;  // in names() order
};

// mask: CV_8U, non-zero = region (may have several components and holes); amplitude: any
// single-channel image of the same size.
RegionFeatures region_features(const cv::Mat& mask, const cv::Mat& amplitude);

// The appendix-A detection step on an object crop: a global threshold (the thesis chose it
// from the background's values), then the region features of what lies above it. Amplitudes are
// grey levels on a 0-255 scale (a 16-bit PNG is read as grey / 257).
struct CropFeatureConfig {
  double threshold_grey = 128;  // region = pixels with grey >= threshold
  int min_component_px = 1;     // drop 8-connected specks smaller than this (1 = keep all)
};
// crop: single-channel CV_32F in grey levels (0-255). An empty region gives all-zero features.
RegionFeatures crop_features(const cv::Mat& crop_grey, const CropFeatureConfig& cfg);

}  // namespace raysense::recognition
