// The scanning radar as a sensor: traces the scene once per motion sector with the SBR engine,
// weights every path by the two-way antenna gain of each azimuth step that sees it (one trace
// serves every overlapping beam position), applies atmospheric loss, and runs the signal chain
// (process_scan). Returns data only; pipelines write files.
#pragma once

#include <array>
#include <complex>
#include <functional>
#include <limits>
#include <optional>
#include <vector>

#include "sensors/atmosphere/hydrometeor_clutter.h"
#include "sensors/radar/radar_config.h"
#include "sensors/radar/radar_frame.h"
#include "sensors/radar/sbr_engine.h"

namespace raysense::radar {

// Ray-tracing options of the radar (JSON "tracing" block of a sensor).
struct TracingConfig {
  double ray_step_az_deg = 0.05;  // tube spacing; ~36 tubes across a 1.8 deg beam
  double ray_step_el_deg = 0.05;
  double launch_threshold_db = -25.0;  // launch where one-way Tx gain >= peak + this
  int max_bounces = 3;
  bool diffuse = true;
  double diffuse_cell_m = 0.05;
  // A full rotation is traced in this many sectors, each with the actors at the sector's
  // mid-acquisition time, so moving objects smear across the scan as on the real sensor.
  int motion_sectors = 8;
  // Optional elevation limits of the launch grid (deg, sensor frame): trace only where targets
  // can be (e.g. not the sky). NaN = the antenna's launch extent.
  double el_min_deg = std::numeric_limits<double>::quiet_NaN();
  double el_max_deg = std::numeric_limits<double>::quiet_NaN();
  // Rain / snow volume clutter (when the weather has them): representatives per range cell and
  // azimuth step (their cross-sections scaled so the expected sum is eta V, atmosphere module).
  bool volume_clutter = true;
  int clutter_scatterers_per_cell = 16;
  // A (path, azimuth step) pair is skipped (not spread) when its antenna-weighted power is surely
  // below this level relative to the thermal noise power of one range bin (the pair's own
  // contribution, bounded from the cut's sidelobe envelope; a far-sidelobe floor's common term
  // is kept for every path). -60 dB: even a thousand such pairs in one bin stay 30 dB under the
  // noise. <= -300 dB: every pair within the launch extent is weighted.
  double pair_cut_db = -60.0;
  // Adaptive tube density (tube_density.h): where the geometry allows, this many azimuth steps
  // are traced as one tube whose footprint edge stays within the diffuse cell and the range bin.
  // 1: the uniform grid.
  int adaptive_az_steps = 2;
  // Largest azimuth edge (m) of a wide tube's footprint; 0: min(diffuse_cell_m, range bin).
  double adaptive_max_edge_m = 0;
  void check() const;
};
TracingConfig parse_tracing(const core::JsonView& v);
// The block parse_tracing reads (run records; the base a partial override is merged onto).
core::Json to_json(const TracingConfig& t);

// What the radar needs of a scene, kept free of the scene file format.
struct RadarSceneView {
  const trace::TraceScene* trace = nullptr;
  std::vector<EmSurface> surfaces;       // by material id, at the radar frequency
  std::vector<core::Pose> object_poses;  // world_from_object by object id, at the current time
  // Moves the scene to time t (movable objects' poses, trace commit, object_poses refresh).
  // Empty for a static scene.
  std::function<void(double time_s, RadarSceneView& view)> set_time;
  // World pose of the sensor at time t (ego motion); empty: the pose given to render().
  std::function<core::Pose(double time_s)> sensor_pose_at;
  // The road / floor for the image-method multipath term, if the scene has one.
  std::optional<GroundPlane> ground;
  // Rain or snow particles of the weather, sampled in every beam cell when present.
  std::optional<atmosphere::HydrometeorClutter> hydrometeors;
  // One-way specific attenuation along every path (dB/km), from the atmosphere module.
  double attenuation_db_km = 0.0;
};

struct RadarRenderStats {
  SbrStats sbr;
  std::size_t weighted_paths = 0;
  double trace_s = 0, weight_s = 0, signal_s = 0;
};

struct RadarRenderOptions {
  bool keep_raw_if = false;
  trace::RayLog* ray_log = nullptr;  // benchmarks: receives every ray the engine casts
};

class RadarSensor {
 public:
  RadarSensor(RadarConfig config, TracingConfig tracing);
  const RadarConfig& config() const { return config_; }
  const TracingConfig& tracing() const { return tracing_; }

  // Scene paths per azimuth step (before the signal chain), for tests and tools.
  std::vector<std::vector<RadarPath>> scene_paths(RadarSceneView& view,
                                                  const core::Pose& sensor_pose, uint64_t seed,
                                                  uint64_t frame_index,
                                                  RadarRenderStats* stats = nullptr) const;
  // Engine settings for a trace from sensor_pose, and the tube grid covering scan steps
  // [k0, k1) (the whole ring, without margins, for a full rotation traced at once).
  SbrConfig sbr_config(const core::Pose& sensor_pose, uint64_t seed) const;
  TubeGrid tube_grid(int k0, int k1, bool whole_ring) const;

  // The scene's IF (before leakage, clutter floor and noise) of every step and receiver,
  // [step][rx][sample]: the gridded synthesis with the gain weighting fused into the spreading.
  std::vector<std::complex<double>> scene_if(RadarSceneView& view, const core::Pose& sensor_pose,
                                             uint64_t seed, uint64_t frame_index,
                                             RadarRenderStats* stats = nullptr,
                                             trace::RayLog* ray_log = nullptr) const;

