// Detection JSON and sequence-level detection / ground truth.
#include "recognition/detection_io.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "sim/core/error.h"

namespace raysense::recognition {

void write_detections(const std::string& path, const std::vector<FrameDetections>& frames,
                      const core::Json& extra, bool metric_boxes) {
  core::Json j = extra.is_object() ? extra : core::Json::object();
  j["frames"] = core::Json::array();
  for (const auto& f : frames) {
    core::Json dets = core::Json::array();
    for (const auto& d : f.detections) {
      const RadiateBox r = pixel_box_to_radiate(d.box_px);
      core::Json det{{"class_name", d.class_name},
                     {"score", d.score},
                     {"points", d.points},
                     {"position", {r.x, r.y, r.w, r.h}},
                     {"rotation", r.rotation_deg}};
      if (metric_boxes) {
        det["centre_m"] = {d.box_m.cx, d.box_m.cy};
        det["size_m"] = {d.box_m.width, d.box_m.height};
        det["angle_deg"] = d.box_m.angle_rad * 180.0 / M_PI;
      }
      dets.push_back(std::move(det));
    }
    j["frames"].push_back({{"frame", f.frame}, {"detections", dets}});
  }
  core::write_json_file(path, j);
}

std::vector<ScoredBox> read_detections(const std::string& path, std::vector<int>* frames) {
  const core::Json j = core::load_json_file(path);
  const core::JsonView root(j, path);
  root.require_object();
  std::vector<ScoredBox> out;
  for (const auto& f : root.child("frames").elements()) {
    f.check_keys({"frame", "detections"});
    const int frame = int(f.integer("frame"));
    if (frames) frames->push_back(frame);
    for (const auto& d : f.child("detections").elements()) {
      d.check_keys({"class_name", "score", "points", "position", "rotation", "centre_m", "size_m",
                    "angle_deg"});
      const auto p = d.numbers("position", 4);
      if (!(p[2] > 0 && p[3] > 0))
        d.fail_at("position", "non-positive width/height", "[x, y, w, h], w, h > 0");
      out.push_back({frame,
                     radiate_to_pixel_box({p[0], p[1], p[2], p[3], d.number_or("rotation", 0.0)}),
                     d.number("score"), d.string_or("class_name", "object")});
    }
  }
  return out;
}

std::vector<ScoredBox> radiate_ground_truth(const std::vector<RadiateObject>& objects,
                                            const std::vector<int>& frames) {
  const std::set<int> want(frames.begin(), frames.end());
  std::vector<ScoredBox> out;
  for (const auto& o : objects)
    for (std::size_t k = 0; k < o.boxes.size(); ++k) {
      const int frame = int(k) + 1;  // entry k = frame k + 1
      if (o.boxes[k] && (want.empty() || want.count(frame)))
        out.push_back({frame, radiate_to_pixel_box(*o.boxes[k]), 1.0, o.class_name});
    }
  return out;
}

std::vector<ScoredBox> coco_ground_truth(const CocoDataset& coco, const std::vector<int>& frames) {
  const std::set<int> want(frames.begin(), frames.end());
  std::vector<ScoredBox> out;
  for (const auto& a : coco.annotations) {
    const int frame = int(a.image_id);
    if (!want.empty() && !want.count(frame)) continue;
    const CocoCategory* c = coco.category(a.category_id);  // checked by read_coco
    out.push_back(
        {frame, {a.x + 0.5 * a.w, a.y + 0.5 * a.h, a.w, a.h, 0.0}, 1.0, c ? c->name : "object"});
  }
  return out;
}

std::vector<FrameDetections> detect_sequence(const RadiateSequence& seq, const RadiateGeometry& g,
                                             const DetectorConfig& cfg,
                                             const std::vector<int>& frames) {
  const std::vector<int>& list = frames.empty() ? seq.polar_frames : frames;
  std::vector<FrameDetections> out;
  for (int f : list) {
    if (!std::binary_search(seq.polar_frames.begin(), seq.polar_frames.end(), f))
      throw InputError(seq.dir, "--frames", "frame " + std::to_string(f),
                       "a frame with Navtech_Polar/NNNNNN.png");
    out.push_back({f, detect_polar(read_polar_frame(seq, f, g), g, cfg)});
  }
  return out;
}

}  // namespace raysense::recognition
