// `raysense render --sensor <radar>`: renders frames of a scene's radar and writes them as a
// RADIATE folder (recognition::RadiateSequenceWriter: Navtech_Polar/, Navtech_Cartesian/,
// Navtech_Polar.txt, Navtech_Cartesian.txt, annotations/annotations.json, meta.json) plus
// linear-power EXR, optional raw IF and Oxford polar PNGs, and the run record raysense_run.json.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "recognition/radiate_io.h"
#include "scenes/scene.h"
#include "sensors/radar/radar_sensor.h"
#include "sensors/radar/resolution.h"

namespace raysense::pipeline {

struct RadarJobOptions {
  std::string sensor_name;
  std::string out_dir;
  int frames = 1;
  double start_time_s = 0.0;
  std::optional<uint64_t> seed;  // default: the scene's seed
  bool raw_if = false;
  bool oxford = false;
  bool quiet = false;
  bool overwrite = false;  // replace earlier raysense output in out_dir (else InputError at -o)
};

struct RadarJobResult {
  radar::RadarRenderStats stats;
  double wall_time_s = 0;
  int frames = 0;
};

RadarJobResult run_radar_job(const scenes::Scene& scene, std::size_t sensor_index,
                             const RadarJobOptions& options);

// The scene's labelled objects at one instant in the radar's frame (RADIATE labels; the writer
// turns them into Cartesian pixel boxes). Track = scene object name. Without `footprint` the box
// is the object's body. With it, the box follows RADIATE's annotation convention: annotators
// drew the object as it appears on the radar image, so the body box is dilated by the sensor's
// point-spread widths (a vehicle's returns come from scattering centres on its outline, each
// smeared over the PSF): at range r to the centre and angle a between the heading and the line
// of sight, half-widths p = range_m / 2 along the line of sight and q = r azimuth_rad / 2 across
// it, length + 2 (p |cos a| + q |sin a|), width + 2 (p |sin a| + q |cos a|) (the tightest box
// along the heading around the body swept by the PSF rectangle).
std::vector<recognition::RadiateLabel> radiate_labels(
    const std::vector<scenes::GroundTruthObject>& truth, const core::Pose& sensor_pose,
    const radar::PointSpreadWidths* footprint = nullptr);

// Body labels (no footprint) of the scene's labelled objects where the scan shows them: each
// object at the time the motion sector holding its azimuth was traced, relative to the sensor
// pose at that time (RadarSensor::trace_time_s). Mid-scan labels are off by v_rel x dt, up to
// 0.11 s x the relative speed with 8 sectors (3 m for oncoming cars at 50 km/h each).
std::vector<recognition::RadiateLabel> radiate_labels_as_traced(const scenes::Scene& scene,
                                                                std::size_t sensor_index,
                                                                const radar::RadarSensor& sensor,
                                                                bool dynamic, uint64_t frame_index);

// One body label dilated by the point-spread widths as above.
recognition::RadiateLabel radar_footprint_label(recognition::RadiateLabel body,
                                                const radar::PointSpreadWidths& psf);

// RADIATE meta.json of a rendered sequence: type = the scene's weather; set =
// train_good_weather for sunny/overcast/night, train_good_and_bad_weather for rain/fog/snow.
recognition::RadiateMeta radiate_meta(const scenes::Scene& scene);

}  // namespace raysense::pipeline
