// tools/cli/render.cpp — `morph render`: the morph rasterised into a PNG on a
// Vulkan device (tools/filmstrip.h), one row per method.
#include <cstdio>
#include <memory>

#include "commands.h"
#include "filmstrip.h"
#include "font.h"
#include "morph/io.h"
#include "morph/vk/context.h"
#include "interrupt.h"
#include "options.h"
#include "output_commit.h"
#include "progress.h"
#include "run.h"

namespace morph::tools {
namespace {

struct RenderCli {
  PairCli pair;
  std::string png, methods = "linear,paper,keyed,arap", view = "iso", size = "1280x860";
  std::string vk_device, title, diff;
  int frames = 5;
  bool validation = false, quiet = false;
};

int runRender(const RenderCli& o) {
  InterruptScope interrupt_scope("morph render");  // SIGINT/SIGTERM: no PNG, no temporary file
  auto fail = [](int code, const std::string& message) {
    clearProgressLine();
    std::fprintf(stderr, "morph render: %s\n", message.c_str());
    return exitCodeAfterFailure(code);
  };
  FilmstripOptions options;
  if (Status s = parseMethodList(o.methods, &options.methods); !s) return fail(2, "--method: " + s.message);
  if (o.frames < 2 || o.frames > 16) return fail(2, "-n must be between 2 and 16 (got " + std::to_string(o.frames) + ")");
  options.frames = o.frames;
  if (!o.diff.empty()) {
    if (!parseMethod(o.diff, &options.diff_method))
      return fail(2, "--diff must be one of " + methodNames() + " (got '" + o.diff + "')");
    options.diff = true;
  }
  if (!parseView(o.view, &options.view))
    return fail(2, "--view must be front, side, top or iso (got '" + o.view + "')");
  if (Status s = parseSize(o.size, 160, 120, 8192, 8192, &options.width, &options.height); !s)
    return fail(2, s.message);
  PlanOptions plan_options;
  if (Status s = planOptionsFrom(o.pair, &plan_options); !s) return fail(2, s.message);
  FilmstripLayout layout;
  if (Status s = filmstripLayout(options.width, options.height, int(options.methods.size()), options.frames, &layout);
      !s)
    return fail(2, s.message);

  const RunOptions& in = o.pair.input;
  OutputCommit outputs({in.from, in.to});
  std::string png;
  if (Status s = outputs.addFile("-o", o.png, &png); !s) return fail(outputs.failureCode(), s.message);
  MeshPair pair;
  if (Status s = loadPair(in, &pair); !s) return fail(1, s.message);
  options.title = o.title.empty() ? pairTitle(in) : o.title;

  vk::ContextOptions context_options;
  context_options.device = o.vk_device;
  context_options.validation = o.validation;
  context_options.sync_validation = o.validation;
  std::unique_ptr<vk::Context> context;
  if (Status s = vk::Context::create(context_options, &context); !s) return fail(1, "no Vulkan device: " + s.message);
  Filmstrip picture;
  {
    enableProgress(!o.quiet);
    Progress progress("rendering " + std::to_string(options.methods.size()) + " rows of " +
                          std::to_string(options.frames) + " frames on " + context->deviceName(),
                      0);
    if (Status s = renderFilmstrip(*context, pair, plan_options, options, &picture); !s)
      return fail(1, explainArapFailure(s, o.pair.input.from).message);
  }
  if (context->validationMessages() != 0)
    return fail(1, o.png + ": not written: " + std::to_string(context->validationMessages()) +
                       " Vulkan validation messages (printed above)");
  if (Status s = checkInterrupted(); !s) return fail(1, o.png + ": " + s.message);
  if (Status s = writeFileAtomic(png, picture.png); !s) return fail(1, outputs.shown(s.message));
  if (Status s = outputs.commit(); !s) return fail(1, s.message);
  if (const std::string note = pictureFontNote(); !note.empty()) std::fprintf(stderr, "morph render: %s\n", note.c_str());
  if (!o.quiet) {
    char diff[128] = "";
    if (options.diff)
      std::snprintf(diff, sizeof diff, ", distance to %s up to %.3g", options.diff_method.name(),
                    picture.diff_max);
    std::printf("morph render: %s: %dx%d, %zu rows x %d frames + superimposed, view %s, plane %s%s, on %s\n",
                o.png.c_str(), picture.width, picture.height, options.methods.size(), options.frames,
                toString(options.view), picture.plane.c_str(), diff, context->deviceName().c_str());
  }
  return 0;
}

}  // namespace

void registerRender(CLI::App& app, int* exit_code) {
  auto o = std::make_shared<RenderCli>();
  CLI::App* cmd = app.add_subcommand(
      "render",
      "rasterise the morph into a PNG on a Vulkan device (lavapipe by default): one row per method, N frames "
      "across, and all frames superimposed in a last column; positions from the CPU reference evaluator");
  addPairOptions(cmd, &o->pair);
  cmd->add_option("-o,--output", o->png, "the PNG to write")->required()->check(outputExtension(".png", "PNG"));
  cmd->add_option("--method", o->methods, "rows: comma-separated methods, one row each")
      ->type_name("LIST")
      ->check(methodListOf(methodChoices()))
      ->capture_default_str();
  cmd->add_option("-n,--frames", o->frames, "frames per row, t = k/(N-1)")
      ->check(intRange(2, 16))
      ->capture_default_str();
  cmd->add_option("--view", o->view, "camera direction: front (along -z), side (along -x), top (along -y), iso")
      ->check(oneOf({"front", "side", "top", "iso"}))
      ->capture_default_str();
  cmd->add_option("--size", o->size, "picture size WxH in pixels")->capture_default_str();
  cmd->add_option("--title", o->title,
                  "the picture's title (default: \"FROM → TO\", file names only); smaller, then cut with … to fit");
  cmd->add_option("--diff", o->diff,
                  "colour each vertex by its distance to this method's vertex at the same t (e.g. arap), a scale "
                  "from 0 to the largest distance, with its legend")
      ->check(oneOf(methodChoices()));
  cmd->add_option("--vk-device", o->vk_device,
                  "Vulkan device index or name substring (default: MORPH_DEVICE, else a discrete GPU, else an "
                  "integrated one, else lavapipe if present, else device 0)");
  cmd->add_flag("--validation", o->validation,
                "enable the Khronos validation layer (with synchronisation validation); any message fails the "
                "command and writes nothing");
  cmd->add_flag("-q,--quiet", o->quiet, "print nothing on success");
  cmd->callback([o, exit_code] { *exit_code = runRender(*o); });
}

}  // namespace morph::tools
