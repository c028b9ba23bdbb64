// tools/cli/commands.h — each subcommand registers its options on the CLI11 app
// and runs when parsed; main() only wires them together.
#pragma once

#include <CLI/CLI.hpp>

namespace morph::tools {

/// Adds `morph bench` to `app`; when it is parsed, its callback runs the
/// benchmark and stores the process exit code in *exit_code.
void registerBench(CLI::App& app, int* exit_code);

/// Adds `morph conformance` likewise.
void registerConformance(CLI::App& app, int* exit_code);

/// Adds `morph plot` likewise.
void registerPlot(CLI::App& app, int* exit_code);

/// Adds `morph render` likewise.
void registerRender(CLI::App& app, int* exit_code);

/// Adds `morph quality` likewise.
void registerQuality(CLI::App& app, int* exit_code);

/// Adds `morph rig` likewise (tools/rig.cpp).
void registerRig(CLI::App& app, int* exit_code);

}  // namespace morph::tools
