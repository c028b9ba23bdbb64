// io/src/detail.h — helpers the readers share (private). Reading and messages
// are defined in input.cpp, the number and extension helpers in obj.cpp, the
// number formatting of the writers in write.cpp,
// loadGltfModel in gltf.cpp.
#pragma once

#include <cstdint>
#include <functional>
#include <new>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

#include "morph/status.h"

namespace tinygltf {
class Model;
}

namespace morph::io_detail {

/// The longest message a reader returns, in characters (longer ones are cut with "…").
constexpr size_t kMaxMessage = 300;
/// The most characters of a path shown in a message (its end, after "…").
constexpr size_t kMaxShownPath = 120;

/// Checks an input's bytes as they are read, in order: `offset` is the first
/// byte's offset in the file; the first call sees the first 64 KiB (or the
/// whole file when smaller). Returns why the bytes are not of the expected
/// format ("" when they may be).
using BlockCheck = std::function<std::string(const char* data, size_t size, uint64_t offset)>;

/// Reads the whole file into *contents, at most *budget bytes (then fails
/// with "PATH: larger than the input limit of N bytes"; *budget is reduced
/// by what was read). A regular file's size is checked after its first block
/// passed `check`, before the rest is read; a pipe is read until the limit.
/// Fails with "PATH: cannot open (reason)", "PATH: cannot read (reason)" or
/// "PATH: " + what `check` says.
Status readInput(const std::string& path, std::string* contents, uint64_t* budget, const BlockCheck& check = {});
/// readInput with the budget maxInputBytes() (morph/io.h).
Status readWholeFile(const std::string& path, std::string* contents, const BlockCheck& check = {});
/// The file name's extension, lower-case, with its dot ("" if none).
std::string lowerExtension(const std::string& path);
/// Parses one finite float from [begin, end); returns why not, or "" (the
/// token quoted in the reason is escaped and cut by printable).
std::string parseFloat(const char* begin, const char* end, float* out);
/// `text` for a one-line message, the one escaping of every reader: bytes
/// outside printable ASCII as \xNN (except "…", kept), cut with "…" to at
/// most `max` characters (an escape counts 4, "…" one).
std::string printable(std::string_view text, size_t max);
/// A path for a message: escaped as printable does, and when longer than
/// kMaxShownPath characters, "…" and its end.
std::string printablePath(const std::string& path);
/// A reader's result as returned to its caller: a failure's message escaped
/// (printable) and cut to kMaxMessage characters, its leading `path` shown by
/// printablePath. Applying it twice changes nothing.
Status finish(const std::string& path, Status status);
/// "PATH: out of memory while reading WHAT", finished.
Status outOfMemory(const std::string& path, const char* what);

/// Appends `value` with 9 significant digits (printf's %.9g), which
/// round-trips a float (defined in write.cpp, as is appendIndex).
void appendFloat(std::string* out, float value);
/// Appends `value` in decimal.
void appendIndex(std::string* out, uint64_t value);
/// Appends one line per value: `keyword` (e.g. "v ") and x y z by appendFloat.
void appendVectors(std::string* out, const char* keyword, const std::vector<glm::vec3>& values);
/// Appends `comment` as `# ` lines, one per line of it (trailing newlines
/// dropped; nothing when empty, one `#` line when it is only newlines), so that an OBJ stays valid.
void appendComment(std::string* out, const std::string& comment);

/// Runs a reader: its Status finished, and std::bad_alloc (or a length_error
/// of a container asked to grow past its maximum) turned into outOfMemory.
/// `read` must leave its outputs untouched unless it succeeds.
template <class Read>
Status guarded(const std::string& path, const char* what, Read&& read) {
  try {
    return finish(path, read());
  } catch (const std::bad_alloc&) {
    return outOfMemory(path, what);
  } catch (const std::length_error&) {
    return outOfMemory(path, what);
  }
}

/// Loads a .gltf or .glb file and the buffers it needs; fails with "PATH:
/// reason" (defined in gltf.cpp). Images are skipped, or with `keep_images`
/// a data-URI image's bytes are kept as they are in Image::image (as_is; one
/// in a bufferView stays there, an external one keeps its uri and no bytes).
Status loadGltfModel(const std::string& path, tinygltf::Model* model, bool keep_images = false);

/// The index of the first mesh with a primitive with morph targets, or −1:
/// the mesh readGltfPair and readGltfRig read (defined in gltf.cpp).
int firstMorphMesh(const tinygltf::Model& model);

/// The folder holding `file`, absolute, links resolved (relocate.cpp).
std::string folderOf(const std::string& file);
/// `name`, a path relative to `from_folder` (an input's folder), as seen from
/// `to_folder` (an output's): "../data/face.mtl". Absolute names, and names
/// whose folders cannot be resolved, are returned as they are.
std::string relocated(const std::string& name, const std::string& from_folder, const std::string& to_folder);

}  // namespace morph::io_detail
