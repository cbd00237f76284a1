#pragma once
// The CLI's command registry. Each cmd_*.cpp registers one command with a static Registrar; main
// builds the CLI11 app from the registry. Conventions for every command:
//   bhadyn COMMAND CASE [--json PATH|-] [--csv DIR] [--units oilfield|si]
// Exit codes (the table is in main.cpp's --help footer, README.md and docs/file-format.md): 0
// finished, 1 an output could not be written or an internal error, 2 bad input or usage, 3
// numerical failure (diagnostics printed), 130 interrupted by Ctrl-C with valid partial outputs
// (`simulate`).

#include <CLI/CLI.hpp>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bhadyn/model/study.hpp"
#include "bhadyn/model/units.hpp"
#include "bhadyn/study/analysis.hpp"

namespace bhadyn::app {

inline constexpr int kExitOk = 0;
inline constexpr int kExitOther = 1;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitNumerical = 3;
inline constexpr int kExitInterrupted = 130;  // 128 + SIGINT, the shell's convention

// Options shared by the commands that read a case file.
struct CommonOptions {
  std::string case_path;
  std::string json_path;  // "" = none, "-" = stdout
  std::string csv_dir;    // "" = none
  std::string units;      // "" = the case file's unit system
};

// Adds CASE, --json, --csv and --units to a subcommand.
void add_common_options(CLI::App& cmd, CommonOptions& opts, bool with_csv = true);

// Loads and validates the case (throws InputError), prints its warnings to stderr.
model::Study load_case(const CommonOptions& opts);

// The display unit system: --units if given, else the study's.
units::UnitSystem display_units(const CommonOptions& opts, const model::Study& study);

// Runs the analysis `name` of the registry (study::run) on a worker thread with a progress line on
// stderr (redrawn twice a second on a terminal once the run takes over a second, one line every
// 10 s in a log; none when `quiet`) and Ctrl-C as its Cancel: a cancelled run returns a Result
// with `cancelled` set (the command exits kExitInterrupted). Errors of the analysis (InputError)
// are rethrown on the calling thread.
study::Result run_with_progress(const std::string& name, const model::Study& study,
                                const study::Options& options, bool quiet);

// A run stopped by Ctrl-C before it had a result: says so on stderr, writes nothing, and returns
// kExitInterrupted.
int interrupted(const std::string& command);

// Writes `text` to the --json target ("-" = stdout), atomically for files.
void write_json_output(const CommonOptions& opts, const std::string& text);

// A command: `setup` adds its options to the subcommand and returns the function to run.
struct Command {
  std::string name;
  std::string description;
  int order = 100;  // position in --help (main job first)
  std::function<std::function<int()>(CLI::App&)> setup;
};

std::vector<Command>& command_registry();

struct Registrar {
  explicit Registrar(Command c) { command_registry().push_back(std::move(c)); }
};

}  // namespace bhadyn::app
