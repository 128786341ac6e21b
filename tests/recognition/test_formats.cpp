// Third-party formats as real files carry them, and what raysense writes read back: RADIATE
// ([] frames, extra keys, the sequence writer's folder), COCO (every pycocotools field), LWIR
// frame stacks.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <set>

#include <nlohmann/json.hpp>

#include "recognition/coco_io.h"
#include "recognition/detection_io.h"
#include "recognition/lwir_stack_io.h"
#include "recognition/radiate_io.h"
#include "recognition/unused_keys.h"
#include "sim/core/error.h"
#include "sim/core/image_io.h"

using namespace raysense::recognition;
using raysense::InputError;
namespace fs = std::filesystem;

namespace {
const std::string kSeq = std::string(RAYSENSE_SOURCE_DIR) + "/validation/data/radiate_fog_6_0";

std::string fresh_dir(const std::string& name) {
  const std::string d = std::string(RAYSENSE_BINARY_DIR) + "/test_out/formats/" + name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}
std::string write_text(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
  return path;
}
std::string read_text(const std::string& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}
// What f prints on stderr (fd 2 redirected to a file while it runs).
std::string captured_stderr(const std::function<void()>& f) {
  // Per process: CTest runs the cases that capture stderr at the same time.
  const std::string path = fresh_dir("stderr_" + std::to_string(::getpid())) + "/err.txt";
  std::fflush(stderr);
  const int saved = ::dup(2);
  std::FILE* file = std::fopen(path.c_str(), "w");
  ::dup2(::fileno(file), 2);
  f();
  std::fflush(stderr);
  ::dup2(saved, 2);
  ::close(saved);
  std::fclose(file);
  return read_text(path);
}
std::string error_location(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.location();
  }
  return "<no InputError>";
}
}  // namespace

TEST_CASE("RADIATE reader: [] / {} / null frames and extra keys, one warning per file",
          "[radiate][formats]") {
  const std::string d = fresh_dir("radiate_tolerant");
  const std::string p = write_text(d + "/ann.json", R"([
    {"id": 1, "class_name": "car", "name": "car_1",
     "bboxes": [[], {"position": [1, 2, 3, 4], "rotation": 10, "occluded": false}, {}, null]},
    {"id": 2, "class_name": "bus", "bboxes": [], "name": "bus_1"}])");
  std::vector<RadiateObject> objs;
  const std::string err = captured_stderr([&] { objs = read_radiate_annotations(p); });
  REQUIRE(objs.size() == 2);
  REQUIRE(objs[0].boxes.size() == 4);
  CHECK_FALSE(objs[0].boxes[0].has_value());
  CHECK(objs[0].boxes[1]->w == 3);
  CHECK_FALSE(objs[0].boxes[2].has_value());
  CHECK_FALSE(objs[0].boxes[3].has_value());
  // One line naming each unused key once (with its first pointer), not one per occurrence.
  CHECK(err.find("warning: " + p) == 0);
  CHECK(err.find("\"name\" (first at /0/name)") != std::string::npos);
  CHECK(err.find("\"occluded\" (first at /0/bboxes/1/occluded)") != std::string::npos);
  CHECK(std::count(err.begin(), err.end(), '\n') == 1);
  CHECK(err.find("/1/name") == std::string::npos);
  // Reading the same file again does not repeat the warning.
  CHECK(captured_stderr([&] { read_radiate_annotations(p); }).empty());
  // Real schema faults stay errors.
  CHECK(error_location([&] {
          read_radiate_annotations(write_text(d + "/bad.json", R"([{"id": "one",
            "class_name": "car", "bboxes": []}])"));
        }) == "/0/id");
  CHECK(error_location([&] {
          read_radiate_annotations(write_text(d + "/bad2.json", R"([{"id": 1,
            "class_name": "car", "bboxes": [{"position": [1, 2, 3, 4]}]}])"));
        }) == "/0/bboxes/0/rotation");
}

