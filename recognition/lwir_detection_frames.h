// POL-LWIR frames for the learned rotated-box detector (recognition/cnn/centre_detector.h): the
// Stokes images of a `raysense dataset pol_lwir` / `render --sensor ir` folder (layout:
// lwir_stack_io.h) turned into a 1- or 3-channel network input, with the COCO boxes of
// annotations/coco.json in input pixels (= superpixels: the input is the Stokes image itself,
// 320 × 256 for the Catherine MP preset, no resampling). Torch-free, shared by training and
// `detect --model`.
//
// Stacks (the thesis's three, chapter 3) and the normalisation of each channel:
//   I      1 channel:  I standardised per frame (zero mean, unit σ). Day and night scenes differ
//                      in absolute radiance by tens of percent; the detector should see the
//                      contrast, as for the radar frames (detection_frames.h).
//   IQU    3 channels: I as above; Q / (I · s), U / (I · s). Q/I and U/I are the normalised
//                      Stokes parameters (dimensionless, in [-1, 1], independent of the scene's
//                      temperature scale); s = kLwirDolpScale brings the few-percent
//                      polarisation of thermal emission to unit order (Adam moves all weights at
//                      one rate, so a channel 30× smaller than the others would learn 30× slower).
//                      A global constant, not per-frame statistics: a weakly polarised frame must
//                      stay weakly polarised, not get its noise stretched to unit variance.
//   IPphi  3 channels: I as above; P / s (P = √(Q²+U²)/I in [0, 1]); cos 2φ.
//                      φ is an orientation with period π (φ and φ + π are the same polarisation)
//                      stored in (−π/2, π/2]: fed raw it jumps from −π/2 to +π/2 exactly at
//                      vertical polarisation, which is where emission from horizontal surfaces
//                      (the road, car roofs and bonnets) lies, so the most common value would be
//                      split into two extremes by noise. cos 2φ is continuous, in [−1, 1]
//                      (+1 horizontal, −1 vertical), and unchanged by the left-right mirror used
//                      for augmentation (φ → −φ). It drops the sign of sin 2φ (±45° are
//                      confused); that half of the angle is what U/I carries in the IQU stack.
//                      Where P ≈ 0 φ is noise; as in the thesis it is fed unweighted (the P
//                      channel says how far to trust it).
// Frames whose side is not a multiple of 16 px are zero-padded at the bottom / right (zero = the
// frame's mean intensity, no polarisation), so boxes keep their coordinates.
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "recognition/detection_frames.h"
#include "sim/core/stokes.h"

namespace raysense::recognition {

enum class LwirStack { kI, kIQU, kIPphi };

// Scale of the polarisation channels (see above): the order of the degree of linear polarisation
// of road scenes in the LWIR. Smooth dielectrics emit up to DoLP 0.1 at 60° incidence (n = 1.5:
// 0.096, docs/physics_reference.md; rough surfaces less). Over the 48 frames of a synthetic
// `dataset pol_lwir` test set the per-frame 95th percentile of DoLP has median 0.022 (sunny) and
// 0.049 (night), the pixel median 0.006 / 0.013, so 0.02 puts the polarised pixels at unit order.
inline constexpr double kLwirDolpScale = 0.02;

// "I", "IQU" or "IPphi" (InputError at `flag` otherwise).
LwirStack parse_lwir_stack(const std::string& name, const std::string& flag = "--stack");
const char* lwir_stack_name(LwirStack s);
int lwir_stack_channels(LwirStack s);  // 1 or 3
// The stokes/NNNNNN.exr channels a stack is computed from: I | I, Q, U | I, P, phi.
std::vector<std::string> lwir_stack_exr_channels(LwirStack s);

// The network input (CV_32FC1 or CV_32FC3, channel order as the stack's name) of one frame's
// Stokes images; only the members the stack needs are read (the rest may be empty).
cv::Mat lwir_detector_input(const core::StokesImages& stokes, LwirStack stack);

// True when `dir` holds an LWIR stack (a stokes/ folder).
bool is_lwir_sequence_dir(const std::string& dir);
// `dir` itself when it holds stokes/, else its sub-folders that do (sorted; a `raysense
// dataset pol_lwir` output). InputError when there is none.
std::vector<std::string> lwir_sequence_dirs(const std::string& dir);

// Every frame of every LWIR sequence under each of `dirs` (only `frames` when non-empty; a
// listed frame missing is an InputError), in sorted order. Labels: the COCO boxes of the
// sequence's annotations/coco.json, image id = frame number (as the render job and the
// pol_lwir dataset write them), axis-aligned (angle 0) in superpixels. `class_names` as in
// load_radiate_detection_frames (empty: receives the sorted set of labelled classes).
std::vector<DetectionFrame> load_lwir_detection_frames(const std::vector<std::string>& dirs,
                                                       const std::vector<int>& frames,
                                                       LwirStack stack,
                                                       std::vector<std::string>& class_names,
                                                       bool labelled = true);

// The one label-preserving augmentation of a forward-looking camera frame: the left-right
// mirror (the sky stays up, so no vertical flips or transposes). Mirroring the scene maps the
// polarisation angle φ → −φ, so U (and sin 2φ) change sign while I, Q, P and cos 2φ do not: the
// U/I channel of the IQU stack is negated, the other channels only move.
DetectionFrame lwir_mirror_left_right(const DetectionFrame& f, LwirStack stack);

}  // namespace raysense::recognition
