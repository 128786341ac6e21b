// Polarimetric LWIR frame stacks as raysense writes them (sensors/lwir/README.md "Job outputs"):
// raw/NNNNNN.png (16-bit mosaic), i0|i45|i90|i135/NNNNNN.png (16-bit counts) and .exr (radiance,
// channel Y), stokes/NNNNNN.exr (I, Q, U, P, phi), preview/pol_ and I_NNNNNN.png, and the boxes
// in annotations/coco.json (coco_io.h). The one writer and reader of the layout.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "sim/core/stokes.h"

namespace raysense::recognition {

inline constexpr const char* kPolariserDirs[4] = {"i0", "i45", "i90", "i135"};

struct LwirStackFrame {
  cv::Mat raw_counts;               // CV_16U mosaic of ADC counts
  std::array<cv::Mat, 4> counts;    // CV_16U per polariser 0, 45, 90, 135°, superpixels
  std::array<cv::Mat, 4> radiance;  // CV_32F, W m⁻² sr⁻¹, same order
  core::StokesImages stokes;        // CV_32F I, Q, U (W m⁻² sr⁻¹), P (1), phi_rad (rad)
  cv::Mat preview_pol, preview_I;   // 8-bit previews; written when not empty, not read back
};

// Every file of frame `frame` (1-based), each atomically; creates the folders.
void write_lwir_frame(const std::string& dir, int frame, const LwirStackFrame& f);
// InputError naming the file if one is missing, unreadable, of the wrong type or size.
LwirStackFrame read_lwir_frame(const std::string& dir, int frame);
// Only the named channels of stokes/NNNNNN.exr ("I", "Q", "U", "P", "phi"), each CV_32F of one
// size: what a consumer of the Stokes images alone (the learned detector) needs, so a folder
// without the raw and polariser files still reads. InputError naming the file and channel.
std::vector<cv::Mat> read_lwir_stokes_channels(const std::string& dir, int frame,
                                               const std::vector<std::string>& channels);
// Frame numbers with a stokes/NNNNNN.exr, ascending.
std::vector<int> list_lwir_frames(const std::string& dir);
std::string lwir_coco_path(const std::string& dir);  // <dir>/annotations/coco.json
// Entries of the folder the writer creates (for the render job's overwrite handling).
std::vector<std::string> lwir_layout_entries();

}  // namespace raysense::recognition
