// tools/plot.cpp — `morph plot` (being written in this session).
#include <cstdio>

#include "commands.h"

namespace morph::tools {

void registerPlot(CLI::App& app, int* exit_code) {
  CLI::App* cmd = app.add_subcommand("plot", "(not yet available)");
  cmd->callback([exit_code] {
    std::fprintf(stderr, "morph plot: not yet available in this build\n");
    *exit_code = 2;
  });
}

}  // namespace morph::tools
