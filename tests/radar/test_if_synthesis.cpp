// IF synthesis: the direct sum follows the deramp formula; the gridded NUFFT matches the direct
// sum; thermal noise has k T0 F f_s per sample and is keyed by (seed, frame, azimuth, ...).
#include <catch2/catch.hpp>

#include <cmath>
#include <complex>
#include <cstdio>
#include <vector>

#include "sensors/radar/if_impairments.h"
#include "sensors/radar/if_synthesis.h"
#include "sensors/radar/presets.h"
#include "sensors/radar/range_processing.h"
#include "sensors/radar/window.h"
#include "sim/core/error.h"
#include "sim/core/rng.h"
#include "sim/core/units.h"

using namespace raysense;
using namespace raysense::radar;
using cd = std::complex<double>;

namespace {

std::vector<RadarPath> random_paths(const WaveformConfig& w, int count, uint64_t seed) {
  core::CounterRng rng(seed, {1});
  std::vector<RadarPath> paths(count);
  const double max_delay_s = 2.0 * w.max_range_m() / core::kSpeedOfLight_m_s;
  for (RadarPath& p : paths) {
    // Up to 1.5 x the unambiguous range: aliased beat tones must be right too.
    p.delay_s = 1.5 * max_delay_s * rng.uniform();
    // Amplitudes over 60 dB, as a scene's paths are.
    p.amplitude = std::pow(10.0, -3.0 * rng.uniform()) * rng.complex_normal();
  }
  return paths;
}

// max_n |fast - direct| / rms(direct), in dB (20 log10).
double gridded_error_db(const WaveformConfig& w, int oversampling, int width, int count) {
  const auto paths = random_paths(w, count, 7);
  std::vector<cd> direct(w.samples), fast(w.samples);
  synthesize_direct(w, paths, direct.data());
  GriddedSynthesizer(w, oversampling, width).synthesize(paths, fast.data());
  double rms = 0.0, max_err = 0.0;
  for (int n = 0; n < w.samples; ++n) {
    rms += std::norm(direct[n]);
    max_err = std::max(max_err, std::abs(fast[n] - direct[n]));
  }
  rms = std::sqrt(rms / w.samples);
  return 20.0 * std::log10(max_err / rms);
}

}  // namespace

TEST_CASE("direct synthesis is the deramped tone of docs/radar_model.md", "[radar][synthesis]") {
  const WaveformConfig w = load_radar_preset("navtech_cts350x").waveform;
  const double tau = 2.0 * 37.3 / core::kSpeedOfLight_m_s;
  const cd a(0.3, -0.2);
  std::vector<cd> x(w.samples);
  synthesize_direct(w, {{tau, a, 0}}, x.data());
  const double s = w.slope_hz_per_s();
  for (int n : {0, 1, 500, w.samples - 1}) {
    // Phase in long double, independently of the mod-1 reduction in the code.
    const long double t = static_cast<long double>(n) / w.adc_rate_hz;
    const long double cyc =
        static_cast<long double>(w.f0_hz) * tau + s * tau * t - 0.5L * s * tau * tau;
    const long double rad = 2.0L * 3.14159265358979323846264338L * (cyc - std::floor(cyc));
    const cd expect =
        a * cd(static_cast<double>(std::cos(rad)), static_cast<double>(std::sin(rad)));
    // ~1e-11 cycles of double rounding in f0 tau (1.9e4 cycles): 1e-9 is far above it.
    CHECK(std::abs(x[n] - expect) < 1e-9);
  }
}

TEST_CASE("gridded synthesis matches the direct sum far below thermal noise",
          "[radar][synthesis]") {
  const WaveformConfig w = load_radar_preset("navtech_cts350x").waveform;
  const double err_default = gridded_error_db(w, 2, 12, 300);
  const double err_w8 = gridded_error_db(w, 2, 8, 300);
  const double err_w6 = gridded_error_db(w, 2, 6, 300);
  std::printf(
      "gridded IF synthesis max error re rms(direct), 300 paths, N = %d: "
      "W=12 %.1f dB, W=8 %.1f dB, W=6 %.1f dB\n",
      w.samples, err_default, err_w8, err_w6);
  // Barnett et al. 2019: error ~ 10^-(W-1) for sigma = 2. The default must sit below -180 dB
  // (a 1e-9 amplitude error); even W = 6 must beat -80 dB (1e-4), the brief's -60 dB with margin.
  CHECK(err_default < -180.0);
  CHECK(err_w8 < -120.0);
  CHECK(err_w6 < -80.0);
  // And it really converges with the kernel width (a broken kernel would not).
  CHECK(err_default < err_w8 - 20.0);
  CHECK(err_w8 < err_w6 - 15.0);
}

