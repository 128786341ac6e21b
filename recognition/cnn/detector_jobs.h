// `raysense train detector` and `raysense detect --model` as library jobs: load RADIATE frames
// (recognition/detection_frames.h) or POL-LWIR stacks (recognition/lwir_detection_frames.h), split,
// train the centre-heatmap detector with a checkpoint every epoch, write the model folder; run a
// model folder on a sequence. The CLI only parses.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "recognition/cnn/centre_detector.h"
#include "recognition/detection_io.h"

namespace raysense::recognition::cnn {

struct TrainDetectorOptions {
  std::string sensor = "radar";        // or "lwir"
  std::string stack;                   // lwir: "I", "IQU" or "IPphi" (empty: "I")
  std::vector<std::string> data_dirs;  // RADIATE / LWIR sequences or `dataset` folders
  std::string output_dir;   // model.pt, model.json, curve.csv (+ train.ckpt while training)
  std::vector<int> frames;  // frame numbers of every sequence (empty: all)
  std::vector<std::string> classes;  // classes to learn (empty: all in the labels)
  int downsample = 4;                // radar: 1152 → 288 px at 0.694 m/px (LWIR: not used)
  double validation_fraction = 0.2;  // by sequence when there are >= 5, else by frame
  std::string init_from;             // model folder to fine-tune (its classes and input)
  bool restart = false;              // discard train.ckpt
  DetectorTrainConfig cfg;
};

struct TrainDetectorResult {
  DetectorTrainReport report;
  std::size_t train_frames = 0, validation_frames = 0;
  std::vector<std::string> class_names;
  double wall_seconds = 0;
};

std::string detector_model_path(const std::string& model_dir);       // <dir>/model.pt
std::string detector_checkpoint_path(const std::string& model_dir);  // <dir>/train.ckpt

TrainDetectorResult run_train_detector_job(const TrainDetectorOptions& opt,
                                           const std::function<void(const std::string&)>& log = {});

struct DetectModelResult {
  std::vector<FrameDetections> frames;
  DetectorSpec spec;  // of the model: `metric` boxes for radar only
};

// Detections of every (or the listed) frame of one sequence, in the format of the classical
// detector, class names of the model. A radar model reads a RADIATE sequence's Cartesian frames
// (boxes in Cartesian pixels + metres), an LWIR model an LWIR stack folder (superpixels, the
// model's stack); a folder of the other sensor, or without the Stokes channels the stack needs,
// is an InputError.
DetectModelResult run_detect_model_job(const std::string& model_dir,
                                       const std::string& sequence_dir,
                                       const std::vector<int>& frames, double min_score,
                                       double nms_iou, int threads);

}  // namespace raysense::recognition::cnn
