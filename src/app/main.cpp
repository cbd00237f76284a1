// bhadyn: drillstring and BHA dynamics. The CLI entry; every command is in a cmd_*.cpp file.

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <string_view>

#include "bhadyn/io/atomic_file.hpp"
#include "bhadyn/model/error.hpp"
#include "bhadyn/study/distributed.hpp"
#include "commands.hpp"

namespace {

// The exit codes (commands.hpp), also in README.md and docs/file-format.md "Exit codes".
constexpr const char* kExitCodeTable =
    "Exit codes:\n"
    "  0    finished (read the verdict: a result may be 'outside the model's validity')\n"
    "  1    an output could not be written (disk full, no permission, --csv onto a file), an\n"
    "       MPI rank was lost during a sweep, or an internal error\n"
    "  2    bad input or usage: the case file (FILE: FIELD: what was expected), an option value,\n"
    "       an unknown command or option\n"
    "  3    numerical failure: the solver did not converge (status, last residual, hint; no\n"
    "       result numbers)\n"
    "  130  interrupted by Ctrl-C: simulate and sweep keep their outputs up to the last step /\n"
    "       the finished variants; forced, forced-map and torque-drag write nothing\n";

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j)
    row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

// A first argument that is neither an option nor a command: say so (before CLI11, which would
// print the main help for `bhadyn typo --help` and exit 0), with the closest command.
bool unknown_command(int argc, char** argv, const std::vector<bhadyn::app::Command>& commands) {
  if (argc < 2 || argv[1][0] == '-') return false;
  const std::string_view given = argv[1];
  std::string closest;
  std::size_t best = 4;  // suggest only within 3 edits
  for (const bhadyn::app::Command& c : commands) {
    if (c.name == given) return false;
    const std::size_t d = edit_distance(given, c.name);
    if (d < best) {
      best = d;
      closest = c.name;
    }
  }
  std::cerr << "error: unknown command '" << given << "'";
  if (!closest.empty()) std::cerr << " (did you mean '" << closest << "'?)";
  std::cerr << "; 'bhadyn --help' lists the commands\n";
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace bhadyn;
  CLI::App app{
      "bhadyn: drillstring and BHA dynamics (critical speeds, NATFREQ, buckling, snaking, 3D "
      "statics, "
      "modal, forced response)",
      "bhadyn"};
  app.set_version_flag("--version", std::string("bhadyn 0.1.0 (") +
                                        (study::mpi_built_in() ? "MPI built in" : "without MPI") +
                                        ")");
  app.require_subcommand(1);
  app.fallthrough(false);
  app.footer(kExitCodeTable);

  std::vector<app::Command>& commands = app::command_registry();
  std::stable_sort(commands.begin(), commands.end(),
                   [](const app::Command& a, const app::Command& b) { return a.order < b.order; });
  std::function<int()> to_run;
  std::vector<std::pair<CLI::App*, std::function<int()>>> runners;
  for (const app::Command& c : commands) {
    CLI::App* sub = app.add_subcommand(c.name, c.description);
    runners.emplace_back(sub, c.setup(*sub));
  }
  if (unknown_command(argc, argv, commands)) return app::kExitBadInput;

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? app::kExitOk : app::kExitBadInput;
  }

  try {
    for (auto& [sub, run] : runners) {
      if (sub->parsed()) return run();
    }
    std::cerr << app.help();
    return app::kExitBadInput;
  } catch (const io::WriteError& e) {  // before InputError, of which it is one
    std::cerr << "error: cannot write the output: " << e.what() << "\n";
    return app::kExitOther;
  } catch (const InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return app::kExitBadInput;
  } catch (const std::filesystem::filesystem_error& e) {  // --csv DIR onto a file, permissions
    std::cerr << "error: cannot write the output: " << e.path1().string() << ": "
              << e.code().message() << "\n";
    return app::kExitOther;
  } catch (const AssertionError& e) {
    std::cerr << e.what() << "\n";
    return app::kExitOther;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return app::kExitOther;
  }
}
