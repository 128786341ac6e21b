// Scene files: malformed scenes fail with an InputError at the exact JSON pointer; valid scenes
// give the right materials, temperatures, poses, trace geometry and ground-truth boxes.
#include <catch2/catch.hpp>

#include "scene_test_util.h"

using namespace raysense;
using namespace raysense::scenes;
using namespace raysense::scenes::test;
using core::Json;

namespace {
std::string with(const std::function<void(Json&)>& edit) {
  Json doc = minimal_scene();
  edit(doc);
  return doc.dump(2);
}
const double kPi = 3.14159265358979323846;
}  // namespace

TEST_CASE("malformed scenes fail at the exact JSON pointer") {
  SECTION("missing mesh file") {
    require_error_at(with([](Json& d) {
                       d["objects"][1]["mesh"] = {{"file", "meshes/nope.obj"}};
                     }),
                     "/objects/1/mesh/file");
  }
  SECTION("empty mesh file") {
    write_file("meshes/empty.obj", "");
    require_error_at(with([](Json& d) {
                       d["objects"][1]["mesh"] = {{"file", "meshes/empty.obj"}};
                     }),
                     "/objects/1/mesh/file");
  }
  SECTION("unknown material") {
    require_error_at(with([](Json& d) { d["objects"][1]["material"] = "unobtainium"; }),
                     "/objects/1/material");
  }
  SECTION("infinite position written as 1e999") {
    // nlohmann-json 3.11 rejects an overflowing literal while parsing, so there is no pointer yet:
    // the error names the file and the overflow.
    std::string text = with([](Json& d) { d["objects"][1]["pose"]["position_m"] = {12345, 0, 0}; });
    text.replace(text.find("12345"), 5, "1e999");
    const std::string path = write_file("inf_scene.json", text);
    try {
      load_scene(path);
      FAIL("1e999 accepted");
    } catch (const InputError& e) {
      CHECK(e.file() == path);
      CHECK(std::string(e.what()).find("1e999") != std::string::npos);
    }
  }
  SECTION("infinite position written as a string") {
    require_error_at(with([](Json& d) {
                       d["objects"][1]["pose"]["position_m"] = {0, "Infinity", 0};
                     }),
                     "/objects/1/pose/position_m/1");
  }
  SECTION("NaN written as a string") {
    require_error_at(with([](Json& d) { d["objects"][1]["pose"]["yaw_deg"] = "NaN"; }),
                     "/objects/1/pose/yaw_deg");
  }
  SECTION("unknown key in an object") {
    require_error_at(with([](Json& d) { d["objects"][1]["colour"] = "red"; }), "/objects/1/colour");
  }
  SECTION("unknown top-level key") {
    require_error_at(with([](Json& d) { d["lighting"] = Json::object(); }), "/lighting");
  }
  SECTION("wrong type") {
    require_error_at(with([](Json& d) { d["objects"][1]["movable"] = "yes"; }),
                     "/objects/1/movable");
  }
  SECTION("duplicate object name") {
    require_error_at(with([](Json& d) { d["objects"][1]["name"] = "ground"; }), "/objects/1/name");
  }
  SECTION("unknown builtin") {
    require_error_at(with([](Json& d) {
                       d["objects"][1]["mesh"] = {{"builtin", "spaceship"}};
                     }),
                     "/objects/1/mesh/builtin");
  }
  SECTION("unknown builtin parameter") {
    require_error_at(with([](Json& d) {
                       d["objects"][1]["mesh"]["params"] = {{"size", {1, 1, 1}}};
                     }),
                     "/objects/1/mesh/params/size");
  }
  SECTION("builtin parameter out of range") {
    require_error_at(with([](Json& d) {
                       d["objects"][1]["mesh"]["params"] = {{"size_m", {1, -1, 1}}};
                     }),
                     "/objects/1/mesh/params/size_m/1");
  }
  SECTION("unknown part in part_materials") {
    require_error_at(with([](Json& d) {
                       d["objects"][1]["part_materials"] = {{"wheels", "rubber"}};
                     }),
                     "/objects/1/part_materials/wheels");
  }
  SECTION("unknown part in part_temperatures_K") {
    require_error_at(with([](Json& d) {
                       d["objects"][1]["part_temperatures_K"] = {{"bonnet", 310}};
                     }),
                     "/objects/1/part_temperatures_K/bonnet");
  }
  SECTION("temperature out of range") {
    require_error_at(with([](Json& d) { d["objects"][1]["temperature_K"] = -5; }),
                     "/objects/1/temperature_K");
  }
  SECTION("rain rate out of range") {
    require_error_at(with([](Json& d) {
                       d["environment"] = {{"weather", "rain"}, {"rain_rate_mm_h", 1000}};
                     }),
                     "/environment/rain_rate_mm_h");
  }
  SECTION("rain rate with sunny weather") {
    require_error_at(with([](Json& d) {
                       d["environment"] = {{"rain_rate_mm_h", 5}};
                     }),
                     "/environment/rain_rate_mm_h");
  }
  SECTION("unknown weather") {
    require_error_at(with([](Json& d) {
                       d["environment"] = {{"weather", "hail"}};
                     }),
                     "/environment/weather");
  }
  SECTION("unknown class label") {
    require_error_at(with([](Json& d) { d["objects"][1]["class"] = "tank"; }), "/objects/1/class");
  }
  SECTION("velocity on a static object") {
    require_error_at(with([](Json& d) {
                       d["objects"][1]["velocity_m_s"] = {1, 0, 0};
                     }),
                     "/objects/1/velocity_m_s");
  }
  SECTION("trajectory for an object that is not movable") {
    require_error_at(
        with([](Json& d) {
          d["trajectory"] = {{"actors", {{"crate", {{{"time_s", 0}, {"position_m", {0, 0, 0}}}}}}}};
        }),
        "/trajectory/actors/crate");
  }
  SECTION("sensor overrides that are not an object") {
    require_error_at(
        with([](Json& d) {
          d["sensors"] = {{{"name", "radar"}, {"preset", "navtech_cts350x"}, {"overrides", 3}}};
        }),
        "/sensors/0/overrides");
  }
  SECTION("missing material library") {
    require_error_at(with([](Json& d) { d["materials"] = {"no/such/library.json"}; }),
                     "/materials/0");
  }
  SECTION("missing required mesh") {
    require_error_at(with([](Json& d) { d["objects"][1].erase("mesh"); }), "/objects/1/mesh");
  }
  SECTION("both builtin and file") {
    require_error_at(with([](Json& d) { d["objects"][1]["mesh"]["file"] = "x.obj"; }),
                     "/objects/1/mesh");
  }
  SECTION("degenerate builtin (tiny sphere, too many subdivisions)") {
    require_error_at(with([](Json& d) {
                       d["objects"][1]["mesh"] = {
                           {"builtin", "sphere"},
                           {"params", {{"radius_m", 1e-4}, {"subdivisions", 7}}}};
                     }),
                     "/objects/1/mesh");
  }
}

