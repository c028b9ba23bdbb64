// tools/bench.cpp — `morph bench` (being written in this session).
#include <cstdio>

#include "commands.h"

namespace morph::tools {

void registerBench(CLI::App& app, int* exit_code) {
  CLI::App* cmd = app.add_subcommand("bench", "(not yet available)");
  cmd->callback([exit_code] {
    std::fprintf(stderr, "morph bench: not yet available in this build\n");
    *exit_code = 2;
  });
}

}  // namespace morph::tools
