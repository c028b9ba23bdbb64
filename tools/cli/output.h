// tools/cli/output.h — names of the files a run writes and the checks made
// before a frame is written (how they reach the disk: output_commit.h).
#pragma once

#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "morph/status.h"

namespace morph::tools {

/// "frame_0007.obj" for index 7 (at least 4 digits), or with another
/// `extension` (".ply": frames written into their PLY input).
std::string frameName(size_t index, const char* extension = ".obj");

/// Success when every position of a frame is finite; otherwise a failure
/// naming the frame — "`inputs`, frame `index` (t = `t`)", or "frame
/// `index`" when `inputs` is empty — the first vertex that is not, and why
/// that happens: the arithmetic of `method` overflowed float for coordinates
/// as large as the frame's largest finite one. Such a frame is never written
/// (an OBJ cannot hold it and a renderer would show nothing), so the run
/// fails with this line instead of "cannot write". Called once per frame:
/// one pass over the positions, the message built only on failure.
Status checkFrameFinite(const std::vector<glm::vec3>& frame, const std::string& inputs, size_t index, float t,
                        const std::string& method);

}  // namespace morph::tools
