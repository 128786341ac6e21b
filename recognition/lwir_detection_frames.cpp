// POL-LWIR frames as detector input (see lwir_detection_frames.h).
#include "recognition/lwir_detection_frames.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>

#include <opencv2/imgproc.hpp>

#include "recognition/coco_io.h"
#include "recognition/detection_io.h"
#include "recognition/lwir_stack_io.h"
#include "sim/core/error.h"

namespace raysense::recognition {

namespace fs = std::filesystem;

LwirStack parse_lwir_stack(const std::string& name, const std::string& flag) {
  if (name == "I") return LwirStack::kI;
  if (name == "IQU") return LwirStack::kIQU;
  if (name == "IPphi") return LwirStack::kIPphi;
  throw InputError("", flag, "'" + name + "'", "I, IQU or IPphi");
}

const char* lwir_stack_name(LwirStack s) {
  switch (s) {
    case LwirStack::kI:
      return "I";
    case LwirStack::kIQU:
      return "IQU";
    case LwirStack::kIPphi:
      return "IPphi";
  }
  return "?";
}

int lwir_stack_channels(LwirStack s) { return s == LwirStack::kI ? 1 : 3; }

std::vector<std::string> lwir_stack_exr_channels(LwirStack s) {
  switch (s) {
    case LwirStack::kI:
      return {"I"};
    case LwirStack::kIQU:
      return {"I", "Q", "U"};
    case LwirStack::kIPphi:
      return {"I", "P", "phi"};
  }
  return {};
}

namespace {

cv::Mat standardised(const cv::Mat& m) {
  cv::Mat f;
  m.convertTo(f, CV_32F);
  cv::Scalar mean, sd;
  cv::meanStdDev(f, mean, sd);
  return (f - mean[0]) / std::max(1e-6, sd[0]);
}

// x / (I · kLwirDolpScale) per pixel; 0 where I <= 0 (no radiance: nothing to normalise by).
cv::Mat over_intensity(const cv::Mat& x, const cv::Mat& I) {
  cv::Mat out(I.size(), CV_32F);
  for (int r = 0; r < I.rows; ++r) {
    const float* xi = x.ptr<float>(r);
    const float* ii = I.ptr<float>(r);
    float* o = out.ptr<float>(r);
    for (int c = 0; c < I.cols; ++c)
      o[c] = ii[c] > 0 ? float(double(xi[c]) / (double(ii[c]) * kLwirDolpScale)) : 0.0f;
  }
  return out;
}

cv::Mat cos_2phi(const cv::Mat& phi) {
  cv::Mat out(phi.size(), CV_32F);
  for (int r = 0; r < phi.rows; ++r) {
    const float* p = phi.ptr<float>(r);
    float* o = out.ptr<float>(r);
    for (int c = 0; c < phi.cols; ++c) o[c] = float(std::cos(2.0 * double(p[c])));
  }
  return out;
}

void require(const cv::Mat& m, const cv::Size& size, const char* name, LwirStack s) {
  if (m.empty() || m.type() != CV_32FC1 || m.size() != size)
    throw InputError("", std::string("stokes.") + name,
                     m.empty() ? "nothing" : std::to_string(m.cols) + "x" + std::to_string(m.rows),
                     std::string("a float image of the size of I (the ") + lwir_stack_name(s) +
                         " stack needs it)");
}

}  // namespace

cv::Mat lwir_detector_input(const core::StokesImages& st, LwirStack stack) {
  if (st.I.empty() || st.I.channels() != 1)
    throw InputError("", "stokes.I", "nothing", "the intensity image");
  const cv::Size size = st.I.size();
  std::vector<cv::Mat> ch{standardised(st.I)};
  cv::Mat I;
  st.I.convertTo(I, CV_32F);
  if (stack == LwirStack::kIQU) {
    require(st.Q, size, "Q", stack);
    require(st.U, size, "U", stack);
    ch.push_back(over_intensity(st.Q, I));
    ch.push_back(over_intensity(st.U, I));
  } else if (stack == LwirStack::kIPphi) {
    require(st.P, size, "P", stack);
    require(st.phi_rad, size, "phi", stack);
    ch.push_back(st.P / kLwirDolpScale);
    ch.push_back(cos_2phi(st.phi_rad));
  }
  cv::Mat merged;
  cv::merge(ch, merged);
  const auto pad = [](int n) { return (16 - n % 16) % 16; };
  if (pad(merged.rows) || pad(merged.cols))
    cv::copyMakeBorder(merged, merged, 0, pad(merged.rows), 0, pad(merged.cols),
                       cv::BORDER_CONSTANT, cv::Scalar::all(0));
  return merged;
}

bool is_lwir_sequence_dir(const std::string& dir) {
  std::error_code ec;
  return fs::is_directory(fs::path(dir) / "stokes", ec);
}

std::vector<std::string> lwir_sequence_dirs(const std::string& dir) {
  if (!fs::is_directory(dir))
    throw InputError(dir, "", "not a directory", "an LWIR stack or `dataset pol_lwir` folder");
  if (is_lwir_sequence_dir(dir)) return {dir};
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_directory() && is_lwir_sequence_dir(e.path().string()))
      out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  if (out.empty())
    throw InputError(dir, "", "no stokes/ in it or its sub-folders",
                     "an LWIR stack folder (render --sensor ir) or a `raysense dataset pol_lwir` "
                     "folder");
  return out;
}