TEST_CASE("a valid scene resolves materials, parts, temperatures and poses") {
  Json doc = minimal_scene();
  doc["objects"].push_back(Json::parse(R"({
    "name": "car_1", "class": "car", "mesh": {"builtin": "car"}, "material": "car_paint",
    "part_materials": {"tyres": "rubber", "windows": "glass"},
    "temperature_K": 290, "part_temperatures_K": {"bonnet": 315},
    "pose": {"position_m": [10, 3, 0], "yaw_deg": 30}, "movable": true,
    "velocity_m_s": [2, 0, 0]})"));
  doc["objects"].push_back(Json::parse(R"({
    "name": "car_2", "mesh": {"builtin": "car"}, "material": "car_paint"})"));
  doc["objects"].push_back(Json::parse(R"({
    "name": "inline", "mesh": {"builtin": "box", "size_m": [1, 2, 3]}, "material": "concrete"})"));
  doc["environment"] = {{"weather", "fog"}, {"fog_lwc_g_m3", 0.1}, {"air_temperature_K", 280}};
  doc["sensors"] = Json::parse(R"([{"name": "radar", "preset": "navtech_cts350x",
      "pose": {"position_m": [0, 0, 1.8]}, "overrides": {"noise_figure_db": 9}}])");
  doc["trajectory"] = Json::parse(R"({"ego": [{"time_s": 0, "position_m": [0, 0, 0]},
      {"time_s": 10, "position_m": [100, 0, 0]}]})");
  doc["seed"] = 42;
  const Scene s = load_doc(doc, "valid.json");

  REQUIRE(s.objects.size() == 5);
  const SceneObject& car = s.objects[2];
  const auto& parts = car.mesh->part_names;
  auto part = [&](const std::string& n) {
    return static_cast<std::size_t>(std::find(parts.begin(), parts.end(), n) - parts.begin());
  };
  CHECK(s.materials.by_id(car.part_material[part("tyres")]).name == "rubber");
  CHECK(s.materials.by_id(car.part_material[part("windows")]).name == "glass");
  CHECK(s.materials.by_id(car.part_material[part("body")]).name == "car_paint");
  CHECK(s.part_temperature_K(2, part("bonnet")) == 315);
  CHECK(s.part_temperature_K(2, part("body")) == 290);
  // No temperature given: the material's default.
  CHECK(s.part_temperature_K(1, 0) ==
        s.materials.by_id(s.objects[1].part_material[0]).temperature_K);
  // Identical mesh specs share one mesh.
  CHECK(s.objects[2].mesh.get() == s.objects[3].mesh.get());
  // The inline-parameter form of docs/design.md §3 builds the same box as "params".
  const trace::Aabb ib = s.objects[4].mesh->bounds();
  CHECK((ib.hi - ib.lo).isApprox(Eigen::Vector3d(1, 2, 3), 1e-6));

  CHECK(s.environment.weather == "fog");
  CHECK(!s.environment.sky_temperature_K);  // not given: the atmosphere module's model
  CHECK(s.seed == 42);
  REQUIRE(s.sensors.size() == 1);
  CHECK(s.sensors[0].overrides["noise_figure_db"] == 9);
  CHECK(s.sensors[0].overrides_pointer == "/sensors/0/overrides");

  // Constant velocity motion and the ego trajectory carrying the sensor.
  CHECK(s.pose_at(2, 1.5).position_m.isApprox(Eigen::Vector3d(13, 3, 0)));
  CHECK(s.velocity_at(2, 7.0).isApprox(Eigen::Vector3d(2, 0, 0)));
  CHECK(s.sensor_pose_at(0, 5.0).position_m.isApprox(Eigen::Vector3d(50, 0, 1.8)));
  CHECK(s.ego_velocity_at(5.0).isApprox(Eigen::Vector3d(10, 0, 0)));

  const auto geo = s.trace_geometry(1.0);
  REQUIRE(geo.size() == 5);
  CHECK(geo[2].mesh == car.mesh.get());
  CHECK(geo[2].movable);
  CHECK(geo[2].part_material.size() == parts.size());
  CHECK(geo[2].pose.position_m.isApprox(Eigen::Vector3d(12, 3, 0)));

  const SceneSummary sum = s.summary();
  CHECK(sum.objects == 5);
  CHECK(sum.movable_objects == 1);
  CHECK(sum.labelled_objects == 2);
  CHECK(sum.class_counts.at("car") == 2);
  CHECK(std::count(sum.materials_used.begin(), sum.materials_used.end(), "rubber") == 1);
  CHECK(sum.triangles == 2 + 12 + 2 * car.mesh->triangle_count() + 12);
  CHECK(format_summary(s, sum).find("triangles") != std::string::npos);
}