TEST_CASE("gridded synthesis holds for the 4096-sample 300 GHz chirp", "[radar][synthesis]") {
  const WaveformConfig w = load_radar_preset("uob_300ghz").waveform;
  const double err = gridded_error_db(w, 2, 12, 200);
  std::printf("gridded IF synthesis, uob_300ghz N = %d: %.1f dB\n", w.samples, err);
  CHECK(err < -180.0);  // same bound as above: the kernel error does not depend on N
}

TEST_CASE("thermal noise has k T0 F f_s per complex sample", "[radar][noise]") {
  const WaveformConfig w = load_radar_preset("navtech_cts350x").waveform;
  const double p = thermal_noise_power_w(w, 12.0);
  CHECK(p == Approx(core::kBoltzmann_J_K * 290.0 * std::pow(10.0, 1.2) * w.adc_rate_hz));
  const int n = 200000;
  std::vector<cd> x(n);
  add_thermal_noise(x.data(), n, p, 5, 1, 2, 0, 0);
  double sum = 0.0;
  cd mean(0, 0);
  for (const cd& v : x) {
    sum += std::norm(v);
    mean += v;
  }
  // Mean of 2e5 exponential draws: relative std 1/sqrt(2e5) = 0.22 %; 1.5 % is > 6 sigma.
  CHECK(sum / n == Approx(p).epsilon(0.015));
  CHECK(std::abs(mean / double(n)) < 0.02 * std::sqrt(p));  // zero mean, > 6 sigma margin
}

TEST_CASE("noise is a pure function of (seed, frame, azimuth, rx, chirp)", "[radar][noise]") {
  std::vector<cd> a(64), b(64), c(64);
  add_thermal_noise(a.data(), 64, 1.0, 9, 3, 17, 0, 1);
  add_thermal_noise(b.data(), 64, 1.0, 9, 3, 17, 0, 1);
  add_thermal_noise(c.data(), 64, 1.0, 9, 3, 18, 0, 1);
  CHECK(a == b);
  CHECK(a != c);
}

TEST_CASE("leakage paths carry the coupled power near zero delay", "[radar][leakage]") {
  LeakageConfig l;
  l.enabled = true;
  l.coupling_db = -60.0;
  l.tone_count = 5;
  l.spread_m = 1.0;
  const auto paths = leakage_paths(l, 0.01, 1, 0, 0, 0);
  REQUIRE(paths.size() == 5);
  double total = 0.0;
  for (const auto& p : paths) total += std::norm(p.amplitude);
  CHECK(total == Approx(0.01 * 1e-6).epsilon(1e-12));  // fixed phases: exact power
  CHECK(paths.back().delay_s == Approx(2.0 / core::kSpeedOfLight_m_s));
  l.fading = true;
  const auto f1 = leakage_paths(l, 0.01, 1, 0, 0, 0);
  const auto f2 = leakage_paths(l, 0.01, 1, 0, 1, 0);
  CHECK(f1[0].amplitude != f2[0].amplitude);  // fades per azimuth
}

