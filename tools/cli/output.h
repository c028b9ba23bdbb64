// tools/cli/output.h — names of the files a run writes (how they reach the
// disk: output_commit.h).
#pragma once

#include <string>

namespace morph::tools {

/// frame_0000.obj style names.
std::string frameName(size_t index);

}  // namespace morph::tools
