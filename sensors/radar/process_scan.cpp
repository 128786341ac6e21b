// Scan processing over azimuths.
#include "sensors/radar/process_scan.h"

#include <cmath>

#include "sensors/radar/clutter_floor.h"
#include "sensors/radar/if_impairments.h"
#include "sensors/radar/range_processing.h"
#include "sim/core/error.h"
#include "sim/core/parallel.h"
#include "sim/core/units.h"

namespace raysense::radar {

RadarFrame process_scan(const RadarConfig& cfg,
                        const std::vector<std::vector<RadarPath>>& paths_per_azimuth, uint64_t seed,
                        uint64_t frame_index, const ScanOptions& options) {
  const int az_count = cfg.scan.azimuth_count;
  const int rx_count = static_cast<int>(cfg.receivers.size());
  if (!paths_per_azimuth.empty() && static_cast<int>(paths_per_azimuth.size()) != az_count) {
    throw InputError("", "paths_per_azimuth", std::to_string(paths_per_azimuth.size()) + " lists",
                     std::to_string(az_count) + " (one per azimuth step) or none");
  }
  for (std::size_t a = 0; a < paths_per_azimuth.size(); ++a) {
    for (const RadarPath& p : paths_per_azimuth[a]) {
      if (p.rx_index >= static_cast<uint32_t>(rx_count) || !std::isfinite(p.delay_s) ||
          p.delay_s < 0.0) {
        throw InputError("", "paths_per_azimuth/" + std::to_string(a),
                         "a path with rx_index " + std::to_string(p.rx_index) + ", delay " +
                             core::Json(p.delay_s).dump() + " s",
                         "rx_index < " + std::to_string(rx_count) + " and a finite delay >= 0");
      }
    }
  }

  if (options.scene_if && options.scene_if->size() !=
                              static_cast<std::size_t>(az_count) * rx_count * cfg.waveform.samples)
    throw InputError("", "scene_if", std::to_string(options.scene_if->size()) + " samples",
                     "azimuths x receivers x samples");
  const WaveformConfig& w = cfg.waveform;
  const RangeProcessor dsp(w, cfg.processing);
  // Scene returns and the clutter texture pass the IF high-pass; the leakage does not (its
  // coupling is calibrated on the displayed ring, i.e. as it reaches the ADC: navtech preset).
  const IfSynthesizer synth(w, cfg.synthesis, cfg.if_highpass);
  const IfSynthesizer leak_synth(w, cfg.synthesis);
  const bool hpf_on = cfg.if_highpass.enabled();
  const int n = w.samples, bins = dsp.range_bins(), chirps = w.chirps_per_azimuth;
  const double noise_w = cfg.noise_power_per_sample_w();
  const double noise_bin_w = dsp.noise_bin_power_w(noise_w);
  const double loss_amp = core::db_to_amplitude(-cfg.system_loss_db);

  RadarFrame f;
  f.frame_index = frame_index;
  f.azimuth_count = az_count;
  f.range_bins = bins;
  f.range_bin_m = dsp.range_bin_m();
  f.samples = n;
  f.chirps_per_azimuth = chirps;
  for (int a = 0; a < az_count; ++a) {
    f.azimuth_rad.push_back(cfg.scan.azimuth_rad(a));
    f.azimuth_time_s.push_back(cfg.scan.acquisition_time_s(frame_index, a));
  }
  for (int r = 0; r < rx_count; ++r) {
    f.power_w.emplace_back(bins, az_count, CV_32F, cv::Scalar(0));
    f.polar_u8.emplace_back(bins, az_count, CV_8U, cv::Scalar(0));
  }
  if (options.keep_raw_if)
    f.raw_if.assign(static_cast<std::size_t>(rx_count) * az_count * chirps * n, {});

  core::parallel_for_chunks(az_count, 4, [&](std::size_t begin, std::size_t end) {
    std::vector<std::complex<double>> scene_if(n), x(n);
    std::vector<double> power(bins);
    std::vector<uint8_t> grey(bins);
    for (std::size_t a = begin; a < end; ++a) {
      const uint32_t az = static_cast<uint32_t>(a);
      for (int r = 0; r < rx_count; ++r) {
        // Scene paths and leakage are the same for every chirp of the step: synthesise once.
        std::vector<RadarPath> paths = leakage_paths(cfg.leakage, cfg.tx_power_w, seed, frame_index,
                                                     az, static_cast<uint32_t>(r));
        std::vector<RadarPath> leakage;
        if (hpf_on) leakage.swap(paths);
        if (!paths_per_azimuth.empty()) {
          for (const RadarPath& p : paths_per_azimuth[a]) {
            if (p.rx_index != static_cast<uint32_t>(r)) continue;
            paths.push_back({p.delay_s, p.amplitude * loss_amp, p.rx_index});
          }
        }
        std::fill(scene_if.begin(), scene_if.end(), std::complex<double>(0.0, 0.0));
        if (options.scene_if) {
          const std::complex<double>* pre =
              options.scene_if->data() + (static_cast<std::size_t>(a) * rx_count + r) * n;
          std::copy(pre, pre + n, scene_if.begin());
        }
        if (hpf_on) leak_synth.synthesize(leakage, scene_if.data());
        synth.synthesize(paths, scene_if.data());
        std::fill(power.begin(), power.end(), 0.0);
        for (int c = 0; c < chirps; ++c) {
          x = scene_if;
          if (cfg.background_clutter.enabled) {
            synth.synthesize(
                clutter_floor_paths(cfg.background_clutter, w, noise_bin_w, dsp.enbw_bins(), seed,
                                    frame_index, az, static_cast<uint32_t>(r),
                                    static_cast<uint32_t>(c)),
                x.data());
          }
          add_receiver_noise(x.data(), w, noise_w, cfg.if_highpass, seed, frame_index, az,
                             static_cast<uint32_t>(r), static_cast<uint32_t>(c));
          if (cfg.adc_saturates()) clip_to_full_scale(x.data(), n, cfg.adc_full_scale_dbw);
          if (options.keep_raw_if) {
            std::complex<float>* dst =
                f.raw_if.data() + ((static_cast<std::size_t>(r) * az_count + a) * chirps + c) * n;
            for (int i = 0; i < n; ++i) dst[i] = std::complex<float>(x[i]);
          }
          dsp.accumulate_power(x.data(), power.data());
        }
        for (double& p : power) p /= chirps;  // incoherent average of the chirps (looks)
        cfg.output.apply(power.data(), bins, dsp.range_bin_m(), grey.data());
        for (int k = 0; k < bins; ++k) {
          f.power_w[r].at<float>(k, static_cast<int>(a)) = static_cast<float>(power[k]);
          f.polar_u8[r].at<uint8_t>(k, static_cast<int>(a)) = grey[k];
        }
      }
    }
  });
  return f;
}

}  // namespace raysense::radar
