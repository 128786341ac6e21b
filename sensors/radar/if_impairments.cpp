// Thermal noise and Tx->Rx leakage.
#include "sensors/radar/if_impairments.h"

#include <algorithm>
#include <cmath>

#include "sensors/radar/config_util.h"
#include "sensors/radar/fft_plan.h"
#include "sim/core/error.h"
#include "sim/core/rng.h"
#include "sim/core/units.h"

namespace raysense::radar {

namespace {
// Sub-keys that keep the leakage draws apart from other kSensorNoise users.
constexpr uint64_t kLeakageFadingKey = 0x4C45414BULL;  // "LEAK"
constexpr uint64_t kFrontEndNoiseKey = 0x464E4F49ULL;  // "FNOI": the pre-filter noise
}  // namespace

double thermal_noise_power_w(const WaveformConfig& w, double noise_figure_db) {
  return core::kBoltzmann_J_K * core::kReferenceTemperature_K * core::db_to_power(noise_figure_db) *
         w.adc_rate_hz;
}

void add_thermal_noise(std::complex<double>* x, int n, double power_w, uint64_t seed,
                       uint64_t frame, uint32_t azimuth, uint32_t rx, uint32_t chirp) {
  core::CounterRng rng(seed,
                       {frame, azimuth, rx, chirp, static_cast<uint64_t>(core::Purpose::kNoise)});
  const double amp = std::sqrt(power_w);
  for (int i = 0; i < n; ++i) x[i] += amp * rng.complex_normal();
}

void add_highpassed_thermal_noise(std::complex<double>* x, const WaveformConfig& w, double power_w,
                                  const IfHighpassConfig& hpf, uint64_t seed, uint64_t frame,
                                  uint32_t azimuth, uint32_t rx, uint32_t chirp) {
  const int n = w.samples;
  core::CounterRng rng(seed, {frame, azimuth, rx, chirp, kFrontEndNoiseKey,
                              static_cast<uint64_t>(core::Purpose::kNoise)});
  // White noise drawn in the N-point DFT domain (bin variance N P) and shaped there: the record is
  // a stationary Gaussian process of PSD P |H(f)|^2, as white noise after the filter's transient.
  // DFT bin k holds f_k = k f_s / N, negative above N / 2 (complex I/Q: H(-f) = conj H(f)).
  thread_local std::vector<std::complex<double>> spec, rec;
  spec.resize(n);
  rec.resize(n);
  const double amp = std::sqrt(power_w / n);  // sqrt(N P) per bin, 1/N of the inverse DFT
  const double s_hz_per_s = w.slope_hz_per_s();
  for (int k = 0; k < n; ++k) {
    const double f_hz = (k < (n + 1) / 2 ? k : k - n) * w.adc_rate_hz / n;
    spec[k] = amp * rng.complex_normal() * if_highpass_gain(hpf, f_hz / s_hz_per_s);
  }
  FftPlan::get(n, FftPlan::Direction::kBackward)->execute(spec.data(), rec.data());
  for (int i = 0; i < n; ++i) x[i] += rec[i];
}

void add_receiver_noise(std::complex<double>* x, const WaveformConfig& w, double power_w,
                        const IfHighpassConfig& hpf, uint64_t seed, uint64_t frame,
                        uint32_t azimuth, uint32_t rx, uint32_t chirp) {
  const double front = hpf.enabled() ? hpf.front_end_noise_fraction : 0.0;
  if (front > 0.0)
    add_highpassed_thermal_noise(x, w, front * power_w, hpf, seed, frame, azimuth, rx, chirp);
  if (front < 1.0)
    add_thermal_noise(x, w.samples, (1.0 - front) * power_w, seed, frame, azimuth, rx, chirp);
}

int clip_to_full_scale(std::complex<double>* x, int n, double full_scale_dbw) {
  const double a = std::sqrt(core::db_to_power(full_scale_dbw));
  int clipped = 0;
  for (int i = 0; i < n; ++i) {
    const double re = x[i].real(), im = x[i].imag();
    const double cre = std::clamp(re, -a, a), cim = std::clamp(im, -a, a);
    clipped += (cre != re) + (cim != im);
    x[i] = {cre, cim};
  }
  return clipped;
}

IfHighpassConfig parse_if_highpass(const core::JsonView& v) {
  detail::check_section_keys(v, {"order", "corner_range_m", "front_end_noise_fraction"});
  IfHighpassConfig c;
  c.order = static_cast<int>(detail::integer_in(v, "order", 1, 2));
  c.corner_range_m = detail::positive(v, "corner_range_m");
  c.front_end_noise_fraction = v.number_or("front_end_noise_fraction", 0.0);
  try {
    c.check();
  } catch (const InputError& e) {
    throw e.with_prefix(v.file(), v.pointer());
  }
  return c;
}

void LeakageConfig::check() const {
  if (!enabled) return;
  if (!(coupling_db <= 0.0 && coupling_db >= -300.0)) {
    throw InputError("", "/coupling_db", core::Json(coupling_db).dump(),
                     "a coupling in [-300, 0] dB");
  }
  if (!(delay_s >= 0.0 && delay_s < 1e-3)) {
    throw InputError("", "/delay_s", core::Json(delay_s).dump(), "a delay in [0, 1e-3) s");
  }
  if (!(spread_m >= 0.0)) {
    throw InputError("", "/spread_m", core::Json(spread_m).dump(), "a range extent >= 0 m");
  }
  if (tone_count < 1 || tone_count > 4096) {
    throw InputError("", "/tone_count", std::to_string(tone_count), "an integer in [1, 4096]");
  }
}

LeakageConfig parse_leakage(const core::JsonView& v) {
  detail::check_section_keys(
      v, {"enabled", "coupling_db", "delay_s", "spread_m", "tone_count", "fading"});
  LeakageConfig c;
  c.enabled = v.boolean_or("enabled", true);
  c.coupling_db = v.number_or("coupling_db", c.coupling_db);
  c.delay_s = v.number_or("delay_s", 0.0);
  c.spread_m = v.number_or("spread_m", 0.0);
  c.tone_count = v.int_or("tone_count", 1);
  c.fading = v.boolean_or("fading", false);
  if (c.enabled && !v.has("coupling_db")) {
    v.fail_at("coupling_db", "nothing (missing key)", "the leakage coupling in dB");
  }
  try {
    c.check();
  } catch (const InputError& e) {
    throw e.with_prefix(v.file(), v.pointer());
  }
  return c;
}

std::vector<RadarPath> leakage_paths(const LeakageConfig& cfg, double tx_power_w, uint64_t seed,
                                     uint64_t frame, uint32_t azimuth, uint32_t rx) {
  std::vector<RadarPath> out;
  if (!cfg.enabled) return out;
  const double tone_amp =
      std::sqrt(tx_power_w * core::db_to_power(cfg.coupling_db) / cfg.tone_count);
  const double spread_s = 2.0 * cfg.spread_m / core::kSpeedOfLight_m_s;
  // Fixed phases come from a seed-independent stream: the hardware is the same in every run.
  core::CounterRng fixed(0, {kLeakageFadingKey, rx});
  core::CounterRng fading(seed, {frame, azimuth, rx, kLeakageFadingKey,
                                 static_cast<uint64_t>(core::Purpose::kSensorNoise)});
  out.reserve(cfg.tone_count);
  for (int i = 0; i < cfg.tone_count; ++i) {
    RadarPath p;
    p.delay_s = cfg.delay_s + (cfg.tone_count > 1 ? spread_s * i / (cfg.tone_count - 1) : 0.0);
    const double phase = 2.0 * core::kPi * fixed.uniform();
    p.amplitude = tone_amp * (cfg.fading ? fading.complex_normal()
                                         : std::complex<double>(std::cos(phase), std::sin(phase)));
    p.rx_index = rx;
    out.push_back(p);
  }
  return out;
}

}  // namespace raysense::radar
