// Realism as rows of the validation report (check_realism.h).
#include "validation/check_realism.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "sim/core/error.h"

namespace raysense::validation {

namespace {

// The structure metrics: the simulated mean must lie within the real frames' spread.
const char* const kStructureMetrics[] = {
    "azimuth_profile_cv", "adjacent_column_corr", "grain_range_bins",
    "grain_azimuth_bins", "percent_above_150",    "bright_blobs",
};

const MetricComparison& find_row(const std::vector<MetricComparison>& rows,
                                 const std::string& name) {
  for (const MetricComparison& r : rows)
    if (r.name == name) return r;
  throw std::logic_error("realism metric " + name + " missing");  // a bug, not bad input
}

std::string range_text(const MetricSpread& s) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "real frames %.4g-%.4g", s.min, s.max);
  return buf;
}

}  // namespace

CheckReport check_realism(const std::string& real_dir, const std::string& sim_dir,
                          FrameRange real_frames, std::optional<FrameRange> fit_frames) {
  if (fit_frames && fit_frames->first <= real_frames.last &&
      real_frames.first <= fit_frames->last) {
    throw InputError("", "--realism-frames",
                     std::to_string(real_frames.first) + "-" + std::to_string(real_frames.last),
                     "frames outside the output-stage fit's " + std::to_string(fit_frames->first) +
                         "-" + std::to_string(fit_frames->last));
  }
  RealismRequest req;
  req.real_dir = real_dir;
  req.sim_dir = sim_dir;
  req.real_frames = real_frames;
  req.fit_output_stage = fit_frames.has_value();
  if (fit_frames) req.fit_frames = *fit_frames;
  const RealismReport rep = realism_report(req);

  CheckReport out;
  out.id = "realism";
  out.title = "Realism: simulated street vs real Navtech frames";
  out.method =
      "Structure metrics of validation/realism_metrics.h (azimuth-profile CV, adjacent-column "
      "correlation after a 21 x 21 high-pass, speckle grain, pixels above grey 150, bright "
      "blobs, background histogram, shadow level) of the simulated polar frames of " +
      sim_dir + " (" + std::to_string(rep.sim.frames.size()) + " frames) against real frames " +
      std::to_string(real_frames.first) + "-" + std::to_string(real_frames.last) + " of " +
      real_dir +
      (fit_frames ? ", after fitting the simulated run's output stage (offset and scale) on real "
                    "frames " +
                        std::to_string(fit_frames->first) + "-" + std::to_string(fit_frames->last) +
                        " (fitted " + std::to_string(rep.fit->scale_per_db) + " grey/dB, " +
                        std::to_string(rep.fit->offset_dbw) +
                        " dBW). The compared frames calibrate nothing, so no row passes by "
                        "construction"
                  : " with the run's own output stage (no fit)") +
      ". A structure metric holds when the "
      "simulated mean lies within the real frames' [min, max] (reference = the middle, "
      "tolerance = half the spread; +-30 % of a single real frame); issue 11's further limits: "
      "background median within +-4 grey of the real one, background zeros 0.5-8 %, no pixel "
      "above grey 200, shadowed-sector median at most 18 (real frames).";

  for (const char* name : kStructureMetrics) {
    const MetricComparison& c = find_row(rep.rows, name);
    double ref = 0.5 * (c.real.min + c.real.max), tol = 0.5 * (c.real.max - c.real.min);
    if (c.real.frames == 1) {
      ref = c.real.mean;
      tol = 0.3 * std::fabs(c.real.mean);
    }
    out.rows.push_back(
        within(std::string(name) + " (" + range_text(c.real) + ")", c.sim.mean, ref, tol, ""));
  }
  const MetricComparison& median = find_row(rep.rows, "background_median");
  out.rows.push_back(
      within("background median beyond 17 m", median.sim.mean, median.real.mean, 4.0, "grey"));
  const MetricComparison& zeros = find_row(rep.rows, "background_percent_zeros");
  out.rows.push_back(within("background zeros", zeros.sim.mean, 4.25, 3.75, "%"));
  const MetricComparison& max_grey = find_row(rep.rows, "max_grey");
  out.rows.push_back(
      at_most("largest grey value (max over frames)", max_grey.sim.max, 200.0, "grey"));
  const MetricComparison& dark = find_row(rep.rows, "dark_sector_median");
  out.rows.push_back(at_most("shadowed-sector median (10 % darkest 5 m x 10-column tiles)",
                             dark.sim.mean, 18.0, "grey"));

  // One plot: the range profile (median grey per 5 m block), simulated vs real mean.
  core::PlotSpec plot;
  plot.title = "Background range profile: simulated vs real frames " +
               std::to_string(real_frames.first) + "-" + std::to_string(real_frames.last);
  plot.x_label = "range (m)";
  plot.y_label = "median grey";
  core::PlotSeries sim_series{"simulated", {}, {}}, real_series{"real", {}, {}};
  for (const MetricComparison& c : rep.rows) {
    double a = 0, b = 0;
    if (std::sscanf(c.name.c_str(), "range_median_%lf_%lfm", &a, &b) != 2) continue;
    sim_series.x.push_back(0.5 * (a + b));
    sim_series.y.push_back(c.sim.mean);
    real_series.x.push_back(0.5 * (a + b));
    real_series.y.push_back(c.real.mean);
  }
  plot.series = {sim_series, real_series};
  out.plots.push_back({"realism_range_profile.png", false, plot, {}});
  return out;
}

}  // namespace raysense::validation