TEST_CASE("actor trajectories drive pose and velocity, and ground truth follows") {
  Json doc = minimal_scene();
  doc["objects"][1]["movable"] = true;
  doc["trajectory"] = Json::parse(R"({"actors": {"crate": [
      {"time_s": 0, "position_m": [0, 0, 0], "yaw_deg": 0},
      {"time_s": 4, "position_m": [8, 0, 0], "yaw_deg": 90}]}})");
  const Scene s = load_doc(doc, "traj.json");
  CHECK(s.pose_at(1, 2.0).position_m.isApprox(Eigen::Vector3d(4, 0, 0)));
  CHECK(s.pose_at("crate", 3.0).position_m.isApprox(Eigen::Vector3d(6, 0, 0)));
  CHECK_THROWS_AS(s.pose_at("nobody", 0.0), std::out_of_range);
  CHECK(s.velocity_at(1, 2.0).isApprox(Eigen::Vector3d(2, 0, 0)));
  const auto gt = s.ground_truth(4.0);
  REQUIRE(gt.size() == 1);
  CHECK(gt[0].name == "crate");
  CHECK(gt[0].box.yaw_rad == Approx(kPi / 2));
  CHECK(gt[0].box.centre_m.isApprox(Eigen::Vector3d(8, 0, 0.5), 1e-6));
}

