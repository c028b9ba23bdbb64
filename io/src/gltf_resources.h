// io/src/gltf_resources.h — what a glTF asset may reach besides its own file
// (private to io/; defined in gltf_resources.cpp).
//
// tinygltf would read any file a URI names (absolute, "../", a FIFO, a device)
// in full and recurse over JSON as deep as it goes. So before tinygltf sees
// an asset, its JSON nesting is bounded, every external URI is checked, and
// each external buffer's bytes are read here — only the range its bufferViews
// cover — and handed to tinygltf through file callbacks that serve nothing
// else: tinygltf never opens a file itself.
#pragma once

#include <tiny_gltf.h>

#include <cstdint>
#include <deque>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "morph/status.h"

namespace morph::io_detail {

/// The deepest nesting of JSON arrays and objects a glTF reader accepts.
constexpr int kMaxJsonDepth = 64;

/// Why `json` nests arrays and objects deeper than `max` levels ("JSON nested
/// deeper than 64 levels (at byte N)"), or "": a scan that counts [ and {
/// outside strings, so that no parser recurses over it.
std::string checkJsonDepth(std::string_view json, int max);

/// A URI's path as tinygltf decodes it: '+' is a space, "%XY" the byte 0xXY.
std::string urlDecode(const std::string& uri);
/// The inverse for a relative path: every byte but unreserved characters
/// (RFC 3986: letters, digits, - . _ ~) and '/' as "%XY".
std::string urlEncode(const std::string& path);

/// The external files of one glTF asset, checked and read in advance.
class GltfResources {
 public:
  /// Prepares `asset` (the .gltf text, or the whole .glb file when `glb`),
  /// read from `path`: checks its JSON's depth; refuses an external buffer
  /// or image URI that is absolute, has a scheme, climbs out with "..", or
  /// holds a NUL byte; for each external buffer opens the file inside the
  /// asset's folder (a regular file whose real path is inside the folder's),
  /// checks it is at least byteLength long, and reads the bytes its
  /// bufferViews cover (at most byteLength; *budget is reduced by them, and
  /// a buffer needing more fails). When that is less than byteLength, the
  /// buffer's byteLength in *asset is rewritten to it, so that tinygltf takes
  /// the shorter buffer. Fails with "PATH: …"; a file's size is never told.
  /// JSON that does not parse is left to tinygltf to report.
  Status prepare(const std::string& path, bool glb, std::string* asset, uint64_t* budget);

  /// The asset's folder, as tinygltf's base_dir.
  const std::string& folder() const { return folder_; }

  /// File callbacks for tinygltf that serve the prepared buffers (each once,
  /// in order) and report every other file as missing.
  tinygltf::FsCallbacks callbacks();

 private:
  struct Buffer;
  Status readBuffer(const std::string& path, const Buffer& buffer, uint64_t* budget);

  std::string folder_;
  std::map<std::string, std::deque<std::vector<unsigned char>>> files_;  // tinygltf's path → contents
};

}  // namespace morph::io_detail