  RadarFrame render(RadarSceneView& view, const core::Pose& sensor_pose, uint64_t seed,
                    uint64_t frame_index, const RadarRenderOptions& options = {},
                    RadarRenderStats* stats = nullptr) const;

  // A moving scene (`dynamic`: the view has set_time) is traced in this many motion sectors,
  // each with the scene at the sector's mid-acquisition time; a static one in one trace.
  int motion_sector_count(bool dynamic) const;
  // Time (s) at which scan step `step` of frame `frame_index` is traced: its motion sector's
  // mid-acquisition time. The image shows a moving object where it was at this time, so labels
  // place each object at the trace time of the step its centre lies in.
  double trace_time_s(bool dynamic, uint64_t frame_index, int step) const;

 private:
  // One traced motion sector: steps [k0, k1) and their paths sorted by launch azimuth.
  struct TracedSector {
    int k0 = 0, k1 = 0;
    bool ring = false;  // whole ring in one trace (wrapped azimuths)
    std::vector<ScatterPath> paths;
  };
  using SectorFn = std::function<void(const TracedSector&, const SbrConfig&)>;
  // Steps [k0, k1) of sector s of `sectors`, and the time the sector is traced at.
  std::pair<int, int> sector_steps(int s, int sectors) const;
  double sector_time_s(uint64_t frame_index, int k0, int k1) const;
  // Traces every motion sector (moving the scene to its time) and hands it to `use`.
  void for_each_sector(RadarSceneView& view, const core::Pose& sensor_pose, uint64_t seed,
                       uint64_t frame_index, RadarRenderStats* stats, trace::RayLog* ray_log,
                       const SectorFn& use) const;
  // Index ranges of the sector's paths inside step k's launch extent `ext` (main range, then
  // the ring's wrap-arounds); returns how many, and the step azimuth az_k in the grid's frame.
  int step_ranges(const TracedSector& ts, int k, const AngularExtent& ext, double& az_k,
                  std::array<std::pair<std::size_t, std::size_t>, 3>& ranges) const;
  // Launch-azimuth index range [first, last) of the sector's paths that the sector owns: the
  // motion sectors' own azimuth spans tile the scan (margins belong to the neighbour), so the
  // far-sidelobe floor term counts every traced direction once.
  std::pair<std::size_t, std::size_t> owned_range(const TracedSector& ts) const;
  // The two-way gain model with its evaluators built once per render.
  struct StepGains {
    CutGainLinear tx_az, tx_el;
    std::vector<CutGainLinear> rx_az, rx_el;
    std::vector<double> peak_amp;  // sqrt(G0_t G0_r) per receiver
    double floor_rel = 0;          // relative Tx gain of the launch threshold
    bool gaussian_az = false;      // every azimuth cut Gaussian: gains in the log domain
    double log_floor_rel = 0;
    // Far-sidelobe floor on the Tx and every Rx azimuth cut: every path reaches every step at
    // the floor gain (a common term of the scan); step_gain returns the excess over it.
    bool floored = false;
    std::vector<double> floor_amp;  // sqrt(f_t f_r) peak_amp per receiver (0: no floor)
    // Pair cut (TracingConfig::pair_cut_db): the weighted amplitude (sqrt W at the receiver
    // input, after the system loss) below which a pair is skipped, 0 for none; and the factor
    // from a path's gain-free amplitude to that scale (sqrt(P_t) times the system loss).
    double cut_amp = 0;
    double amp_scale = 1;
  };
  StepGains step_gains() const;
  // What the gain toward a path needs that does not depend on the step.
  struct PathAngles {
    double el_tx, el_rx;  // tx_el(launch_el), rx_el(arrival_el)
    double sin_l, cos_l;  // of the launch azimuth
    double sin_r, cos_r;  // of the arrival azimuth
    double log_el_tx, log_el_rx;
    // Steps whose Tx azimuth offset has a cosine below cos_max_tx see the path at zero gain
    // (below the launch threshold; unfloored cuts). Steps whose Tx and Rx offsets both have
    // cosines below cos_cut_tx / cos_cut_rx see it at a gain (floored: an excess over the floor)
    // below the pair cut: skipped without evaluating a cut.
    double cos_max_tx, cos_cut_tx, cos_cut_rx;
    double floor_amp;  // the path's two-way floor gain (amplitude), 0 when not floored
  };
  // `gate_rad`: also the half-width of the azimuth-offset gate beyond which step_gain is 0.
  static PathAngles path_angles(const StepGains& g, const ScatterPath& p,
                                float* gate_rad = nullptr);
  // PathAngles::floor_amp alone (the floor term of every path: no cut bounds needed).
  static double path_floor_amp(const StepGains& g, const ScatterPath& p);
  // sqrt(G_t G_r) of the step at azimuth az_k (sine and cosine given) toward the path; 0 below
  // the launch threshold. Floored patterns: the excess sqrt(G_t G_r) - floor_amp (0 outside the
  // shapes' extents).
  double step_gain(const StepGains& g, const ScatterPath& p, const PathAngles& a, double az_k,
                   double sin_k, double cos_k) const;
  // sqrt(P_t) times the path's atmospheric amplitude loss.
  double path_loss(const ScatterPath& p, double atten_np_per_m) const;
  void add_volume_clutter(const RadarSceneView& view, const SbrConfig& sbr, int step, double az_k,
                          const AngularExtent& ext, uint64_t seed, uint64_t frame_index,
                          std::vector<RadarPath>& out) const;
  RadarConfig config_;
  TracingConfig tracing_;
};

}  // namespace raysense::radar
