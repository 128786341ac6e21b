// The validation radar's definition (sensors/radar/presets/README.md schema).
#include "validation/reference_radar.h"

#include "sensors/radar/presets.h"

namespace raysense::validation {

namespace {
// Waveform and processing as a Navtech-class radar (c / 2B = 0.1736 m bins, 1152 samples, Hann)
// with Gaussian 1.8 deg beams; 1 kW so thermal noise is > 40 dB below every target. No
// background_clutter block: no clutter floor.
// clang-format off
constexpr const char* kReferenceRadar = R"json({
  "name": "validation_76ghz",
  "description": "the reference radar of raysense validate (validation/reference_radar.cpp)",
  "waveform": {"f0_hz": 76.0e9, "bandwidth_hz": 863402831.6, "chirp_time_s": 125.0e-6,
               "adc_rate_hz": 9.216e6, "samples": 1152, "chirps_per_azimuth": 1},
  "transmitter": {
    "power_w": 1000.0, "position_m": [0.0, 0.0, 0.0],
    "antenna": {"azimuth": {"type": "gaussian", "beamwidth_deg": 1.8},
                "elevation": {"type": "gaussian", "beamwidth_deg": 1.8}, "efficiency": 0.65}
  },
  "receivers": [{"position_m": [0.0, 0.0, 0.0],
                 "antenna": {"azimuth": {"type": "gaussian", "beamwidth_deg": 1.8},
                             "elevation": {"type": "gaussian", "beamwidth_deg": 1.8},
                             "efficiency": 0.65}}],
  "receiver_chain": {"noise_figure_db": 12.0, "system_loss_db": 3.0},
  "polarisation": "H",
  "scan": {"mode": "sector", "start_az_deg": 0.0, "stop_az_deg": 0.0, "azimuth_count": 1,
           "scan_rate_deg_s": 1.0},
  "leakage": {"enabled": false},
  "synthesis": {"method": "gridded", "oversampling": 2, "kernel_width": 12},
  "processing": {"window": "hann", "fft_size": 1152, "range_bins": 576},
  "output_stage": {"scale_per_db": 3.16, "offset_dbw": -148.85}
})json";
// clang-format on
}  // namespace

radar::RadarConfig reference_radar(const core::Json& overrides) {
  const core::Json base = core::Json::parse(kReferenceRadar);
  return radar::apply_radar_overrides(base, core::JsonView(overrides, "validation radar"));
}

}  // namespace raysense::validation