std::vector<DetectionFrame> load_lwir_detection_frames(const std::vector<std::string>& dirs,
                                                       const std::vector<int>& frames,
                                                       LwirStack stack,
                                                       std::vector<std::string>& class_names,
                                                       bool labelled) {
  struct Seq {
    std::string dir;
    std::vector<ScoredBox> boxes;
  };
  std::vector<Seq> seqs;
  std::set<std::string> found;
  for (const auto& d : dirs)
    for (const auto& s : lwir_sequence_dirs(d)) {
      Seq q{s, {}};
      if (labelled) {
        const std::string coco = lwir_coco_path(s);
        if (!fs::exists(coco))
          throw InputError(coco, "", "no such file", "the COCO boxes of a labelled LWIR folder");
        q.boxes = coco_ground_truth(read_coco(coco), {});
        for (const auto& b : q.boxes) found.insert(b.class_name);
      }
      seqs.push_back(std::move(q));
    }
  if (class_names.empty()) class_names.assign(found.begin(), found.end());
  std::map<std::string, int> index;
  for (std::size_t i = 0; i < class_names.size(); ++i) index[class_names[i]] = int(i);
  const std::vector<std::string> names = lwir_stack_exr_channels(stack);
  std::vector<DetectionFrame> out;
  for (const auto& q : seqs) {
    const std::vector<int> have = list_lwir_frames(q.dir);
    const std::vector<int>& list = frames.empty() ? have : frames;
    for (int f : list) {
      if (!std::binary_search(have.begin(), have.end(), f))
        throw InputError(q.dir, "--frames", "frame " + std::to_string(f),
                         "a frame with stokes/NNNNNN.exr");
      const auto ch = read_lwir_stokes_channels(q.dir, f, names);
      core::StokesImages st;
      st.I = ch[0];
      if (stack == LwirStack::kIQU) st.Q = ch[1], st.U = ch[2];
      if (stack == LwirStack::kIPphi) st.P = ch[1], st.phi_rad = ch[2];
      DetectionFrame df;
      df.sequence_dir = q.dir;
      df.frame = f;
      df.image = lwir_detector_input(st, stack);
      for (const auto& b : q.boxes) {
        const auto it = index.find(b.class_name);
        if (b.frame == f && it != index.end()) df.boxes_px.push_back({b.box_px, it->second});
      }
      out.push_back(std::move(df));
    }
  }
  return out;
}

DetectionFrame lwir_mirror_left_right(const DetectionFrame& f, LwirStack stack) {
  DetectionFrame m = dihedral_transform(f, 1);  // bit 0: mirror left-right, boxes with it
  if (stack == LwirStack::kIQU) {
    std::vector<cv::Mat> ch;
    cv::split(m.image, ch);
    ch[2] = -ch[2];  // U/I: φ → −φ
    cv::merge(ch, m.image);
  }
  return m;
}

}  // namespace raysense::recognition
