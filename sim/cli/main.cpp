// The raysense executable: argument parsing and error mapping only; work happens in the
// library folders. Exit codes: 0 ok, 2 bad input (InputError or bad flags), 1 runtime failure.
#include <cstdio>
#include <exception>

#include "sim/cli/cli_checks.h"
#include "sim/cli/commands.h"
#include "sim/cli/learn_dispatch.h"
#include "sim/core/error.h"
#include "sim/core/progress.h"
#include "sim/core/run_meta.h"

#ifdef RAYSENSE_LEARN_DISPATCH
// `train`, `predict` and `detect --model` (not `train svm` / `predict --svm`) need LibTorch, which
// takes ~0.3-1 s to load: they run in the sibling executable raysense-learn (same arguments), so
// every other command (and the classical `detect`) starts without it.
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstring>
#include <string>
namespace {
int exec_learn(char** argv) {
  char self[PATH_MAX];
  const ssize_t len = readlink("/proc/self/exe", self, sizeof self - 1);
  std::string learn = len > 0 ? std::string(self, std::size_t(len)) : std::string(argv[0]);
  learn = learn.substr(0, learn.rfind('/') + 1) + "raysense-learn";
  execv(learn.c_str(), argv);  // returns only on failure
  std::fprintf(stderr, "error: %s: found %s, expected the learning executable next to raysense\n",
               learn.c_str(), std::strerror(errno));
  return 1;
}
}  // namespace
#endif

namespace raysense::cli {
GlobalOptions& global_options() {
  static GlobalOptions g;
  return g;
}
}  // namespace raysense::cli

int main(int argc, char** argv) {
  using namespace raysense;
#if defined(RAYSENSE_LEARN_DISPATCH)
  if (!cli::learning_command(argc, argv).empty()) return exec_learn(argv);
#elif defined(RAYSENSE_HAVE_RECOGNITION) && !defined(RAYSENSE_LEARN_EXE)
  // Without LibTorch the learning commands' options are not registered: say why, not "unknown
  // option --data".
  if (const std::string learn = cli::learning_command(argc, argv); !learn.empty()) {
    std::fprintf(stderr, "error: %s\n", cli::without_torch_error(learn).what());
    return 2;
  }
#endif
  core::set_command_line(argc, argv);
  CLI::App app{"raysense: physics-based FMCW radar and polarised LWIR sensor simulator"};
  app.set_version_flag("--version", core::tool_version());
  app.require_subcommand(1);
  auto& g = cli::global_options();
  // Global flags are accepted anywhere, also after the subcommand (subcommands inherit this).
  app.fallthrough();
  app.add_option("-j,--threads", g.threads, "worker threads (0 = all cores)")
      ->check(cli::integer_in(0, 1024));
  app.add_flag("-q,--quiet", g.quiet, "no progress output");
  app.parse_complete_callback([&] { core::Progress::set_global_quiet(g.quiet); });

  cli::add_scene_commands(app);
  cli::add_render_command(app);
  cli::add_rcs_command(app);
  cli::add_bench_command(app);
  cli::add_dataset_command(app);
  cli::add_sweep_command(app);
#ifdef RAYSENSE_HAVE_VALIDATION
  cli::add_radio_check_command(app);
#endif
#ifdef RAYSENSE_HAVE_ATTEN
  cli::add_atten_command(app);
#endif
#ifdef RAYSENSE_HAVE_RECOGNITION
  cli::add_recognition_commands(app);
#endif
#ifdef RAYSENSE_HAVE_VALIDATION
  cli::add_validate_command(app);
#endif

  // CLI11 reports an unknown first word only as "a subcommand is required": name it.
  if (argc > 1 && argv[1][0] != '-') {
    bool known = false;
    std::string names, closest;
    std::size_t closest_d = std::string::npos;
    for (const auto* sub : app.get_subcommands({})) {
      known = known || sub->get_name() == argv[1];
      names += (names.empty() ? "" : ", ") + sub->get_name();
      const std::size_t d = cli::edit_distance(argv[1], sub->get_name());
      if (d < closest_d) closest_d = d, closest = sub->get_name();
    }
    if (!known) {
      const std::string hint = closest_d <= 2 ? " (did you mean " + closest + "?)" : "";
      std::fprintf(stderr, "error: found unknown command \"%.60s\", expected one of: %s%s\n",
                   argv[1], names.c_str(), hint.c_str());
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "error: %s\nrun 'raysense --help' or '<command> --help' for usage\n",
                 cli::describe_parse_error(app, e).c_str());
    return 2;
  } catch (const InputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    // Anything else is a runtime or internal failure, never the user's input: exit 1.
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  } catch (...) {
    std::fprintf(stderr, "error: internal failure (unknown exception)\n");
    return 1;
  }
  return 0;
}