TEST_CASE("ADC saturation: a tone far above full scale becomes a square wave", "[radar][adc]") {
  // Hard-limited I and Q of a tone much stronger than full scale A are square waves of +-A whose
  // fundamental has amplitude (4 / pi) A (Fourier series of a square wave): the tone's range bin
  // then reads (4 / pi)^2 A^2, +2.10 dB over full scale, whatever the input power. At 60 dB over
  // full scale the zero crossings take 1e-3 of a period, a fundamental error below 1e-5 dB; 0.02
  // dB bounds the aliased harmonics' leakage through the Hann sidelobes. The third harmonic of a
  // square wave is 1/3 of the fundamental: -9.54 dB, at three times the beat frequency.
  const WaveformConfig w = load_radar_preset("navtech_cts350x").waveform;
  ProcessingConfig pc;
  const RangeProcessor dsp(w, pc);
  // Bin 61 is coprime with N = 1152: no harmonic below the 1151st aliases onto the fundamental
  // or the 3rd harmonic's bin (a bin dividing N would fold the 17th onto the fundamental).
  const int n = w.samples, bin = 61;
  const double fs_dbw = -100.0, a_fs = std::sqrt(std::pow(10.0, fs_dbw / 10.0));
  std::vector<cd> x(n);
  for (int i = 0; i < n; ++i) x[i] = 1000.0 * a_fs * std::polar(1.0, 2 * core::kPi * bin * i / n);
  const int clipped = clip_to_full_scale(x.data(), n, fs_dbw);
  CHECK(clipped > n);  // almost every I and Q sample clipped
  std::vector<double> p(dsp.range_bins(), 0.0);
  dsp.accumulate_power(x.data(), p.data());
  const double fund_db = 10 * std::log10(p[bin]) - fs_dbw;
  CHECK(fund_db == Approx(20 * std::log10(4 / core::kPi)).margin(0.02));
  // The complex square-wave pair puts its 3rd harmonic at -3 x the beat (bin n - 3 bin), 1/3 of
  // the fundamental's amplitude per component.
  CHECK(10 * std::log10(p[n - 3 * bin] / p[bin]) == Approx(-9.542).margin(0.05));
  // Below full scale nothing changes.
  std::vector<cd> y(n), y0;
  for (int i = 0; i < n; ++i) y[i] = 0.5 * a_fs * std::polar(1.0, 2 * core::kPi * bin * i / n);
  y0 = y;
  CHECK(clip_to_full_scale(y.data(), n, fs_dbw) == 0);
  CHECK(y == y0);
}

namespace {

// Peak-bin power of one IF chirp through the Navtech range processing.
double bin_power_w(const RangeProcessor& dsp, const std::vector<cd>& x, int bin) {
  std::vector<double> p(dsp.range_bins(), 0.0);
  dsp.accumulate_power(x.data(), p.data());
  return p[bin];
}

}  // namespace

TEST_CASE("IF high-pass: a tone's range bin follows the Butterworth |H|^2",
          "[radar][if_highpass]") {
  // Closed form (independent of if_highpass_response): an order-n Butterworth high-pass has
  // |H(f)|^2 = x^2n / (1 + x^2n), x = f / f_c, and the beat frequency is proportional to range,
  // so x = R / R_c. A tone synthesised through the filtered gridded synthesiser (the path the
  // scene IF takes) against the unfiltered one, through the Navtech range processing; 0.01 dB
  // bounds the gridded synthesis error (far below, tests above) and on- vs off-bin tones.
  const RadarConfig cfg = load_radar_preset("navtech_cts350x");
  const WaveformConfig& w = cfg.waveform;
  const RangeProcessor dsp(w, cfg.processing);
  const IfSynthesizer plain(w, cfg.synthesis);
  for (int order : {1, 2}) {
    const IfSynthesizer filtered(w, cfg.synthesis, IfHighpassConfig{order, 50.0});
    for (double range_m : {3.0, 8.0, 20.0, 50.0, 90.0}) {
      const int bin = static_cast<int>(std::lround(range_m / dsp.range_bin_m()));
      const double r_m = bin * dsp.range_bin_m() + (range_m == 20.0 ? 0.3 * dsp.range_bin_m() : 0);
      const std::vector<RadarPath> tone{{2.0 * r_m / core::kSpeedOfLight_m_s, {1e-6, 0.0}, 0}};
      std::vector<cd> x0(w.samples), x(w.samples);
      plain.synthesize(tone, x0.data());
      filtered.synthesize(tone, x.data());
      const double ratio = std::pow(r_m / 50.0, 2 * order);
      const double expect_db = 10 * std::log10(ratio / (1 + ratio));
      INFO("order " << order << ", range " << r_m << " m");
      CHECK(10 * std::log10(bin_power_w(dsp, x, bin) / bin_power_w(dsp, x0, bin)) ==
            Approx(expect_db).margin(0.01));
    }
  }
  // At the corner -3.01 dB for either order; a decade below it -20 n dB (to 4e-5 dB).
  const double tau_corner_s = 2.0 * 50.0 / core::kSpeedOfLight_m_s;
  CHECK(10 * std::log10(std::norm(if_highpass_gain({2, 50.0}, tau_corner_s))) ==
        Approx(-3.0103).margin(1e-4));
  CHECK(10 * std::log10(std::norm(if_highpass_gain({1, 50.0}, tau_corner_s))) ==
        Approx(-3.0103).margin(1e-4));
  CHECK(10 * std::log10(std::norm(if_highpass_gain({2, 50.0}, tau_corner_s / 10))) ==
        Approx(-40.0).margin(1e-3));
}

