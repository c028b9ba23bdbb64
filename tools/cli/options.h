// tools/cli/options.h — options shared by the subcommands that take a mesh pair
// (`morph plot`, `morph render`): the inputs, the plan options and picture
// sizes.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "morph/plan.h"
#include "morph/status.h"
#include "run.h"

namespace morph::tools {

/// The inputs and plan options of a pair subcommand, as given.
struct PairCli {
  RunOptions input;  ///< from, to, target
  int planes = 12;
  std::string plane, normals = "paper";
};

/// A CLI11 validator for an output file that must end in `extension`
/// (".png", case-insensitive), for files of `format` ("PNG"): "x.jpg: this
/// writes PNG; give a name ending in .png", a usage error (exit 2).
CLI::Validator outputExtension(const std::string& extension, const std::string& format);

/// A CLI11 validator for a value that must be one of `choices`. One list for
/// the help and the parser: --help shows them after the type ("TEXT:{cpu,gpu}"),
/// and anything else is refused before the command runs, a usage error (exit
/// 2): "must be cpu or gpu (got 'x')". tests/cli/help_parser.sh tries every
/// value a --help lists, and one it does not.
CLI::Validator oneOf(const std::vector<std::string>& choices);
/// The same for a comma-separated list of distinct methods (parseMethodList)
/// drawn from `methods`: --help shows "LIST:{linear,paper,…}".
CLI::Validator methodListOf(const std::vector<std::string>& methods);
/// An integer from `lo` to `hi`: --help shows "INT:[lo..hi]" ("[lo..]" when
/// `hi` is INT_MAX); anything else is a usage error naming the bounds.
CLI::Validator intRange(int lo, int hi);
/// The names of every method (allMethods()), for oneOf and methodListOf.
std::vector<std::string> methodChoices();

/// Adds FROM, TO, --target, --planes, --plane, --segments and --normals to `cmd`, bound
/// to *o (which must outlive the parse).
void addPairOptions(CLI::App* cmd, PairCli* o);

/// Plan options from --planes (3, 9 or 12; used when --plane is empty),
/// --plane ("X,Y,Z": one plane by its normal) and --normals (paper, gouraud,
/// angle, area); the rest of *out is kept. Fails with a one-line message
/// naming the option, leaving *out untouched.
Status planOptionsFrom(const PairCli& cli, PlanOptions* out);

/// A picture's default title for the pair: the inputs' file names, not their
/// folders — "from.obj → to.obj", or "rig.glb (target smile)" for a glTF.
std::string pairTitle(const RunOptions& input);

/// "WxH" (or "WXH") with min_w ≤ W ≤ max_w and min_h ≤ H ≤ max_h → *w, *h.
/// Fails with a one-line message naming --size and the bounds.
Status parseSize(const std::string& text, int min_w, int min_h, int max_w, int max_h, int* w, int* h);

}  // namespace morph::tools
