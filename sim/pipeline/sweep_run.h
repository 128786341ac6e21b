// `raysense sweep CONFIG -o DIR [--shard K/N]` and `raysense sweep merge SHARD_DIR... -o DIR`.
// Output folder:
//   results.csv        one row per point, measure and quantity (and x, e.g. range, for curves):
//                      point,<axis labels...>,measure,quantity,x_name,x,value,unit
//   meta.json          config, seed, axes, every point's values, shard, format, tool version
//                      (no wall time: shards merge into the bytes of one run; shards of other
//                      builds merge too, compared by output_identity, dataset_run.h)
//   plots/*.png        one line plot per measure and quantity (sweep_plots.h)
//   raysense_run.json  the run record (status, command line, wall time)
// The whole config and every point's scene and sensor are checked before the folder is touched.
#pragma once

#include <string>
#include <vector>

#include "sim/pipeline/dataset_run.h"
#include "sim/pipeline/sweep_measures.h"

namespace raysense::pipeline {

struct SweepRunOptions {
  std::string config_file, out_dir;
  ShardSpec shard;
  bool overwrite = false;
  bool quiet = false;
};

struct SweepRunResult {
  std::size_t points_total = 0, points_run = 0, rows = 0;
  double wall_time_s = 0;
};

SweepRunResult run_sweep(const SweepRunOptions& options);
SweepRunResult merge_sweep_shards(const std::vector<std::string>& shard_dirs,
                                  const std::string& out_dir, bool overwrite, bool quiet);

// The CSV of results.csv and its reader (round trip); `labels` are the axis columns.
std::string results_csv(const std::vector<std::string>& labels,
                        const std::vector<std::vector<core::Json>>& point_values,
                        const std::vector<SweepRow>& rows);
std::vector<SweepRow> read_results_csv(const std::string& path, std::size_t axis_count);

}  // namespace raysense::pipeline
