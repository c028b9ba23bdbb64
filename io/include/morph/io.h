// morph/io.h — reading meshes from files and writing frames.
//
// Every reader fails with a one-line message that starts with the file's path:
// "PATH: what is wrong" (with a line number for text formats). Every byte that
// comes from a file or a name (the path too) is shown as printable ASCII:
// others as \xNN; a long path shows its end after "…", and a message is at most
// 300 characters (cut with "…"). Running out of memory while reading is
// such a failure ("PATH: out of memory while reading …"), not an exception.
// A reader reads at most maxInputBytes() bytes for one input (a glTF file and
// its buffers together), and checks a file's format from its first bytes
// before reading the rest. Readers check
// syntax and structure; validatePair (morph/mesh.h) checks what a morph needs.
// Every writer writes to a temporary file beside the destination and renames it
// into place when complete, so a failed write leaves no partial file and an
// existing file is replaced only on success.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "morph/mesh.h"
#include "morph/status.h"

namespace morph {

/// The default input limit of the readers: 4 GiB.
constexpr uint64_t kDefaultMaxInputBytes = uint64_t{4} << 30;

/// Sets the most bytes every later read takes from one input (a mesh file, a
/// weights CSV, a glTF file with the buffers it uses); a larger input fails
/// with "PATH: larger than the input limit of N bytes" (a glTF buffer: "…
/// needs N bytes, more than the input limit leaves"). 0 restores
/// kDefaultMaxInputBytes. Process-wide (the CLI's --max-input-bytes).
void setMaxInputBytes(uint64_t bytes);

/// The limit setMaxInputBytes set (kDefaultMaxInputBytes until then).
uint64_t maxInputBytes();

/// Reads a mesh by file extension (case-insensitive): .obj or .ply.
/// Polygons with more than three corners are split into a fan from their first
/// corner, the same way in every file, so that two files with the same polygons
/// get the same triangles whatever their shape.
Status readMesh(const std::string& path, Mesh* out);

/// Wavefront OBJ: `v x y z [w]` and `f a b c …` lines (a, b, c may be
/// `i`, `i/t`, `i//n`, `i/t/n`; negative indices count back from the last
/// vertex, texture coordinate or normal). `vt` (1 to 3 values) and `vn` (3)
/// are checked, not kept (readObj with an ObjLayout, morph/obj_frame.h, keeps
/// them and the statements); other statements (g, o, s, usemtl, mtllib, …)
/// are ignored, so a missing .mtl is not an error. A leading UTF-8 byte order
/// mark is skipped. Fails on a NUL byte (binary data, checked as the file is
/// read), a malformed number, a non-finite coordinate, a vertex, texture
/// coordinate or normal index of 0 or out of range, a face with fewer than
/// three corners, or a file without vertices or faces.
Status readObj(const std::string& path, Mesh* out);

/// PLY, ascii or binary (little or big endian): the `vertex` element's x, y, z
/// (any numeric type) and the `face` element's `vertex_indices` or
/// `vertex_index` list. A scalar texture coordinate pair (u v, s t,
/// texture_u texture_v, texture_s texture_t) is checked like x, y, z (finite,
/// in float range) but not kept (readPly with an ObjLayout, morph/obj_frame.h,
/// keeps it). Other elements and properties are skipped. A leading
/// UTF-8 byte order mark is skipped; a file that does not start with the
/// `ply` line fails before the rest is read.
Status readPly(const std::string& path, Mesh* out);

/// glTF 2.0 (.gltf or .glb): the first mesh that has morph targets, all of
/// its triangle primitives merged in order. `from` = the base POSITION,
/// `to` = POSITION + the chosen target's POSITION delta; sparse accessors are
/// applied (tinygltf reads them but does not apply them). `target` is a name
/// from the mesh's extras.targetNames or a 0-based index.
///
/// External files (buffer URIs; image URIs are checked but never read) must
/// lie inside the asset's folder: relative, percent-decoded as tinygltf does,
/// without a scheme, not climbing out with "..", a regular file (no FIFO or
/// device; checked before reading, opened without blocking) whose real path,
/// symlinks resolved, is inside the folder's real path. Of a buffer's file only
/// the bytes its bufferViews cover are read (at most byteLength); a file
/// shorter than byteLength fails, without its size in the message. JSON
/// nested deeper than 64 levels fails before it is parsed (.gltf and the GLB
/// JSON chunk). Fails when the file
/// has no mesh with targets, the target does not exist (the message lists the
/// ones there are), a primitive is not a triangle list, or an accessor is
/// malformed.
Status readGltfPair(const std::string& path, const std::string& target, Mesh* from, Mesh* to);

/// Writes an OBJ (`v` lines with 9 significant digits, which round-trip
/// float exactly, and 1-based `f` lines), with `comment` as a leading
/// `# ` line if not empty. Atomic as described above.
Status writeObj(const std::string& path, const std::vector<glm::vec3>& positions,
                const std::vector<Triangle>& triangles, const std::string& comment = {});

/// Writes `contents` to `path` atomically (temporary file + rename).
Status writeFileAtomic(const std::string& path, const std::string& contents);

}  // namespace morph
