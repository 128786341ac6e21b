// LWIR frame stacks (lwir_stack_io.h).
#include "recognition/lwir_stack_io.h"

#include <algorithm>
#include <filesystem>

#include "recognition/frame_files.h"
#include "sim/core/atomic_file.h"
#include "sim/core/error.h"
#include "sim/core/image_io.h"

namespace raysense::recognition {

namespace fs = std::filesystem;

namespace {
std::string path_of(const std::string& dir, const std::string& sub, const std::string& prefix,
                    int frame, const char* ext) {
  return frame_file((fs::path(dir) / sub).string(), frame, ext, prefix);
}

cv::Mat read_png_as(const std::string& path, int type, cv::Size size) {
  const cv::Mat m = core::read_png(path);
  if (m.type() != type || (size.area() > 0 && m.size() != size))
    throw InputError(
        path, "",
        std::to_string(m.cols) + "x" + std::to_string(m.rows) + " of OpenCV type " +
            std::to_string(m.type()),
        "a 16-bit greyscale PNG" + (size.area() > 0 ? " of " + std::to_string(size.width) + "x" +
                                                          std::to_string(size.height)
                                                    : std::string()));
  return m;
}

// The named channels of an EXR, each CV_32F of `size` (any size if empty).
std::vector<cv::Mat> read_exr_channels(const std::string& path,
                                       const std::vector<std::string>& names, cv::Size size) {
  const auto channels = core::read_exr(path);
  std::vector<cv::Mat> out;
  for (const auto& n : names) {
    auto it = std::find_if(channels.begin(), channels.end(),
                           [&](const core::ExrChannel& c) { return c.name == n; });
    if (it == channels.end())
      throw InputError(path, "channel " + n, "no such channel", "an EXR with channel " + n);
    if (size.area() > 0 && it->data.size() != size)
      throw InputError(path, "channel " + n,
                       std::to_string(it->data.cols) + "x" + std::to_string(it->data.rows),
                       std::to_string(size.width) + "x" + std::to_string(size.height));
    out.push_back(it->data);
  }
  return out;
}
}  // namespace

void write_lwir_frame(const std::string& dir, int frame, const LwirStackFrame& f) {
  for (const char* d : {"raw", "i0", "i45", "i90", "i135", "stokes", "preview"})
    core::make_directories((fs::path(dir) / d).string());
  core::write_png(path_of(dir, "raw", "", frame, "png"), f.raw_counts);
  for (int a = 0; a < 4; ++a) {
    core::write_png(path_of(dir, kPolariserDirs[a], "", frame, "png"), f.counts[a]);
    core::write_exr(path_of(dir, kPolariserDirs[a], "", frame, "exr"), {{"Y", f.radiance[a]}},
                    {{"raysense.axes", "rows, columns: superpixels, row 0 = image top"},
                     {"raysense.units", "Y: calibrated radiance, W m^-2 sr^-1"}});
  }
  const core::StokesImages& s = f.stokes;
  // "Y" repeats I so OpenCV's imread (Y/R/G/B/A only) reads the intensity too.
  core::write_exr(path_of(dir, "stokes", "", frame, "exr"),
                  {{"I", s.I}, {"Q", s.Q}, {"U", s.U}, {"P", s.P}, {"phi", s.phi_rad}, {"Y", s.I}},
                  {{"raysense.axes", "rows, columns: superpixels, row 0 = image top"},
                   {"raysense.units",
                    "I, Q, U, Y (= I): W m^-2 sr^-1; P: 1; phi: rad, "
                    "0 = image horizontal, in (-pi/2, pi/2]"}});
  if (!f.preview_pol.empty())
    core::write_png(path_of(dir, "preview", "pol_", frame, "png"), f.preview_pol);
  if (!f.preview_I.empty())
    core::write_png(path_of(dir, "preview", "I_", frame, "png"), f.preview_I);
}

LwirStackFrame read_lwir_frame(const std::string& dir, int frame) {
  LwirStackFrame f;
  f.raw_counts = read_png_as(path_of(dir, "raw", "", frame, "png"), CV_16UC1, {});
  const cv::Size superpixels(f.raw_counts.cols / 2, f.raw_counts.rows / 2);
  for (int a = 0; a < 4; ++a) {
    f.counts[a] =
        read_png_as(path_of(dir, kPolariserDirs[a], "", frame, "png"), CV_16UC1, superpixels);
    f.radiance[a] =
        read_exr_channels(path_of(dir, kPolariserDirs[a], "", frame, "exr"), {"Y"}, superpixels)[0];
  }
  const auto s = read_exr_channels(path_of(dir, "stokes", "", frame, "exr"),
                                   {"I", "Q", "U", "P", "phi"}, superpixels);
  f.stokes = {s[0], s[1], s[2], s[3], s[4]};
  return f;
}

std::vector<cv::Mat> read_lwir_stokes_channels(const std::string& dir, int frame,
                                               const std::vector<std::string>& channels) {
  // One EXR holds channels of one size (core::read_exr), so no size check is needed here.
  return read_exr_channels(path_of(dir, "stokes", "", frame, "exr"), channels, {});
}

std::vector<int> list_lwir_frames(const std::string& dir) {
  return frame_numbers((fs::path(dir) / "stokes").string(), "exr");
}

std::string lwir_coco_path(const std::string& dir) {
  return (fs::path(dir) / "annotations" / "coco.json").string();
}

std::vector<std::string> lwir_layout_entries() {
  return {"raw", "i0", "i45", "i90", "i135", "stokes", "preview", "annotations"};
}

}  // namespace raysense::recognition
