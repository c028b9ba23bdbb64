// io/src/detail.h — helpers the readers share (private; defined in obj.cpp).
#pragma once

#include <string>

#include "morph/status.h"

namespace tinygltf {
class Model;
}

namespace morph::io_detail {

/// Reads the whole file; fails with "PATH: cannot open (reason)".
Status readWholeFile(const std::string& path, std::string* contents);
/// The file name's extension, lower-case, with its dot ("" if none).
std::string lowerExtension(const std::string& path);
/// Parses one finite float from [begin, end); returns why not, or "".
std::string parseFloat(const char* begin, const char* end, float* out);
/// `text` for a one-line message: bytes outside printable ASCII as \xNN, cut
/// to `max` characters with "…" when longer.
std::string printable(const std::string& text, size_t max);
/// Loads a .gltf or .glb file (images skipped); fails with "PATH: reason"
/// (defined in gltf.cpp).
Status loadGltfModel(const std::string& path, tinygltf::Model* model);

}  // namespace morph::io_detail
