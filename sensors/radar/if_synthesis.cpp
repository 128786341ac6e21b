// IF synthesis: direct sum and exponential-of-semicircle NUFFT.
#include "sensors/radar/if_synthesis.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <tuple>

#include "sensors/radar/config_util.h"
#include "sensors/radar/fft_plan.h"
#include "sim/core/error.h"
#include "sim/core/units.h"

namespace raysense::radar {

void SynthesisConfig::check() const {
  if (oversampling < 2 || oversampling > 16) {
    throw InputError("", "/oversampling", std::to_string(oversampling),
                     "an integer in [2, 16] (the kernel design assumes sigma >= 2)");
  }
  if (kernel_width < 4 || kernel_width > 16) {
    throw InputError("", "/kernel_width", std::to_string(kernel_width), "an integer in [4, 16]");
  }
}

SynthesisConfig parse_synthesis(const core::JsonView& v) {
  detail::check_section_keys(v, {"method", "oversampling", "kernel_width"});
  SynthesisConfig s;
  const std::string m = v.string_or("method", "gridded");
  if (m == "gridded") {
    s.method = SynthesisMethod::kGridded;
  } else if (m == "direct") {
    s.method = SynthesisMethod::kDirect;
  } else {
    v.fail_at("method", "\"" + m + "\"", "\"gridded\" or \"direct\"");
  }
  s.oversampling = v.int_or("oversampling", 2);
  s.kernel_width = v.int_or("kernel_width", 12);
  try {
    s.check();
  } catch (const InputError& e) {
    throw e.with_prefix(v.file(), v.pointer());
  }
  return s;
}

namespace {

double frac(double x) { return x - std::floor(x); }

// exp(2 pi j cycles) with cycles already reduced to [0, 1).
std::complex<double> cis_cycles(double cycles) {
  const double a = 2.0 * core::kPi * cycles;
  return {std::cos(a), std::sin(a)};
}

}  // namespace

double if_phase_cycles(const WaveformConfig& w, double delay_s, int n) {
  const double s = w.slope_hz_per_s();
  const double t = n / w.adc_rate_hz;
  // Each term reduced separately keeps ~1e-11-cycle precision for delays up to microseconds.
  return frac(frac(w.f0_hz * delay_s) + frac(s * delay_s * t) - frac(0.5 * s * delay_s * delay_s));
}

void synthesize_direct(const WaveformConfig& w, const std::vector<RadarPath>& paths,
                       std::complex<double>* x) {
  for (const RadarPath& p : paths) {
    for (int n = 0; n < w.samples; ++n)
      x[n] += p.amplitude * cis_cycles(if_phase_cycles(w, p.delay_s, n));
  }
}

GriddedSynthesizer::GriddedSynthesizer(const WaveformConfig& w, int oversampling, int kernel_width,
                                       const IfHighpassConfig& hpf)
    : w_(w), n_(w.samples), grid_size_(oversampling * w.samples), width_(kernel_width), hpf_(hpf) {
  // beta = 0.97 pi W (1 - 1/(2 sigma)): Barnett et al. 2019 §4.3 (2.30 W at sigma = 2).
  beta_ = 0.97 * core::kPi * width_ * (1.0 - 0.5 / oversampling);
  tables_ = tables(n_, grid_size_, width_, beta_);
}

std::shared_ptr<const GriddedSynthesizer::Tables> GriddedSynthesizer::tables(int samples,
                                                                             int grid_size,
                                                                             int width,
                                                                             double beta) {
  static std::mutex mutex;
  static std::map<std::tuple<int, int, int>, std::shared_ptr<const Tables>> cache;
  const std::lock_guard<std::mutex> lock(mutex);
  auto& cached = cache[{samples, grid_size, width}];
  if (cached) return cached;
  auto t = std::make_shared<Tables>();
  // Phi(xi) = int phi(x) exp(2 pi j x xi) dx over |x| <= W/2, phi(x) = exp(beta (sqrt(1 - z^2) -
  // 1)), z = 2x/W. phi is even, so Phi = W/2 int_{-1}^{1} phi(z) cos(pi W z xi) dz; composite
  // Simpson with 4096 panels: the integrand is smooth with a few oscillations, far below 1e-13
  // error.
  const int panels = 4096;
  std::vector<double> nodes(panels + 1), weights(panels + 1), phi(panels + 1);
  for (int i = 0; i <= panels; ++i) {
    const double z = -1.0 + 2.0 * i / panels;
    nodes[i] = z;
    weights[i] = (i == 0 || i == panels) ? 1.0 : (i % 2 ? 4.0 : 2.0);
    phi[i] = std::exp(beta * (std::sqrt(std::max(0.0, 1.0 - z * z)) - 1.0));
  }
  const double h = 2.0 / panels;
  t->inv_phi_hat.resize(samples);
  for (int n = 0; n < samples; ++n) {
    const double xi = static_cast<double>(n - samples / 2) / grid_size;
    double sum = 0.0;
    for (int i = 0; i <= panels; ++i)
      sum += weights[i] * phi[i] * std::cos(core::kPi * width * nodes[i] * xi);
    t->inv_phi_hat[n] = 1.0 / (0.5 * width * sum * h / 3.0);
  }
  // Grid offset j of a path whose kernel starts t in [0, 1) cells after u - W/2 sees
  // phi(z_j), z_j = (t + j - W/2) / (W/2). Fit each j by Chebyshev interpolation in
  // x = 2t - 1 (degree W + 4 puts the fit error below the kernel's own ~1e-(W-1)), then convert
  // to monomials for a Horner evaluation vectorised over j.
  t->degree = width + 4;
  const int degree = t->degree;
  const int stride = width + 1, nodes_n = degree + 1;
  t->coef.assign(static_cast<std::size_t>(nodes_n) * stride, 0.0);
  // Monomial coefficients of the Chebyshev polynomials T_0..T_degree.
  std::vector<std::vector<double>> cheb(nodes_n, std::vector<double>(nodes_n, 0.0));
  cheb[0][0] = 1.0;
  if (degree >= 1) cheb[1][1] = 1.0;
  for (int k = 2; k <= degree; ++k)
    for (int d = 0; d <= k; ++d)
      cheb[k][d] = (d > 0 ? 2.0 * cheb[k - 1][d - 1] : 0.0) - cheb[k - 2][d];
  const double half_w = 0.5 * width;
  for (int j = 0; j < stride; ++j) {
    std::vector<double> f(nodes_n), xs(nodes_n);
    for (int i = 0; i < nodes_n; ++i) {
      xs[i] = std::cos(core::kPi * (i + 0.5) / nodes_n);
      const double z = (0.5 * (xs[i] + 1.0) + j - half_w) / half_w;
      f[i] = std::abs(z) <= 1.0 ? std::exp(beta * (std::sqrt(1.0 - z * z) - 1.0)) : 0.0;
    }
    for (int k = 0; k <= degree; ++k) {
      double a = 0.0;
      for (int i = 0; i < nodes_n; ++i) a += f[i] * std::cos(k * core::kPi * (i + 0.5) / nodes_n);
      a *= (k == 0 ? 1.0 : 2.0) / nodes_n;
      for (int d = 0; d <= k; ++d) t->coef[d * stride + j] += a * cheb[k][d];
    }
  }
  cached = t;
  return cached;
}

std::complex<double> GriddedSynthesizer::unit_value(double tau) const {
  const double s = w_.slope_hz_per_s();
  // x[n] = sum c e^{2 pi j nu (n' + N/2)/N}, n' = n - N/2 centred so |n'/M| <= 1/(2 sigma): the
  // N/2 shift is the extra e^{j pi nu} factor (reduced mod 1 cycle).
  const double nu = s * tau * n_ / w_.adc_rate_hz;
  const std::complex<double> u =
      cis_cycles(frac(frac(w_.f0_hz * tau) - frac(0.5 * s * tau * tau) + frac(0.5 * nu)));
  return hpf_.enabled() ? u * if_highpass_gain(hpf_, tau) : u;
}

int GriddedSynthesizer::kernel_weights(double tau, double* weights) const {
  // Beat frequency in cycles per N samples (f_b N / f_s); position on the fine grid, periodic.
  const double nu = w_.slope_hz_per_s() * tau * n_ / w_.adc_rate_hz;
  double u = static_cast<double>(grid_size_) / n_ * nu;
  u -= grid_size_ * std::floor(u / grid_size_);
  const double start = u - 0.5 * width_;
  const double m0 = std::ceil(start);
  const double x = 2.0 * (m0 - start) - 1.0;  // sub-cell position in [-1, 1)
  const int stride = width_ + 1;
  const double* coef = tables_->coef.data();
  const int degree = tables_->degree;
  // Horner over all offsets at once in a local array (no aliasing with `weights`, so the
  // j loop vectorises).
  double acc[17];  // W + 1 <= 17 (SynthesisConfig::check)
  for (int j = 0; j < stride; ++j) acc[j] = coef[degree * stride + j];
  for (int d = degree - 1; d >= 0; --d) {
    const double* c = coef + d * stride;
    for (int j = 0; j < stride; ++j) acc[j] = acc[j] * x + c[j];
  }
  std::copy(acc, acc + stride, weights);
  long m = static_cast<long>(m0) % grid_size_;
  if (m < 0) m += grid_size_;
  return static_cast<int>(m);
}

void GriddedSynthesizer::spread(std::complex<double> c, int m0, const double* weights,
                                std::complex<double>* grid) const {
  if (m0 + width_ < grid_size_) {
    for (int j = 0; j <= width_; ++j) grid[m0 + j] += weights[j] * c;
  } else {
    for (int j = 0; j <= width_; ++j) grid[(m0 + j) % grid_size_] += weights[j] * c;
  }
}

void GriddedSynthesizer::finish(const std::complex<double>* grid, std::complex<double>* tones,
                                std::complex<double>* x) const {
  // tones[k] = sum_m grid[m] e^{+2 pi j m k / M}; tone n' sits at k = n' mod M.
  FftPlan::get(grid_size_, FftPlan::Direction::kBackward)->execute(grid, tones);
  for (int n = 0; n < n_; ++n) {
    long k = n - n_ / 2;
    if (k < 0) k += grid_size_;
    x[n] += tones[k] * tables_->inv_phi_hat[n];
  }
}

void GriddedSynthesizer::synthesize(const std::vector<RadarPath>& paths,
                                    std::complex<double>* x) const {
  if (paths.empty()) return;
  // Reused per thread: no allocation (and page faults) per call in the per-azimuth loops.
  thread_local std::vector<std::complex<double>> grid, tones;
  thread_local std::vector<double> weights;
  grid.assign(grid_size_, {0.0, 0.0});
  tones.resize(grid_size_);
  weights.resize(width_ + 1);
  for (const RadarPath& p : paths) {
    const int m0 = kernel_weights(p.delay_s, weights.data());
    spread(p.amplitude * unit_value(p.delay_s), m0, weights.data(), grid.data());
  }
  finish(grid.data(), tones.data(), x);
}

IfSynthesizer::IfSynthesizer(const WaveformConfig& w, const SynthesisConfig& s,
                             const IfHighpassConfig& hpf)
    : w_(w), s_(s), hpf_(hpf) {
  if (s.method == SynthesisMethod::kGridded) {
    gridded_ = std::make_unique<GriddedSynthesizer>(w, s.oversampling, s.kernel_width, hpf);
  }
}

void IfSynthesizer::synthesize(const std::vector<RadarPath>& paths, std::complex<double>* x) const {
  if (gridded_) {
    gridded_->synthesize(paths, x);
  } else if (hpf_.enabled()) {
    std::vector<RadarPath> filtered = paths;
    for (RadarPath& p : filtered) p.amplitude *= if_highpass_gain(hpf_, p.delay_s);
    synthesize_direct(w_, filtered, x);
  } else {
    synthesize_direct(w_, paths, x);
  }
}

void IfHighpassConfig::check() const {
  if (order != 0 && order != 1 && order != 2) {
    throw InputError("", "/order", std::to_string(order), "1 or 2 (Butterworth order)");
  }
  if (order > 0 && !(corner_range_m > 0.0 && corner_range_m < 1e5)) {
    throw InputError("", "/corner_range_m", core::Json(corner_range_m).dump(),
                     "a corner range in (0, 1e5) m");
  }
  if (!(front_end_noise_fraction >= 0.0 && front_end_noise_fraction <= 1.0)) {
    throw InputError("", "/front_end_noise_fraction", core::Json(front_end_noise_fraction).dump(),
                     "a fraction of the thermal noise in [0, 1]");
  }
}

std::complex<double> if_highpass_response(int order, double f_over_corner) {
  const std::complex<double> s(0.0, f_over_corner);
  if (order == 1) return s / (s + 1.0);
  if (order == 2) return s * s / (s * s + std::sqrt(2.0) * s + 1.0);
  return 1.0;
}

std::complex<double> if_highpass_gain(const IfHighpassConfig& hpf, double delay_s) {
  if (!hpf.enabled()) return 1.0;
  // f_b / f_c = (S tau) / (2 S R_c / c) = c tau / (2 R_c).
  return if_highpass_response(hpf.order,
                              core::kSpeedOfLight_m_s * delay_s / (2.0 * hpf.corner_range_m));
}

}  // namespace raysense::radar
