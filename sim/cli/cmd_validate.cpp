// `raysense validate [--quick] [-o DIR] [--only ID,...]`: runs the physics checks of validation/
// (the same functions the tests assert on), prints a table, writes DIR/report.md with plots and
// DIR/report.json, and exits 1 when a check fails. `raysense validate realism ...` is a
// subcommand from cmd_validate_realism.cpp when the build has it.
#include <chrono>
#include <cstdio>
#include <memory>
#include <sstream>

#include "sim/cli/cli_checks.h"
#include "sim/cli/commands.h"
#include "sim/core/error.h"
#include "sim/core/parallel.h"
#include "sim/core/progress.h"
#include "sim/core/run_meta.h"
#include "sim/pipeline/output_folder.h"
#include "validation/check.h"
#include "validation/check_realism.h"
#include "validation/report.h"

namespace raysense::cli {
namespace {

struct ValidateArgs {
  bool quick = false, overwrite = false;
  std::string out = "validation_report";
  std::string only;  // comma-separated check ids; empty: all
  // Optional realism rows: a real RADIATE sequence, a simulated one, the real frames compared.
  std::string realism_real, realism_sim, realism_frames = "6-9";
};

// Non-zero exit without an error message of its own (the table says what failed).
struct ChecksFailed : std::runtime_error {
  using std::runtime_error::runtime_error;
};

std::vector<std::string> selected_ids(const std::string& only) {
  std::vector<std::string> ids;
  if (only.empty()) {
    for (const auto& c : validation::all_checks()) ids.push_back(c.id);
    return ids;
  }
  std::stringstream ss(only);
  std::string id;
  while (std::getline(ss, id, ',')) {
    bool known = false;
    std::string names;
    for (const auto& c : validation::all_checks()) {
      known = known || c.id == id;
      names += (names.empty() ? "" : ", ") + c.id;
    }
    if (!known) throw InputError("", "--only", "\"" + id + "\"", "check ids among " + names);
    ids.push_back(id);
  }
  return ids;
}

void run_validate(const ValidateArgs& a) {
  const std::vector<std::string> ids = selected_ids(a.only);  // bad input before any output
  const bool realism = !a.realism_real.empty() || !a.realism_sim.empty();
  validation::FrameRange realism_frames;
  if (realism) {
    if (a.realism_real.empty())
      throw InputError("", "--realism-real", "nothing", "a real RADIATE folder with --realism-sim");
    if (a.realism_sim.empty())
      throw InputError("", "--realism-sim", "nothing",
                       "a simulated RADIATE folder with --realism-real");
    realism_frames = validation::parse_frame_range(a.realism_frames, "--realism-frames");
    if (realism_frames.first <= 5)
      throw InputError("", "--realism-frames", a.realism_frames,
                       "frames after 5 (frames 1-5 calibrate the output stage)");
    validation::load_polar_sequence(a.realism_real, realism_frames, "--realism-frames");
    validation::load_polar_sequence(a.realism_sim, std::nullopt, "");
  }
  check_output_dir("--output", a.out);
  pipeline::prepare_output_folder(a.out, a.overwrite);
  const validation::Effort effort =
      a.quick ? validation::Effort::kQuick : validation::Effort::kFull;
  core::ThreadScope threads(global_options().threads);
  pipeline::RunRecord record(a.out,
                             {{"command", "validate"},
                              {"quick", a.quick},
                              {"only", a.only},
                              {"realism_real", a.realism_real},
                              {"realism_sim", a.realism_sim},
                              {"realism_frames", a.realism_frames}},
                             0);
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<validation::CheckReport> reports;
  int failed = 0;
  for (const std::string& id : ids) {
    if (!global_options().quiet) std::fprintf(stderr, "validate: %s ...\n", id.c_str());
    reports.push_back(validation::run_check(id, effort));
    failed += !reports.back().pass();
    if (!global_options().quiet)
      std::fprintf(stderr, "validate: %s %s (%.1f s)\n", id.c_str(),
                   reports.back().pass() ? "pass" : "FAIL", reports.back().seconds);
  }
  if (realism) {
    if (!global_options().quiet) std::fprintf(stderr, "validate: realism ...\n");
    const auto t_realism = std::chrono::steady_clock::now();
    reports.push_back(validation::check_realism(a.realism_real, a.realism_sim, realism_frames));
    reports.back().seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t_realism).count();
    failed += !reports.back().pass();
    if (!global_options().quiet)
      std::fprintf(stderr, "validate: realism %s (%.1f s)\n",
                   reports.back().pass() ? "pass" : "FAIL", reports.back().seconds);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  validation::write_report(a.out, reports, effort, wall, core::command_line());
  std::fputs(validation::format_table(reports).c_str(), stdout);
  std::printf("%d of %zu checks pass (%s, %.1f s); report: %s/report.md\n",
              int(reports.size()) - failed, reports.size(), a.quick ? "quick" : "full", wall,
              a.out.c_str());
  record.complete({{"checks", reports.size()}, {"failed", failed}}, wall);
  if (failed) throw ChecksFailed(std::to_string(failed) + " validation check(s) failed");
}

}  // namespace

void add_validate_command(CLI::App& app) {
  auto a = std::make_shared<ValidateArgs>();
  CLI::App* cmd = app.add_subcommand(
      "validate",
      "physics checks (canonical RCS, radar chain, ITU-R, Planck, Fresnel, Kirchhoff, NETD) as a "
      "report; exit 1 if one fails");
  cmd->add_flag("--quick", a->quick, "fewer aspects, frequencies and frames (CI)");
  cmd->add_option("-o,--output", a->out, "report folder (report.md, report.json, plots/)")
      ->capture_default_str();
  cmd->add_flag("--overwrite", a->overwrite, "replace an earlier report in the folder");
  cmd->add_option("--only", a->only, "comma-separated check ids (default: all)");
  cmd->add_option("--realism-real", a->realism_real,
                  "real RADIATE sequence: adds the realism rows (with --realism-sim)");
  cmd->add_option(
      "--realism-sim", a->realism_sim,
      "simulated RADIATE sequence (raysense render --sensor radar) for the realism rows");
  cmd->add_option("--realism-frames", a->realism_frames,
                  "real frames compared, FIRST-LAST (not the output stage's calibration frames)")
      ->capture_default_str();
#ifdef RAYSENSE_HAVE_VALIDATE_REALISM
  add_validate_realism(*cmd);
  cmd->require_subcommand(0, 1);
#endif
  // With a subcommand (validate realism ...) that one runs instead of the report.
  cmd->callback([a, cmd] {
    if (!cmd->get_subcommands().empty()) return;
    run_validate(*a);
  });
}

}  // namespace raysense::cli
