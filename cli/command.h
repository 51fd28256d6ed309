#pragma once
// The btfx command line: one file per subcommand (cmd_<name>.cpp). Each add<Name>Command adds its CLI11
// subcommand with its options and --help, and returns what runs it once the line is parsed.
// Exit codes: 0 success, 1 runtime failure (no Vulkan device, a full disk), 2 bad usage or bad input.
// A run function reports failure by throwing btfx::Failure; main() prints it and picks the exit code.
#include <functional>
#include <vector>

#include <CLI/CLI.hpp>

#include "base/error.h"

namespace btfx::cli {

struct Command {
  CLI::App* app = nullptr;
  std::function<void()> run;
};

Command addDemoCommand(CLI::App& root);
Command addDiffCommand(CLI::App& root);
Command addDeviceCommand(CLI::App& root);
Command addSynthCommand(CLI::App& root);
Command addViewCommand(CLI::App& root);
Command addRenderCommand(CLI::App& root);
Command addCompressCommand(CLI::App& root);
Command addInspectCommand(CLI::App& root);
Command addBenchCommand(CLI::App& root);
Command addAcquireCommand(CLI::App& root);
// Adds `bench render` under the `bench` subcommand that addBenchCommand made.
Command addBenchRenderCommand(CLI::App& root);
// Adds `bench load` under `bench`, the same way.
Command addBenchLoadCommand(CLI::App& root);
// Adds `bench fidelity` under `bench`.
Command addBenchFidelityCommand(CLI::App& root);
// Adds `bench report` under `bench`.
Command addBenchReportCommand(CLI::App& root);

} // namespace btfx::cli
