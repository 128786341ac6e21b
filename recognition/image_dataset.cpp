// Image-folder loading, stratified split, SDA crops and flips (all draws counter-based).
#include "recognition/image_dataset.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

#include <opencv2/imgproc.hpp>

#include "sim/core/error.h"
#include "sim/core/image_io.h"
#include "sim/core/rng.h"

namespace raysense::recognition {

namespace fs = std::filesystem;

ImageSample load_image_sample(const std::string& f, int size_px) {
  const cv::Mat raw = core::read_png(f);
  if (raw.channels() != 1)
    throw InputError(f, "", std::to_string(raw.channels()) + " channels", "a greyscale PNG");
  cv::Mat img, sized;
  raw.convertTo(img, CV_32F, raw.depth() == CV_16U ? 1.0 / 65535.0 : 1.0 / 255.0);
  if (size_px <= 0) return {img, 0, f};
  cv::resize(img, sized, cv::Size(size_px, size_px), 0, 0, cv::INTER_AREA);
  return {sized, 0, f};
}

ImageDataset load_image_folder(const std::string& dir, int size_px,
                               const std::vector<std::string>& expected) {
  if (!fs::is_directory(dir))
    throw InputError(dir, "", "not a directory", "a folder with one sub-folder per class");
  ImageDataset ds;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_directory()) ds.class_names.push_back(e.path().filename().string());
  std::sort(ds.class_names.begin(), ds.class_names.end());
  if (ds.class_names.empty())
    throw InputError(dir, "", "no class sub-folders", "DIR/<class>/*.png");
  if (!expected.empty() && expected != ds.class_names) {
    auto join = [](const std::vector<std::string>& v) {
      std::string s;
      for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
      return s;
    };
    throw InputError(dir, "", "classes [" + join(ds.class_names) + "]",
                     "classes [" + join(expected) + "]");
  }
  for (int label = 0; label < int(ds.class_names.size()); ++label) {
    const fs::path cdir = fs::path(dir) / ds.class_names[label];
    std::vector<std::string> files;
    for (const auto& e : fs::directory_iterator(cdir))
      if (e.path().extension() == ".png") files.push_back(e.path().string());
    std::sort(files.begin(), files.end());
    if (files.empty())
      throw InputError(cdir.string(), "", "no .png images", "at least one image per class");
    for (const auto& f : files) {
      ds.samples.push_back(load_image_sample(f, size_px));
      ds.samples.back().label = label;
    }
  }
  return ds;
}

void split_dataset(const ImageDataset& all, double fraction, uint64_t seed, ImageDataset& train,
                   ImageDataset& val) {
  train = {all.class_names, {}};
  val = {all.class_names, {}};
  std::map<int, std::vector<std::size_t>> by_class;
  for (std::size_t i = 0; i < all.samples.size(); ++i) by_class[all.samples[i].label].push_back(i);
  for (auto& [cls, v] : by_class) {
    core::CounterRng rng(seed, {uint64_t(core::Purpose::kTraining), 0x5B11, uint64_t(cls)});
    for (std::size_t i = v.size(); i > 1; --i)
      std::swap(v[i - 1], v[std::size_t(rng.uniform() * i)]);
    std::size_t nval = std::size_t(std::lround(fraction * double(v.size())));
    if (fraction > 0 && v.size() >= 2) nval = std::clamp<std::size_t>(nval, 1, v.size() - 1);
    for (std::size_t i = 0; i < v.size(); ++i)
      (i < nval ? val : train).samples.push_back(all.samples[v[i]]);
  }
}

ImageDataset sda_augment(const ImageDataset& in, const SdaConfig& cfg) {
  ImageDataset out{in.class_names, {}};
  for (std::size_t i = 0; i < in.samples.size(); ++i) {
    const auto& s = in.samples[i];
    if (s.image.rows < cfg.crop_px || s.image.cols < cfg.crop_px)
      throw InputError(s.source, "",
                       std::to_string(s.image.cols) + "x" + std::to_string(s.image.rows),
                       "images of at least " + std::to_string(cfg.crop_px) + " px for SDA crops");
    core::CounterRng rng(cfg.seed, {uint64_t(core::Purpose::kAugment), 0x5DA, uint64_t(i)});
    for (int k = 0; k < cfg.crops; ++k) {
      const int x = int(rng.uniform() * (s.image.cols - cfg.crop_px + 1));
      const int y = int(rng.uniform() * (s.image.rows - cfg.crop_px + 1));
      const cv::Mat crop = s.image(cv::Rect(x, y, cfg.crop_px, cfg.crop_px)).clone();
      out.samples.push_back({crop, s.label, s.source});
      if (cfg.flip) {
        cv::Mat f;
        cv::flip(crop, f, 1);  // left–right
        out.samples.push_back({f, s.label, s.source});
      }
    }
  }
  return out;
}

ImageDataset centre_crop(const ImageDataset& in, int crop_px) {
  ImageDataset out{in.class_names, {}};
  for (const auto& s : in.samples) {
    const int x = (s.image.cols - crop_px) / 2, y = (s.image.rows - crop_px) / 2;
    out.samples.push_back({s.image(cv::Rect(x, y, crop_px, crop_px)).clone(), s.label, s.source});
  }
  return out;
}

}  // namespace raysense::recognition