TEST_CASE("ground-truth boxes: 3D oriented box and its bird's-eye rectangle") {
  const Scene s = load_doc(minimal_scene(), "gt.json");
  const auto gt = s.ground_truth();
  REQUIRE(gt.size() == 1);  // the unlabelled ground plane has no box
  const OrientedBox& b = gt[0].box;
  CHECK(b.size_m.isApprox(Eigen::Vector3d(2, 1, 1), 1e-6));
  CHECK(b.centre_m.isApprox(Eigen::Vector3d(5, 0, 0.5), 1e-6));
  CHECK(b.yaw_rad == Approx(kPi / 2));
  const BevBox& bev = gt[0].bev;
  CHECK(bev.length_m == Approx(2.0));
  CHECK(bev.width_m == Approx(1.0));
  // Yawed 90 degrees: the 2 m length runs along world y, front at +y.
  const auto c = bev.corners();
  CHECK(c[0].isApprox(Eigen::Vector2d(5.5, 1.0), 1e-9));   // front-right
  CHECK(c[1].isApprox(Eigen::Vector2d(4.5, 1.0), 1e-9));   // front-left
  CHECK(c[2].isApprox(Eigen::Vector2d(4.5, -1.0), 1e-9));  // rear-left
  CHECK(c[3].isApprox(Eigen::Vector2d(5.5, -1.0), 1e-9));  // rear-right
}

TEST_CASE("a mesh file in a scene resolves relative to the scene and takes part materials") {
  write_file("meshes/pair.obj",
             "o left\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n"
             "o right\nv 5 0 0\nv 6 0 0\nv 5 1 0\nv 5 0 1\nf 5 7 6\nf 5 6 8\nf 5 8 7\nf 6 7 8\n");
  Json doc = minimal_scene();
  doc["objects"][1]["mesh"] = {{"file", "meshes/pair.obj"}, {"units", "cm"}};
  doc["objects"][1]["part_materials"] = {{"right", "metal"}};
  const Scene s = load_doc(doc, "with_file.json");
  const SceneObject& o = s.objects[1];
  REQUIRE(o.mesh->part_names.size() == 2);
  CHECK(s.materials.by_id(o.part_material[1]).name == "metal");
  CHECK(s.materials.by_id(o.part_material[0]).name == "wood");
  CHECK(o.mesh->bounds().hi.x() == Approx(0.06).epsilon(1e-5));
  CHECK(o.mesh->open_or_inconsistent_edges() == 0);
}

TEST_CASE("example scenes load") {
  const std::string dir = std::string(RAYSENSE_SOURCE_DIR) + "/scenes/examples/";
  SECTION("street") {
    const Scene s = load_scene(dir + "street.json");
    const SceneSummary sum = s.summary();
    CHECK(sum.triangles <= 1000000);
    CHECK(s.find_sensor("radar"));
    CHECK(s.sensors[*s.find_sensor("radar")].preset == "navtech_cts350x");
    CHECK(s.sensors[*s.find_sensor("ir")].preset == "catherine_mp");
    CHECK(s.sensor_pose_at(*s.find_sensor("radar"), 0.0).position_m.z() == Approx(1.8).margin(0.3));
    for (const char* c : {"car", "van", "bus", "pedestrian", "bicycle"})
      CHECK(sum.class_counts.count(c));
    CHECK(sum.movable_objects >= 3);
    CHECK(sum.bounds_m.hi.x() - sum.bounds_m.lo.x() >= 90.0);
  }
  SECTION("lab_300ghz") {
    const Scene s = load_scene(dir + "lab_300ghz.json");
    REQUIRE(s.find_sensor("radar"));
    const std::size_t radar = *s.find_sensor("radar");
    CHECK(s.sensors[radar].preset == "uob_300ghz");
    const auto gt = s.ground_truth();
    REQUIRE_FALSE(gt.empty());
    // The turntable object stands 3.8 m from the radar (thesis ch. 4, first stand-off range).
    const Eigen::Vector2d d =
        gt[0].bev.centre_xy_m - s.sensor_pose_at(radar, 0).position_m.head<2>();
    CHECK(d.norm() == Approx(3.8).margin(0.05));
  }
  SECTION("canonical_targets") {
    const Scene s = load_scene(dir + "canonical_targets.json");
    CHECK(s.objects.size() >= 6);
  }
}
