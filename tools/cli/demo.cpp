// `morph demo`: the paper's kinds of example, generated in code.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <regex>

#include "filmstrip.h"
#include "morph/io.h"
#include "morph/shapes.h"
#include "morph/vk/context.h"
#include "plot.h"
#include "interrupt.h"
#include "output_commit.h"
#include "run.h"

namespace morph::tools {
namespace {

constexpr int kPlotFrames = 61;  // odd, so that t = 0.5 is one of them

struct DemoCase {
  const char* name;
  const char* what;
  Mesh from, to;
};

std::vector<DemoCase> demoCases() {
  std::vector<DemoCase> cases;
  const Mesh rod = rodMesh(4, 10, 0.5, 6.0);  // the paper's 76-triangle rod (Fig. 6)
  cases.push_back({"rod", "square rod twisted by 90° (Fig. 6)", rod, twisted(rod, kPi / 2, 6.0)});
  const Mesh cube = cubeMesh(4);
  cases.push_back({"cube", "cube turned by 90° about z (Fig. 1)", cube, rotated(cube, {0, 0, 1}, kPi / 2)});
  cases.push_back({"tilted", "cube turned by 120° about (1, 2, 3)", cube,
                   rotated(cube, {1, 2, 3}, 2.0 * kPi / 3.0)});
  const Mesh tongue = capsuleMesh(16, 34, 6, 0.3, 3.0);
  cases.push_back({"tongue", "capsule bent by 90° in XOZ (Fig. 7)", tongue, bent(tongue, kPi / 2, 0.5, 3.0)});
  // An articulated case: a limb folded by 150° above its lower third, where a
  // single plane tears and straight lines shrink the fold.
  const Mesh limb = capsuleMesh(16, 48, 6, 0.25, 4.0);
  cases.push_back({"limb", "limb folded by 150° in XOZ", limb, bent(limb, 150.0 * kPi / 180.0, 1.4, 4.0)});
  return cases;
}

/// The morph of one case as a picture (tools/filmstrip.h): DIR/<case>/render.png.
Status writeRender(vk::Context& context, const DemoCase& c, const MeshPair& pair, const std::string& path) {
  FilmstripOptions options;
  options.width = 960;
  options.height = 650;
  // The tongue and the limb bend in XOZ: seen along y, the bend is in the picture's plane.
  options.view = std::string(c.name) == "tongue" || std::string(c.name) == "limb" ? View::Top : View::Iso;
  options.title = std::string(c.name) + ": " + c.what;
  Filmstrip picture;
  if (Status s = renderFilmstrip(context, pair, PlanOptions{}, options, &picture); !s)
    return Status::failure(path + ": " + s.message);
  return writeFileAtomic(path, picture.png);
}

/// What the demo writes: <case>/<method>/frame_NNNN.obj and report.json,
/// <case>/volume.png, volume.svg and render.png.
bool isDemoEntry(const std::string& relative, bool is_directory) {
  static const std::regex dirs(R"([a-z]+(/[a-z]+)?)");
  static const std::regex files(R"([a-z]+/(volume\.png|volume\.svg|render\.png|[a-z]+/report\.json|[a-z]+/frame_[0-9]+\.obj))");
  return std::regex_match(relative, is_directory ? dirs : files);
}

}  // namespace

int demoCommand(const std::string& out_dir, bool quiet) {
  InterruptScope interrupt_scope("morph demo");  // nothing is committed then: DIR stays as it was
  OutputCommit outputs;
  std::string staged;
  if (Status s = outputs.addFolder("-o", out_dir, isDemoEntry, &staged); !s) {
    std::fprintf(stderr, "morph demo: %s\n", s.message.c_str());
    return outputs.failureCode();
  }
  std::printf("morph demo: maximum volume deviation over t, |V(t) − lerp(V0, V1, t)| / mean volume\n\n");
  std::printf("%-7s %-38s %9s %-11s", "case", "what", "triangles", "plane");
  for (const MethodSpec& method : allMethods()) std::printf(" %9s", method.name());
  std::printf("\n");
  // The pictures of the morphs need a Vulkan device; without one the rest still runs.
  std::unique_ptr<vk::Context> context;
  if (Status s = vk::Context::create(vk::ContextOptions{}, &context); !s)
    std::fprintf(stderr, "morph demo: no Vulkan device (%s): no render.png\n", s.message.c_str());
  for (DemoCase& c : demoCases()) {
    MeshPair pair;
    if (Status s = validatePair(c.from, c.to, &pair); !s) {
      std::fprintf(stderr, "morph demo: %s: %s\n", c.name, s.message.c_str());
      return 1;
    }
    std::vector<double> deviation(allMethods().size(), 0.0);
    std::string plane;
    for (const MethodSpec& method : allMethods()) {
      const size_t m = size_t(method.id);
      const std::string dir = std::string(c.name) + "/" + method.name();
      MorphResult result;
      nlohmann::ordered_json inputs = {{"demo", c.name}, {"what", c.what}};
      if (Status s = morphPair(pair, PlanOptions{}, method, 30, {staged + "/" + dir, out_dir + "/" + dir}, inputs,
                               &result);
          !s) {
        std::fprintf(stderr, "morph demo: %s\n", s.message.c_str());
        return exitCodeAfterFailure(1);
      }
      deviation[m] = result.frames.method.max_volume_deviation;
      if (method.usesPlanes()) plane = result.morph.plan().report.chosenTrial().plane.name;
    }
    std::printf("%-7s %-38s %9zu %-11s", c.name, c.what, pair.triangles.size(), plane.c_str());
    for (double d : deviation) std::printf(" %8.2f%%", 100 * d);
    std::printf("\n");

    // The volume over t of all four methods, as a picture (Fig. 4).
    VolumeCurves curves;
    if (Status s = volumeCurves(pair, PlanOptions{}, defaultMethods(), kPlotFrames, &curves); !s) {
      std::fprintf(stderr, "morph demo: %s: %s\n", c.name, s.message.c_str());
      return 1;
    }
    const std::filesystem::path case_dir = std::filesystem::path(staged) / c.name;
    const PlotChart chart = volumeChart(curves, std::string(c.name) + ": " + c.what);
    if (Status s = writeChart(chart, (case_dir / "volume.png").string(), (case_dir / "volume.svg").string()); !s) {
      std::fprintf(stderr, "morph demo: %s\n", outputs.shown(s.message).c_str());
      return 1;
    }
    if (context) {
      if (Status s = writeRender(*context, c, pair, (case_dir / "render.png").string()); !s) {
        std::fprintf(stderr, "morph demo: %s\n", outputs.shown(s.message).c_str());
        return 1;
      }
    }
  }
  if (Status s = checkInterrupted(); !s) {
    std::fprintf(stderr, "morph demo: %s\n", s.message.c_str());
    return exitCodeAfterFailure(1);
  }
  if (Status s = outputs.commit(); !s) {
    std::fprintf(stderr, "morph demo: %s\n", s.message.c_str());
    return 1;
  }
  if (!quiet)
    std::printf("\nframes: %s/<case>/<method>/frame_0000.obj … frame_0029.obj, with report.json beside them\n",
                out_dir.c_str());
  if (!quiet)
    std::printf("pictures: %s/<case>/volume.png and volume.svg, the volume over t of linear, paper, keyed and "
                "arap (%d frames)\n",
                out_dir.c_str(), kPlotFrames);
  if (!quiet && context)
    std::printf("          %s/<case>/render.png, the morph drawn on %s: one row per method, 5 frames and all "
                "superimposed\n",
                out_dir.c_str(), context->deviceName().c_str());
  return 0;
}

}  // namespace morph::tools