TEST_CASE("real RADIATE annotations with [] frames, as the dataset ships them, evaluate",
          "[radiate][formats]") {
  // The bundled file marks no frame as empty; the released dataset writes [] for frames where an
  // object is not annotated. Make frame 3 of the bus and frame 10 of both objects [] and add
  // the per-object extra keys real files have.
  nlohmann::json j = nlohmann::json::parse(read_text(kSeq + "/annotations/annotations.json"));
  REQUIRE(j.size() == 2);
  j[0]["bboxes"][2] = nlohmann::json::array();
  for (auto& o : j) {
    o["bboxes"].push_back(nlohmann::json::array());
    o["name"] = "object";
  }
  const std::string d = fresh_dir("radiate_real_empty");
  const std::string p = write_text(d + "/annotations.json", j.dump());
  std::vector<RadiateObject> objs;
  captured_stderr([&] { objs = read_radiate_annotations(p); });
  REQUIRE(objs.size() == 2);
  CHECK(objs[0].boxes.size() == 10);
  std::vector<int> frames{1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  const auto gts = radiate_ground_truth(objs, frames);
  CHECK(gts.size() == 17);  // 18 boxes of frames 1-9, less the bus's frame 3
  // Predictions = the ground truth itself, class-agnostic: AP must be exactly 1 and recall 1;
  // a [] entry read as a box (or shifting the frame index) breaks both.
  std::vector<ScoredBox> preds = gts, truth = gts;
  for (auto& b : preds) b.class_name = "object";
  for (auto& b : truth) b.class_name = "object";
  const PrResult r = evaluate_detections(preds, truth, 0.5);
  CHECK(r.ground_truths == 17);
  CHECK(r.true_positives == 17);
  CHECK(r.ap_all_point == Approx(1.0).epsilon(1e-12));
}

TEST_CASE("RADIATE sequence writer: every file the SDK reads, read back by the reader",
          "[radiate][formats]") {
  const std::string d = fresh_dir("radiate_writer") + "/seq_a";
  RadiateLayout layout;  // the Navtech CTS350-X as RADIATE stores it
  RadiateMeta meta;
  meta.set = "train_good_weather";
  RadiateSequenceWriter w(d, layout, meta);
  cv::Mat polar(576, 400, CV_8U);
  cv::randu(polar, 0, 256);
  // A car 10 m ahead and 2 m left heading forward; a van 20 m right heading left (90°), only in
  // frame 2; an object far outside the image in frame 1.
  const RadiateLabel car{"car_1", "car", {10.0, 2.0}, 4.5, 1.8, 0.0};
  const RadiateLabel van{"van_1", "van", {0.0, -20.0}, 5.0, 2.0, CV_PI / 2};
  const RadiateLabel far{"far", "bus", {500.0, 0.0}, 12.0, 2.5, 0.0};
  CHECK(w.add_frame(polar, 100.25, {car, far}) == 1);
  CHECK(w.add_frame(255 - polar, 100.5, {car, van}) == 2);
  w.finish();

  const RadiateSequence s = open_radiate_sequence(d);
  CHECK(s.polar_frames == std::vector<int>{1, 2});
  CHECK(s.cartesian_frames == std::vector<int>{1, 2});
  REQUIRE(s.cartesian_times.size() == 2);
  CHECK(s.cartesian_times[1].time_s == 100.5);
  CHECK(read_text(d + "/Navtech_Polar.txt") == read_text(d + "/Navtech_Cartesian.txt"));
  REQUIRE(s.meta);
  CHECK(s.meta->name == "seq_a");  // the folder's name
  CHECK(s.meta->set == "train_good_weather");
  CHECK(nlohmann::json::parse(read_text(d + "/meta.json")).size() == 4);  // RADIATE's keys only
  const RadiateGeometry g;
  const cv::Mat back = read_polar_frame(s, 2, g);
  CHECK(cv::countNonZero(back != 255 - polar) == 0);
  cv::Mat diff;
  cv::absdiff(read_cartesian_frame(s, 1, g), polar_to_cartesian(polar, g), diff);
  CHECK(cv::countNonZero(diff) == 0);  // the Cartesian frame is the reader's remap, exactly

  const auto objs = read_radiate_annotations(s.annotations_path);
  REQUIRE(objs.size() == 3);  // ids by first appearance: car, far, van
  CHECK(objs[0].class_name == "car");
  CHECK(objs[1].class_name == "bus");
  CHECK(objs[2].class_name == "van");
  CHECK(objs[2].id == 3);
  CHECK_FALSE(objs[1].boxes[0].has_value());  // outside the 100 m image
  CHECK_FALSE(objs[2].boxes[0].has_value());  // not in frame 1
  // Car: centre pixel (575.5 − 2/0.173611, 575.5 − 10/0.173611), w across (1.8 m), h along the
  // heading (4.5 m), rotation 0. Exact arithmetic, so 1e-9 pixels.
  const RadiateBox c = *objs[0].boxes[1];
  CHECK(c.x + c.w / 2 == Approx(575.5 - 2.0 / 0.173611).margin(1e-9));
  CHECK(c.y + c.h / 2 == Approx(575.5 - 10.0 / 0.173611).margin(1e-9));
  CHECK(c.w == Approx(1.8 / 0.173611));
  CHECK(c.h == Approx(4.5 / 0.173611));
  CHECK(c.rotation_deg == 0.0);
  // Van heading left: in metres its long side must lie along y (the SDK's corner convention,
  // radiate_to_pixel_box, then back to metres).
  const RadiateBox v = *objs[2].boxes[1];
  CHECK(v.rotation_deg == Approx(90.0));
  double ext_x = 0, ext_y = 0;
  const RotatedBox vm = box_pixels_to_metres(radiate_to_pixel_box(v), g);
  for (const auto& p : vm.corners()) {
    ext_x = std::max(ext_x, std::abs(p.x - 0.0));
    ext_y = std::max(ext_y, std::abs(p.y + 20.0));
  }
  CHECK(ext_x == Approx(1.0).margin(1e-9));  // half the 2 m width along x
  CHECK(ext_y == Approx(2.5).margin(1e-9));  // half the 5 m length along y
}

TEST_CASE("COCO written with every pycocotools field reads back equal", "[coco][formats]") {
  CocoDataset d;
  d.info = {"test set", "1.2", "raysense", "https://example.org", "", 2026};
  d.licenses = {{1, "CC-BY-4.0", "https://creativecommons.org/licenses/by/4.0/"}};
  d.images = {{1, "i0/000001.png", 320, 256, 1, 0.01}, {2, "i0/000002.png", 320, 256, 1, {}}};
  d.categories = {{1, "car", "vehicle"}, {2, "pedestrian", "person"}};
  CocoAnnotation a;
  a.id = 1, a.image_id = 1, a.category_id = 1;
  a.x = 10.5, a.y = 20.25, a.w = 30, a.h = 40;
  a.object_name = "car_1";
  a.visible_subpixels = 812;
  CocoAnnotation b = a;
  b.id = 2, b.image_id = 2, b.category_id = 2, b.object_name = "", b.visible_subpixels = -1;
  b.segmentation = {{1, 1, 5, 1, 5, 9, 1, 9}, {7, 7, 8, 7, 8, 8}};
  b.area = 33;
  d.annotations = {a, b};
  const std::string p = fresh_dir("coco") + "/coco.json";
  write_coco(p, d);
  // pycocotools needs these on disk: info (loadRes copies it), licenses, supercategory, area,
  // iscrowd and a polygon segmentation per annotation (annToMask).
  const auto j = nlohmann::json::parse(read_text(p));
  for (const char* k : {"info", "licenses", "images", "annotations", "categories"})
    CHECK(j.contains(k));
  CHECK(j["annotations"][0]["segmentation"] ==
        nlohmann::json::parse("[[10.5, 20.25, 40.5, 20.25, 40.5, 60.25, 10.5, 60.25]]"));
  CHECK(j["annotations"][0]["area"] == 1200.0);
  CHECK(j["annotations"][0]["iscrowd"] == 0);

  std::string err;
  CocoDataset r;
  err = captured_stderr([&] { r = read_coco(p); });
  CHECK(err.empty());  // raysense's own file: nothing unknown
  CHECK(r.info.description == d.info.description);
  CHECK(r.info.year == 2026);
  REQUIRE(r.licenses.size() == 1);
  CHECK(r.licenses[0].url == d.licenses[0].url);
  REQUIRE(r.images.size() == 2);
  CHECK(r.images[0].time_s == 0.01);
  CHECK_FALSE(r.images[1].time_s.has_value());
  CHECK(r.images[1].license == 1);
  CHECK(r.categories[1].supercategory == "person");
  REQUIRE(r.annotations.size() == 2);
  const CocoAnnotation& ra = r.annotations[0];
  CHECK(ra.x == a.x);
  CHECK(ra.h == a.h);
  CHECK(ra.area == 1200.0);
  CHECK(ra.segmentation ==
        std::vector<std::vector<double>>{{10.5, 20.25, 40.5, 20.25, 40.5, 60.25, 10.5, 60.25}});
  CHECK(ra.object_name == "car_1");
  CHECK(ra.visible_subpixels == 812);
  const CocoAnnotation& rb = r.annotations[1];
  CHECK(rb.segmentation == b.segmentation);
  CHECK(rb.area == 33);
  CHECK(rb.object_name.empty());
  CHECK(rb.visible_subpixels == -1);
  // Written again, the bytes are the same (nothing lost or invented on the way).
  const std::string p2 = fresh_dir("coco2") + "/coco.json";
  write_coco(p2, r);
  CHECK(read_text(p2) == read_text(p));
}

TEST_CASE("COCO reader: real-file keys accepted, unknown keys warned, schema faults rejected",
          "[coco][formats]") {
  const std::string d = fresh_dir("coco_real");
  const std::string p = write_text(d + "/instances.json", R"({
    "info": {"description": "COCO 2017", "year": 2017, "version": "1.0"},
    "licenses": [{"id": 4, "name": "Attribution", "url": "http://x"}],
    "images": [{"id": 9, "file_name": "a.jpg", "width": 640, "height": 480, "license": 4,
                "coco_url": "http://y", "date_captured": "2013-11-14", "flickr_url": "http://z",
                "camera": "nikon"}],
    "categories": [{"id": 3, "name": "car", "supercategory": "vehicle"}],
    "annotations": [
      {"id": 1, "image_id": 9, "category_id": 3, "bbox": [1, 2, 3, 4], "area": 10.5,
       "iscrowd": 0, "segmentation": [[1, 2, 4, 2, 4, 6]]},
      {"id": 2, "image_id": 9, "category_id": 3, "bbox": [5, 6, 7, 8], "area": 50, "iscrowd": 1,
       "segmentation": {"counts": [0, 5, 10], "size": [480, 640]}, "attributes": {}}]})");
  CocoDataset r;
  const std::string err = captured_stderr([&] { r = read_coco(p); });
  REQUIRE(r.annotations.size() == 2);
  CHECK(r.annotations[1].iscrowd == 1);
  CHECK(r.annotations[1].segmentation.empty());  // RLE accepted, not kept
  CHECK(r.annotations[0].area == 10.5);
  // Only the keys outside COCO's format are reported, once.
  CHECK(err.find("\"camera\" (first at /images/0/camera)") != std::string::npos);
  CHECK(err.find("\"attributes\" (first at /annotations/1/attributes)") != std::string::npos);
  CHECK(err.find("coco_url") == std::string::npos);
  CHECK(err.find("segmentation") == std::string::npos);

  const std::string head =
      R"({"images": [{"id": 1, "file_name": "a", "width": 2, "height": 2}],
          "categories": [{"id": 1, "name": "car"}], "annotations": [)";
  CHECK(error_location([&] {
          read_coco(write_text(d + "/b1.json", head + R"({"id": 1, "image_id": 1,
            "category_id": 1, "bbox": "1 2 3 4"}]})"));
        }) == "/annotations/0/bbox");
  CHECK(error_location([&] {
          read_coco(write_text(d + "/b2.json", head + R"({"id": 1, "image_id": 1,
            "category_id": 1, "bbox": [0, 0, 1, 1], "segmentation": [[1, 2, 3]]}]})"));
        }) == "/annotations/0/segmentation/0");
  CHECK(error_location([&] {
          read_coco(write_text(d + "/b3.json", R"({"images": [], "annotations": []})"));
        }) == "/categories");
  CHECK(error_location([&] {
          read_coco(write_text(d + "/b4.json", head + R"({"image_id": 1, "category_id": 1,
            "bbox": [0, 0, 1, 1]}]})"));
        }) == "/annotations/0/id");
  CHECK(error_location([&] {
          read_coco(write_text(d + "/b5.json", R"({"info": [], "images": [], "annotations": [],
            "categories": []})"));
        }) == "/info");
}