TEST_CASE("IF high-pass keeps a strong near return from capturing the column",
          "[radar][if_highpass][adc]") {
  // A near facade 40 dB over the ADC full scale at 8 m and a weak return at 60 m, no noise.
  // Clipped without the filter, the near tone captures the limiter: the weak tone's bin drops by
  // about the overdrive (a limiter's small-signal suppression; measured here > 20 dB). With an
  // order-2 high-pass at 100 m the near tone reaches the ADC 10 log10(1 + (100/8)^4) = 43.9 dB
  // lower, under full scale, so nothing clips and the weak tone reads its filtered power
  // (|H(0.6)|^2 = -9.4 dB) with or without the clipper.
  const RadarConfig cfg = load_radar_preset("navtech_cts350x");
  const WaveformConfig& w = cfg.waveform;
  const RangeProcessor dsp(w, cfg.processing);
  const double fs_dbw = -102.0;
  const int near_bin = static_cast<int>(std::lround(8.0 / dsp.range_bin_m()));
  const int far_bin = static_cast<int>(std::lround(60.0 / dsp.range_bin_m()));
  auto delay = [&](int bin) { return 2.0 * bin * dsp.range_bin_m() / core::kSpeedOfLight_m_s; };
  const std::vector<RadarPath> both{{delay(near_bin), std::sqrt(std::pow(10.0, -6.2)), 0},
                                    {delay(far_bin), std::sqrt(std::pow(10.0, -14.0)), 0}};
  const std::vector<RadarPath> far{both[1]};
  const IfSynthesizer plain(w, cfg.synthesis);
  const IfSynthesizer hpf(w, cfg.synthesis, IfHighpassConfig{2, 100.0});
  auto far_bin_w = [&](const IfSynthesizer& s, const std::vector<RadarPath>& paths, bool clip,
                       int* clipped) {
    std::vector<cd> x(w.samples);
    s.synthesize(paths, x.data());
    if (clip) *clipped = clip_to_full_scale(x.data(), w.samples, fs_dbw);
    return bin_power_w(dsp, x, far_bin);
  };
  int clipped = 0;
  const double far_alone_w = far_bin_w(plain, far, false, &clipped);
  CHECK(10 * std::log10(far_bin_w(plain, both, true, &clipped) / far_alone_w) < -20.0);
  CHECK(clipped > w.samples);  // the near tone drives almost every I and Q sample into clipping

  const double far_filtered_w = far_bin_w(hpf, far, false, &clipped);
  const double x4 = std::pow(far_bin * dsp.range_bin_m() / 100.0, 4);  // (R / R_c)^4, R ~ 60 m
  CHECK(10 * std::log10(far_filtered_w / far_alone_w) ==
        Approx(10 * std::log10(x4 / (1 + x4))).margin(0.01));
  CHECK(10 * std::log10(far_bin_w(hpf, both, true, &clipped) / far_filtered_w) ==
        Approx(0.0).margin(0.1));
  CHECK(clipped == 0);
}

TEST_CASE("receiver_chain.if_highpass is strict", "[radar][if_highpass][preset]") {
  const auto ok = core::Json::parse(
      R"({"receiver_chain": {"if_highpass": {"order": 2, "corner_range_m": 40}}})");
  const RadarConfig c = load_radar_preset("navtech_cts350x", core::JsonView(ok, "ov.json"));
  CHECK(c.if_highpass.order == 2);
  CHECK(c.if_highpass.corner_range_m == 40.0);
  auto location = [](const char* text) {
    const auto j = core::Json::parse(text);
    try {
      load_radar_preset("navtech_cts350x", core::JsonView(j, "ov.json"));
    } catch (const InputError& e) {
      return e.location();
    }
    return std::string("no error");
  };
  CHECK(location(R"({"receiver_chain": {"if_highpass": {"order": 2, "corner_m": 40}}})") ==
        "/receiver_chain/if_highpass/corner_m");
  CHECK(location(R"({"receiver_chain": {"if_highpass": {"order": 3, "corner_range_m": 40}}})") ==
        "/receiver_chain/if_highpass/order");
  CHECK(location(R"({"receiver_chain": {"if_highpass": {"order": 1, "corner_range_m": -1}}})") ==
        "/receiver_chain/if_highpass/corner_range_m");
  CHECK(location(R"({"receiver_chain": {"if_highpass": {"order": 2, "corner_range_m": 40,
                     "front_end_noise_fraction": 1.5}}})") ==
        "/receiver_chain/if_highpass/front_end_noise_fraction");
  CHECK(location(R"({"receiver_chain": {"if_highpass": {"order": 2, "corner_range_m": 40,
                     "front_end_noise_fraction": "all"}}})") ==
        "/receiver_chain/if_highpass/front_end_noise_fraction");
  const auto split = core::Json::parse(R"({"receiver_chain": {"if_highpass": {"order": 2,
      "corner_range_m": 40, "front_end_noise_fraction": 0.25}}})");
  CHECK(load_radar_preset("navtech_cts350x", core::JsonView(split, "ov.json"))
            .if_highpass.front_end_noise_fraction == 0.25);
}

