// Receiver impairments added to the IF samples: thermal noise (complex white Gaussian, power
// k T0 F f_s per complex sample, docs/radar_model.md) and Tx->Rx leakage (the near-range ring of
// real Navtech frames) as strong paths near tau = 0.
#pragma once

#include <complex>
#include <cstdint>
#include <vector>

#include "sensors/radar/if_synthesis.h"
#include "sensors/radar/waveform.h"
#include "sim/core/json_io.h"

namespace raysense::radar {

// Noise power per complex IF sample: k T0 F f_s (T0 = 290 K; F from the noise figure in dB).
double thermal_noise_power_w(const WaveformConfig& w, double noise_figure_db);

// Adds complex white Gaussian noise of E|n|^2 = power_w to x[0..n), drawn from the counter RNG
// keyed by (seed, frame, azimuth, rx, chirp, noise purpose): thread-count independent.
void add_thermal_noise(std::complex<double>* x, int n, double power_w, uint64_t seed,
                       uint64_t frame, uint32_t azimuth, uint32_t rx, uint32_t chirp);

// Adds the front-end share of the thermal noise, generated before the IF high-pass: complex
// Gaussian noise of E|n|^2 = power_w per sample before the filter, i.e. PSD power_w / f_s times
// |H(f)|^2 after it (docs/radar_model.md "IF high-pass"), over the N-sample record. Counter RNG
// keyed like add_thermal_noise plus its own key: thread-count independent.
void add_highpassed_thermal_noise(std::complex<double>* x, const WaveformConfig& w, double power_w,
                                  const IfHighpassConfig& hpf, uint64_t seed, uint64_t frame,
                                  uint32_t azimuth, uint32_t rx, uint32_t chirp);

// The receiver's thermal noise of power_w per sample (k T0 F f_s): the filter's
// front_end_noise_fraction of it shaped by the IF high-pass, the rest white after the filter
// (all of it white without a filter or with fraction 0: then exactly add_thermal_noise).
void add_receiver_noise(std::complex<double>* x, const WaveformConfig& w, double power_w,
                        const IfHighpassConfig& hpf, uint64_t seed, uint64_t frame,
                        uint32_t azimuth, uint32_t rx, uint32_t chirp);

// Receiver saturation at the ADC (IF amplifier / converter full scale): each of I and Q clipped to
// [-A, A], A = sqrt(10^(full_scale_dbw / 10)) (a complex tone of power A^2 just touches full scale
// and reads A^2 W in its range bin). Clipping bounds the strongest bins near full scale and
// spreads the excess into intermodulation products along range in that azimuth, as a saturating
// receiver does. Returns the number of clipped components.
int clip_to_full_scale(std::complex<double>* x, int n, double full_scale_dbw);

// {"order": 1 | 2, "corner_range_m": R_c > 0}: the IF high-pass (IfHighpassConfig,
// sensors/radar/if_synthesis.h), InputError at its JSON pointer.
IfHighpassConfig parse_if_highpass(const core::JsonView& v);

// Tx->Rx leakage: `tone_count` paths evenly spread over delays [delay_s, delay_s + 2 spread_m / c]
// (antenna/radome/housing coupling is not one point), total power P_t 10^(coupling_db/10).
// With fading, each tone gets a circular complex Gaussian amplitude per (frame, azimuth) (the
// coupling changes as the antenna rotates inside its radome); without, fixed phases per tone.
struct LeakageConfig {
  bool enabled = false;
  double coupling_db = -100.0;  // received leakage power relative to transmit power
  double delay_s = 0.0;         // delay of the first tone
  double spread_m = 0.0;        // range extent covered by the tones (0: one tone)
  int tone_count = 1;
  bool fading = false;
  void check() const;  // InputError at "/key"
};

// {"enabled", "coupling_db", "delay_s", "spread_m", "tone_count", "fading"}
LeakageConfig parse_leakage(const core::JsonView& v);

// The leakage paths for one (frame, azimuth, rx), all with rx_index = rx.
std::vector<RadarPath> leakage_paths(const LeakageConfig& cfg, double tx_power_w, uint64_t seed,
                                     uint64_t frame, uint32_t azimuth, uint32_t rx);

}  // namespace raysense::radar
