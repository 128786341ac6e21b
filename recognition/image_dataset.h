// Image-folder datasets for A-ConvNet (one sub-folder per class, PNG images), a seeded
// stratified train/validation split, and the thesis's standard data augmentation (SDA,
// ch. 4 §Data augmentation: 8 random 88 × 88 crops of each 128 × 128 image, plus the left–right
// flip of every crop).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace raysense::recognition {

struct ImageSample {
  cv::Mat image;  // CV_32F single channel, grey level / 255 (8-bit) or / 65535 (16-bit)
  int label = 0;
  std::string source;  // file path, for error messages and reports
};

struct ImageDataset {
  std::vector<std::string> class_names;  // sorted sub-folder names; label = index
  std::vector<ImageSample> samples;
};

// Loads DIR/<class>/*.png, resized to size_px × size_px (INTER_AREA; size_px <= 0 keeps each
// image's own size). InputError when DIR has
// no class folders, a class folder is empty or an image is unreadable/not single-channel.
// If expected_classes is non-empty the folder names must equal it (class mismatch = InputError).
ImageDataset load_image_folder(const std::string& dir, int size_px,
                               const std::vector<std::string>& expected_classes = {});

// One greyscale PNG as a sample (label 0), resized like load_image_folder; InputError if it is
// unreadable or not single-channel.
ImageSample load_image_sample(const std::string& png_path, int size_px);

// Stratified split: per class, a seeded shuffle, then the first round(fraction·n) go to
// validation (at least one when a class has ≥ 2 images and fraction > 0).
void split_dataset(const ImageDataset& all, double validation_fraction, uint64_t seed,
                   ImageDataset& train, ImageDataset& validation);

struct SdaConfig {
  int crops = 8;     // thesis: "We cropped each sample 8 times"
  int crop_px = 88;  // A-ConvNet input
  bool flip = true;  // "also flipped all the images left to right"
  uint64_t seed = 1;
};
// Every input image (≥ crop_px square) yields crops × (flip ? 2 : 1) samples.
ImageDataset sda_augment(const ImageDataset& in, const SdaConfig& cfg);
// Central crop_px crop (validation/inference on SDA-sized images).
ImageDataset centre_crop(const ImageDataset& in, int crop_px);

}  // namespace raysense::recognition
