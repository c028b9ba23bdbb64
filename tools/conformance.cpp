// tools/conformance.cpp — `morph conformance` (being written in this session).
#include <cstdio>

#include "commands.h"

namespace morph::tools {

void registerConformance(CLI::App& app, int* exit_code) {
  CLI::App* cmd = app.add_subcommand("conformance", "(not yet available)");
  cmd->callback([exit_code] {
    std::fprintf(stderr, "morph conformance: not yet available in this build\n");
    *exit_code = 2;
  });
}

}  // namespace morph::tools
