// tools/cli/options.cpp — option values shared by the subcommands.
#include "options.h"

#include <filesystem>

#include <cctype>
#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstdlib>

#include "morph/morph.h"

namespace morph::tools {

CLI::Validator outputExtension(const std::string& extension, const std::string& format) {
  return CLI::Validator(
      [extension, format](std::string& path) -> std::string {
        if (path.empty()) return {};  // the output's own check says "needs a path"
        std::string tail = path.size() >= extension.size() ? path.substr(path.size() - extension.size()) : "";
        for (char& c : tail) c = char(std::tolower(static_cast<unsigned char>(c)));
        if (tail == extension) return {};
        return path + ": this writes " + format + "; give a name ending in " + extension;
      },
      "FILE" + extension);
}

namespace {

// "a, b or c", for messages.
std::string spoken(const std::vector<std::string>& choices) {
  std::string out;
  for (size_t i = 0; i < choices.size(); ++i) {
    if (i > 0) out += i + 1 == choices.size() ? " or " : ", ";
    out += choices[i];
  }
  return out;
}

// "{a,b,c}", for --help.
std::string braced(const std::vector<std::string>& choices) {
  std::string out = "{";
  for (size_t i = 0; i < choices.size(); ++i) out += (i > 0 ? "," : "") + choices[i];
  return out + "}";
}

}  // namespace

CLI::Validator oneOf(const std::vector<std::string>& choices) {
  return CLI::Validator(
      [choices](std::string& value) -> std::string {
        for (const std::string& c : choices)
          if (value == c) return {};
        return "must be " + spoken(choices) + " (got '" + value + "')";
      },
      braced(choices));
}

CLI::Validator methodListOf(const std::vector<std::string>& methods) {
  return CLI::Validator(
      [methods](std::string& value) -> std::string {
        std::vector<MethodSpec> parsed;
        if (Status s = parseMethodList(value, &parsed); !s) return s.message;
        for (const MethodSpec& m : parsed) {
          bool allowed = false;
          for (const std::string& name : methods) allowed = allowed || name == m.name();
          if (!allowed) return std::string("'") + m.name() + "' is not one of " + spoken(methods);
        }
        return {};
      },
      braced(methods));
}

CLI::Validator intRange(int lo, int hi) {
  return CLI::Validator(
      [lo, hi](std::string& value) -> std::string {
        char* end = nullptr;
        errno = 0;
        const long v = std::strtol(value.c_str(), &end, 10);
        if (value.empty() || *end != '\0' || errno != 0 || v < lo || v > hi)
          return (hi == INT_MAX ? "must be a whole number of at least " + std::to_string(lo)
                                : "must be a whole number from " + std::to_string(lo) + " to " + std::to_string(hi)) +
                 " (got '" + value + "')";
        return {};
      },
      "[" + std::to_string(lo) + ".." + (hi == INT_MAX ? std::string() : std::to_string(hi)) + "]");
}

std::vector<std::string> methodChoices() {
  std::vector<std::string> names;
  for (const MethodSpec& m : allMethods()) names.push_back(m.name());
  return names;
}

void addPairOptions(CLI::App* cmd, PairCli* o) {
  cmd->add_option("FROM", o->input.from, "initial mesh (.obj, .ply), or a glTF/GLB file with --target")->required();
  cmd->add_option("TO", o->input.to, "target mesh with FROM's vertices and triangles (.obj, .ply)");
  cmd->add_option("--target", o->input.target, "glTF morph target: name (extras.targetNames) or 0-based index");
  cmd->add_option("--planes", o->planes, "candidate transformation planes")
      ->check(oneOf({"3", "9", "12"}))
      ->capture_default_str();
  cmd->add_option("--plane", o->plane, "one transformation plane by its normal X,Y,Z (overrides --planes)");
  cmd->add_option("--segments", o->input.segments, "with keyed: arc segments per vertex")
      ->check(intRange(1, int(kMaxKeyedSegments)))
      ->capture_default_str();
  cmd->add_option("--normals", o->normals, "vertex normal weighting")
      ->check(oneOf({"paper", "gouraud", "angle", "area"}))
      ->capture_default_str();
}

Status planOptionsFrom(const PairCli& cli, PlanOptions* out) {
  const int planes = cli.planes;
  const std::string &plane = cli.plane, &normals = cli.normals;
  PlanOptions o = *out;
  if (Status s = segmentsOption(cli.input.segments, &o); !s) return s;
  if (!parseNormalWeighting(normals, &o.normals))
    return Status::failure("--normals must be paper, gouraud, angle or area (got '" + normals + "')");
  if (!plane.empty()) {
    Plane p;
    std::string error;
    if (!parsePlane(plane, &p, &error)) return Status::failure("--plane: " + error);
    o.planes = {p};
  } else {
    o.planes = candidatePlanes(planes);
    if (o.planes.empty()) return Status::failure("--planes must be 3, 9 or 12 (got " + std::to_string(planes) + ")");
  }
  *out = o;
  return Status::success();
}

std::string pairTitle(const RunOptions& input) {
  const std::string from = std::filesystem::path(input.from).filename().string();
  if (input.to.empty()) return from + " (target " + input.target + ")";
  return from + " \u2192 " + std::filesystem::path(input.to).filename().string();
}

Status parseSize(const std::string& text, int min_w, int min_h, int max_w, int max_h, int* w, int* h) {
  int width = 0, height = 0;
  char x = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &width, &x, &height, &extra) != 3 || (x != 'x' && x != 'X') ||
      width < min_w || height < min_h || width > max_w || height > max_h)
    return Status::failure("--size must be WxH with " + std::to_string(min_w) + " <= W <= " + std::to_string(max_w) +
                           " and " + std::to_string(min_h) + " <= H <= " + std::to_string(max_h) + " (got '" + text +
                           "')");
  *w = width;
  *h = height;
  return Status::success();
}

}  // namespace morph::tools