TEST_CASE("IF high-pass: front-end noise is shaped by |H|^2, the post-filter noise stays white",
          "[radar][if_highpass][noise]") {
  // Closed form: noise of power P per sample generated before the filter has PSD P / f_s, after
  // it P |H(f)|^2 / f_s, |H|^2 = x^4 / (1 + x^4) (order 2, x = f / f_c = R / R_c). A range bin of
  // the windowed, zero-padded FFT sees that PSD through its window kernel: E P[k] / E P_white[k]
  // = sum_m |H(f_m)|^2 |W_m(k)|^2 / sum_m |W_m(k)|^2 over the N DFT frequencies f_m = m f_s / N,
  // |W_m(k)| = |sum_n w[n] e^{j 2 pi n (m / N - k / K)}| (direct sum here, not the FFT). With a
  // front-end fraction phi the bin reads P_white[k] (phi ratio(k) + 1 - phi). Mean of 2000
  // records: each bin's power is exponential, so its mean has 2.2 % (0.1 dB) standard error;
  // tolerance 0.45 dB (4.5 sigma), at ranges whose ratio spans 5 to 50 dB.
  const RadarConfig cfg = load_radar_preset("navtech_cts350x");
  const WaveformConfig& w = cfg.waveform;
  const RangeProcessor dsp(w, cfg.processing);
  const int n = w.samples, k_fft = dsp.fft_size();
  const double p_w = 1e-12, r_c_m = 100.0;
  const std::vector<double> win = make_window(cfg.processing.window, n);
  auto ratio = [&](int k) {
    double num = 0, den = 0;
    for (int m = 0; m < n; ++m) {
      const int ms = m < (n + 1) / 2 ? m : m - n;
      cd acc(0, 0);
      for (int t = 0; t < n; ++t)
        acc += win[t] *
               std::polar(1.0, 2 * core::kPi * t *
                                   (static_cast<double>(ms) / n - static_cast<double>(k) / k_fft));
      const double x4 = std::pow(std::abs(ms * w.adc_rate_hz / n) /
                                     (2 * w.slope_hz_per_s() * r_c_m / core::kSpeedOfLight_m_s),
                                 4);
      num += x4 / (1 + x4) * std::norm(acc);
      den += std::norm(acc);
    }
    return num / den;
  };
  for (double phi : {1.0, 0.3}) {
    IfHighpassConfig hpf{2, r_c_m};
    hpf.front_end_noise_fraction = phi;
    std::vector<double> power(dsp.range_bins(), 0.0);
    std::vector<cd> x(n);
    const int records = 2000;
    for (int c = 0; c < records; ++c) {
      std::fill(x.begin(), x.end(), cd(0, 0));
      add_receiver_noise(x.data(), w, p_w, hpf, 11, 0, static_cast<uint32_t>(c), 0, 0);
      dsp.accumulate_power(x.data(), power.data());
    }
    for (double range_m : {7.0, 15.0, 30.0, 60.0, 95.0}) {
      const int k = static_cast<int>(std::lround(range_m / dsp.range_bin_m()));
      const double expect_w = dsp.noise_bin_power_w(p_w) * (phi * ratio(k) + 1.0 - phi);
      INFO("front-end fraction " << phi << ", range " << range_m << " m, bin " << k);
      CHECK(10 * std::log10(power[k] / records / expect_w) == Approx(0.0).margin(0.45));
    }
  }
  // Fraction 0 (the default) is the white post-filter noise of add_thermal_noise, bit for bit.
  std::vector<cd> a(n), b(n);
  add_receiver_noise(a.data(), w, p_w, IfHighpassConfig{2, r_c_m}, 3, 1, 2, 0, 1);
  add_thermal_noise(b.data(), n, p_w, 3, 1, 2, 0, 1);
  CHECK(a == b);
}
