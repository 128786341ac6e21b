// SVM model file: write and strict read.
#include "recognition/svm_model.h"

#include <set>

#include "sim/core/error.h"

namespace raysense::recognition {

void save_svm_model(const std::string& path, const SvmModel& m) {
  core::Json names = core::Json::array();
  for (const char* n : RegionFeatures::names()) names.push_back(n);
  core::write_json_file(path, {{"format", kSvmModelFormat},
                               {"version", kSvmModelVersion},
                               {"classes", m.class_names},
                               {"features",
                                {{"names", names},
                                 {"threshold_grey", m.features.threshold_grey},
                                 {"min_component_px", m.features.min_component_px},
                                 {"crop_px", {m.crop_width_px, m.crop_height_px}}}},
                               {"svm", m.classifier.to_json()},
                               {"training", m.training}});
}

SvmModel load_svm_model(const std::string& path) {
  const core::Json doc = core::load_json_file(path);
  const core::JsonView v(doc, path);
  v.require_object();
  v.check_keys({"format", "version", "classes", "features", "svm", "training"});
  if (v.string("format") != kSvmModelFormat)
    v.fail_at("format", "\"" + v.string("format") + "\"",
              std::string("\"") + kSvmModelFormat + "\" (a `raysense train svm` model)");
  if (v.integer("version") != kSvmModelVersion)
    v.fail_at("version", std::to_string(v.integer("version")), std::to_string(kSvmModelVersion));
  SvmModel m;
  std::set<std::string> seen;
  for (const auto& c : v.child("classes").elements()) {
    m.class_names.push_back(c.as_string());
    if (m.class_names.back().empty() || !seen.insert(m.class_names.back()).second)
      c.fail("\"" + m.class_names.back() + "\"", "a unique, non-empty class name");
  }
  if (m.class_names.size() < 2)
    v.fail_at("classes", std::to_string(m.class_names.size()) + " class(es)", "at least 2");
  const core::JsonView f = v.child("features");
  f.check_keys({"names", "threshold_grey", "min_component_px", "crop_px"});
  const auto names = f.child("names").elements();
  const auto expected = RegionFeatures::names();
  std::string list;
  for (const char* n : expected) list += (list.empty() ? "" : ", ") + std::string(n);
  if (names.size() != expected.size())
    f.fail_at("names", std::to_string(names.size()) + " names", "the 12 features " + list);
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i].as_string() != expected[i])
      names[i].fail("\"" + names[i].as_string() + "\"", std::string("\"") + expected[i] + "\"");
  m.features.threshold_grey = f.number_in("threshold_grey", 0.0, 255.0);
  m.features.min_component_px = f.child("min_component_px").as_int(1, 1 << 30);
  const auto crop = f.child("crop_px").elements();
  if (crop.size() != 2) f.fail_at("crop_px", std::to_string(crop.size()) + " values", "[w, h]");
  m.crop_width_px = crop[0].as_int(1, 1 << 16);
  m.crop_height_px = crop[1].as_int(1, 1 << 16);
  m.classifier = SvmClassifier::from_json(v.child("svm"));
  if (m.classifier.feature_count() != RegionFeatures::kCount)
    v.child("svm").child("scaling").fail_at(
        "offset", std::to_string(m.classifier.feature_count()) + " values",
        std::to_string(RegionFeatures::kCount) + " (one per feature)");
  if (m.classifier.class_count() != int(m.class_names.size()))
    v.child("svm").fail_at("classes", std::to_string(m.classifier.class_count()),
                           std::to_string(m.class_names.size()) + " (the length of /classes)");
  m.training = v.child("training").raw();
  return m;
}

}  // namespace raysense::recognition
