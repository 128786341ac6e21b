// Detection files (the output of `raysense detect`, input of `raysense eval`) and the glue
// between RADIATE sequences, the detector and the metrics: running a sequence, turning
// annotations into ground-truth boxes for the frames evaluated.
#pragma once

#include <string>
#include <vector>

#include "recognition/coco_io.h"
#include "recognition/detector.h"
#include "recognition/metrics.h"
#include "recognition/radiate_io.h"
#include "sim/core/json_io.h"

namespace raysense::recognition {

struct FrameDetections {
  int frame = 0;
  std::vector<Detection> detections;
};

// {"frames": [{"frame": n, "detections": [{"class_name", "score", "points", "position":
// [x, y, w, h], "rotation" (RADIATE pixel convention), "centre_m", "size_m", "angle_deg"}]}],
// plus `extra` members (config, meta) at the top level. `metric_boxes` = false leaves out the
// metric members (centre_m, size_m, angle_deg): image-only detections (POL-LWIR, superpixels).
void write_detections(const std::string& path, const std::vector<FrameDetections>& frames,
                      const core::Json& extra, bool metric_boxes = true);
// Strict reader; boxes in Cartesian pixels. `frames` receives every frame listed (even with no
// detections) so evaluation counts only those frames' ground truth.
std::vector<ScoredBox> read_detections(const std::string& path, std::vector<int>* frames);

// Ground-truth boxes (Cartesian pixels) of the listed frames; all frames if `frames` is empty.
std::vector<ScoredBox> radiate_ground_truth(const std::vector<RadiateObject>& objects,
                                            const std::vector<int>& frames);

// Ground-truth boxes of a COCO file (an LWIR folder's annotations/coco.json): frame = image id
// (as the LWIR render job and `dataset pol_lwir` number them), the axis-aligned bbox as a
// RotatedBox at angle 0, class = category name; only the listed frames (all if empty).
std::vector<ScoredBox> coco_ground_truth(const CocoDataset& coco, const std::vector<int>& frames);

// Runs detect_polar on the listed polar frames (all if empty).
std::vector<FrameDetections> detect_sequence(const RadiateSequence& seq, const RadiateGeometry& g,
                                             const DetectorConfig& cfg,
                                             const std::vector<int>& frames);

}  // namespace raysense::recognition
