// `raysense radio-check` as one crash-safe run (radio_check.h).
#include <chrono>
#include <filesystem>

#include "sim/core/atomic_file.h"
#include "sim/core/error.h"
#include "sim/core/json_io.h"
#include "sim/core/run_meta.h"
#include "sim/pipeline/dataset_run.h"
#include "sim/pipeline/output_folder.h"
#include "validation/radio_check.h"

namespace raysense::validation {
namespace fs = std::filesystem;

namespace {
const char* kRenders = "renders";

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Report files of an earlier check in dir (everything but renders/).
std::vector<fs::path> earlier_report(const std::string& dir) {
  std::vector<fs::path> v;
  std::error_code ec;
  for (const char* name :
       {"radio_check.csv", "radio_check_pairs.csv", "range_law_fit.csv", "range_law_points.csv",
        "summary.md", "msad_vs_range.png", "ssim_vs_range.png", "range_law.png"})
    if (fs::exists(fs::path(dir) / name, ec)) v.push_back(fs::path(dir) / name);
  return v;
}

// renders/ of another config or dataset format cannot be resumed: with --overwrite it goes.
// Renders of another build of the same config are kept (run_dataset resumes them).
void drop_foreign_renders(const std::string& dir, const core::Json& turntable) {
  const fs::path renders = fs::path(dir) / kRenders, meta = renders / "meta.json";
  std::error_code ec;
  if (!fs::exists(renders, ec)) return;
  bool same = false;
  if (fs::exists(meta, ec)) {
    const core::Json m = core::Json::parse(core::read_file(meta.string()), nullptr, false);
    same = m.is_object() && m.value("config", core::Json()) == turntable &&
           m.value("format", core::Json()) == pipeline::kDatasetFormat;
  }
  if (!same) fs::remove_all(renders, ec);
  if (ec) throw RuntimeError("cannot remove " + renders.string() + ": " + ec.message());
}
}  // namespace

RadioCheckRunStats run_radio_check(const RadioCheckRunOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  const RadioCheckConfig cfg = load_radio_check_config(opt.config_file);
  const auto earlier = earlier_report(opt.out_dir);
  if (!earlier.empty() && !opt.overwrite)
    throw InputError("", "-o",
                     "'" + opt.out_dir + "' already holds a radio-check report (" +
                         earlier.front().filename().string() + ")",
                     "a new or empty folder, or --overwrite to replace it");
  pipeline::prepare_output_folder(opt.out_dir, opt.overwrite);
  if (opt.overwrite) {
    std::error_code ec;
    for (const auto& p : earlier) fs::remove(p, ec);
    drop_foreign_renders(opt.out_dir, cfg.turntable);
  }
  core::Json record_cfg = cfg.turntable;
  record_cfg["source_range_m"] = cfg.source_range_m;
  record_cfg["target_ranges_m"] = cfg.target_ranges_m;
  record_cfg["threshold_grey"] = cfg.threshold_grey;
  record_cfg["object_window_m"] = cfg.object_window_m;
  record_cfg["speckle_sigma2"] = cfg.speckle_sigma2;
  pipeline::RunRecord record(opt.out_dir, record_cfg, cfg.seed);

  RadioCheckRunStats st;
  const RenderSet renders = render_radio_check_set(cfg, opt.out_dir + "/" + kRenders, opt.quiet);
  st.render_time_s = seconds_since(t0);
  const auto t1 = std::chrono::steady_clock::now();
  st.result = analyse_radio_check(cfg, renders);
  write_radio_check_report(cfg, st.result, opt.out_dir, opt.command_line, st.render_time_s);
  st.analysis_time_s = seconds_since(t1);
  record.complete({{"rows", st.result.rows.size()},
                   {"pairs", st.result.pairs.size()},
                   {"render_time_s", st.render_time_s},
                   {"analysis_time_s", st.analysis_time_s}},
                  seconds_since(t0));
  return st;
}

}  // namespace raysense::validation
