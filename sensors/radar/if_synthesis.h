// Deramped FMCW IF synthesis from propagation paths (docs/radar_model.md "FMCW deramped signal"):
// x[n] = sum_p a_p exp(j 2 pi (f0 tau_p + S tau_p t_n - S tau_p^2 / 2)), t_n = n / f_s.
// Direct summation (reference, O(P N)) and a non-uniform-FFT synthesis (O(P W + M log M)).
#pragma once

#include <complex>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "sensors/radar/waveform.h"
#include "sim/core/json_io.h"

namespace raysense::radar {

// One propagation path as the scattering engine hands it over, per azimuth step.
struct RadarPath {
  double delay_s = 0.0;                  // total Tx -> scene -> Rx delay tau_p
  std::complex<double> amplitude{0, 0};  // sqrt(W) at the receiver input, complex
  uint32_t rx_index = 0;                 // which receiver (RadarConfig::receivers)
};

enum class SynthesisMethod { kDirect, kGridded };

// IF high-pass filter between the mixer and the ADC (receiver_chain.if_highpass,
// docs/radar_model.md "IF high-pass"). In a deramped FMCW receiver the beat frequency is
// proportional to range (f_b = 2 R S / c), so a high-pass of order n attenuates a return at
// R < R_c by about 20 n log10(R_c / R) dB before the converter: the standard way FMCW front ends
// keep near returns from saturating the ADC (order 2 cancels a point target's R^-4 below the
// corner). Butterworth response, corner at the beat frequency of corner_range_m. Applied as the
// filter's steady-state response to each path's beat tone (the ADC samples after the filter has
// settled): the path's complex value times H(j f_b / f_c).
struct IfHighpassConfig {
  int order = 0;                // 0: no filter; 1 or 2
  double corner_range_m = 0.0;  // range whose beat frequency is the -3 dB corner
  // Share of the receiver's pass-band thermal noise (k T0 F f_s) generated before the filter (LNA /
  // mixer), which the filter shapes by |H(f)|^2 like the signal; the rest (IF amplifier / ADC)
  // enters after it, white. 0 (default): all noise after the filter.
  double front_end_noise_fraction = 0.0;
  bool enabled() const { return order > 0; }
  void check() const;  // InputError at "/key"
};

// H(j x) of the order-n Butterworth high-pass, x = f / f_c (n = 1: s / (s + 1); n = 2:
// s^2 / (s^2 + sqrt(2) s + 1)); 1 for n = 0.
std::complex<double> if_highpass_response(int order, double f_over_corner);
// The filter's response at the beat frequency of a path of this delay (x = f_b / f_c = c tau /
// (2 R_c)); 1 without a filter.
std::complex<double> if_highpass_gain(const IfHighpassConfig& hpf, double delay_s);

struct SynthesisConfig {
  SynthesisMethod method = SynthesisMethod::kGridded;
  int oversampling = 2;   // sigma: fine grid of M = sigma N beat-frequency cells
  int kernel_width = 12;  // W: grid cells each path spreads onto
  void check() const;     // InputError at "/key"
};

// {"method": "gridded"|"direct", "oversampling": 2, "kernel_width": 12}
SynthesisConfig parse_synthesis(const core::JsonView& v);

// The exact phase of path p at sample n, in cycles, reduced mod 1 in double precision before it
// becomes radians (f0 tau alone is ~1e5 cycles at 100 m and 77 GHz).
double if_phase_cycles(const WaveformConfig& w, double delay_s, int n);

// Adds every path's beat tone to x[0..N) by direct summation (all paths, rx_index ignored).
void synthesize_direct(const WaveformConfig& w, const std::vector<RadarPath>& paths,
                       std::complex<double>* x);

// Non-uniform FFT synthesis ("type-1" NUFFT with an exponential-of-semicircle kernel, Barnett,
// Magland & af Klinteberg, SIAM J. Sci. Comput. 41(5), 2019). Path p is a tone at
// nu_p = S tau_p N / f_s cycles per N samples. Each path's exact complex value c_p (its
// f0 tau - S tau^2/2 phase, computed in double) is spread onto a periodic grid of M = sigma N cells
// with the kernel phi, one backward FFT of size M gives the grid's tones, and dividing by the
// kernel's Fourier transform Phi(n'/M) undoes the spreading. Sub-cell delay is exact up to the
// kernel's aliasing error (~1e-(W-1) relative for sigma = 2). Immutable after construction;
// synthesize() is thread-safe.
class GriddedSynthesizer {
 public:
  // With an enabled `hpf`, every path's value carries the IF high-pass response (unit_value).
  GriddedSynthesizer(const WaveformConfig& w, int oversampling, int kernel_width,
                     const IfHighpassConfig& hpf = {});
  // Adds the paths' beat tones to x[0..N).
  void synthesize(const std::vector<RadarPath>& paths, std::complex<double>* x) const;
  int grid_size() const { return grid_size_; }
  int kernel_width() const { return width_; }

  // The steps of synthesize(), for callers that spread one path into several grids (a scanning
  // radar's path seen by several azimuth steps): the kernel weights depend only on the delay.
  // Unit-amplitude complex value of a path (its f0 tau - S tau^2/2 + nu/2 phase), times the IF
  // high-pass response at its beat frequency when there is one.
  std::complex<double> unit_value(double delay_s) const;
  // First grid cell (in [0, M)) and the W + 1 kernel weights of a path of this delay.
  int kernel_weights(double delay_s, double* weights) const;
  // grid[(m0 + j) mod M] += weights[j] c, j = 0..W.
  void spread(std::complex<double> c, int m0, const double* weights,
              std::complex<double>* grid) const;
  // Adds the grid's tones (deconvolved) to x[0..N); `tones` is M scratch cells.
  void finish(const std::complex<double>* grid, std::complex<double>* tones,
              std::complex<double>* x) const;

 private:
  // What depends only on (N, M, W), built once per process and shared (the Simpson quadrature
  // of Phi costs ~N x 4097 cos: tens of ms per scan if rebuilt per scan).
  struct Tables {
    std::vector<double> inv_phi_hat;  // 1 / Phi((n - N/2) / M) for n = 0..N-1
    // The kernel at grid offset j as a polynomial in the sub-cell position (Chebyshev fit, in
    // monomial form; FINUFFT's piecewise-polynomial kernel): coef[d * (W + 1) + j].
    int degree = 0;
    std::vector<double> coef;
  };
  static std::shared_ptr<const Tables> tables(int n, int grid_size, int width, double beta);

  WaveformConfig w_;
  int n_, grid_size_, width_;
  double beta_;
  IfHighpassConfig hpf_;
  std::shared_ptr<const Tables> tables_;
};

// Either method as the config says.
class IfSynthesizer {
 public:
  IfSynthesizer(const WaveformConfig& w, const SynthesisConfig& s,
                const IfHighpassConfig& hpf = {});
  void synthesize(const std::vector<RadarPath>& paths, std::complex<double>* x) const;

 private:
  WaveformConfig w_;
  SynthesisConfig s_;
  IfHighpassConfig hpf_;
  std::unique_ptr<GriddedSynthesizer> gridded_;
};

}  // namespace raysense::radar