TEST_CASE("UnusedKeys: message lists each key once with its first pointer", "[formats]") {
  const auto j = nlohmann::json::parse(R"([{"a": 1, "b": 2}, {"a": 3, "c": 4}])");
  const raysense::core::JsonView v(j, "f.json");
  UnusedKeys u("f.json");
  for (const auto& e : v.elements()) u.note(e, {"a"});
  CHECK(u.keys() == std::map<std::string, std::string>{{"b", "/0/b"}, {"c", "/1/c"}});
  CHECK(u.message() ==
        "warning: f.json: ignored key(s) raysense does not use: \"b\" (first at /0/b), "
        "\"c\" (first at /1/c)");
  UnusedKeys none("g.json");
  none.note(v.elements()[0], {"a", "b"});
  CHECK(none.message().empty());
}

TEST_CASE("LWIR frame stack written and read back", "[lwir][formats]") {
  const std::string d = fresh_dir("lwir_stack");
  LwirStackFrame f;
  f.raw_counts = cv::Mat(8, 12, CV_16U);
  cv::randu(f.raw_counts, 0, 16384);
  for (int a = 0; a < 4; ++a) {
    f.counts[a] = cv::Mat(4, 6, CV_16U, cv::Scalar(1000 * (a + 1)));
    f.radiance[a] = cv::Mat(4, 6, CV_32F, cv::Scalar(2.5f + a));
  }
  f.stokes = raysense::core::stokes_from_polarisers(f.radiance[0], f.radiance[1], f.radiance[2],
                                                    f.radiance[3]);
  f.preview_I = cv::Mat(4, 6, CV_8U, cv::Scalar(7));
  write_lwir_frame(d, 3, f);
  CHECK(list_lwir_frames(d) == std::vector<int>{3});
  CHECK(fs::exists(d + "/preview/I_000003.png"));
  CHECK_FALSE(fs::exists(d + "/preview/pol_000003.png"));  // empty previews are not written
  const LwirStackFrame r = read_lwir_frame(d, 3);
  auto same = [](const cv::Mat& x, const cv::Mat& y) {
    return x.size() == y.size() && x.type() == y.type() && cv::norm(x, y, cv::NORM_INF) == 0;
  };
  CHECK(same(r.raw_counts, f.raw_counts));
  for (int a = 0; a < 4; ++a) {
    CHECK(same(r.counts[a], f.counts[a]));
    CHECK(same(r.radiance[a], f.radiance[a]));  // float32 EXR: exact
  }
  CHECK(same(r.stokes.I, f.stokes.I));
  CHECK(same(r.stokes.phi_rad, f.stokes.phi_rad));
  // A missing file is an InputError naming it.
  fs::remove(d + "/i90/000003.exr");
  try {
    read_lwir_frame(d, 3);
    FAIL("no InputError");
  } catch (const InputError& e) {
    CHECK(e.file().find("i90/000003.exr") != std::string::npos);
  }
}
