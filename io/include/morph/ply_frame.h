// morph/ply_frame.h — a morphed frame written as the input PLY file itself:
// every element, property, comment and byte of FROM kept, only the vertices'
// x, y, z (and nx, ny, nz, when FROM has them) replaced.
//
// A PLY may carry anything per vertex (colours with alpha, confidence,
// quality, labels, several texture sets) and further elements (edges,
// materials); an OBJ frame (morph/obj_frame.h) can hold only some of it. So a
// frame of a PLY input is that file with new numbers in it:
//   - binary (either byte order): the bytes of x, y, z and nx, ny, nz are
//     overwritten in place with the frame's values in the property's own type
//     (float or double) and byte order; the file keeps its size;
//   - ascii: those tokens are replaced by the frame's floats with 9
//     significant digits (%.9g, which reads back as the same float); the
//     rest of every line is copied as it is.
// The header gains one `comment` line after its `format` line (the frame's t
// and method). Normals are the frame's fresh smooth normals (the file's own
// belong to the unmorphed shape).
//
// readPly fills a PlyLayout only where this is possible: x, y, z (and nx, ny,
// nz, all three or none) scalar float or double properties of the vertex
// element. Integer coordinates cannot hold a morphed frame: the layout is
// then left empty (PlyLayout::usable() false) and the caller writes OBJ
// frames.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "morph/mesh.h"
#include "morph/obj_frame.h"
#include "morph/status.h"

namespace morph {

/// Where each replaced value sits in the input PLY file.
struct PlyLayout {
  /// One value the frame replaces: `length` bytes (binary: 4 or 8; ascii:
  /// the token) at byte `offset` of `bytes`, component `component` (0–2: x,
  /// y, z; 3–5: nx, ny, nz) of vertex `vertex`.
  struct Span {
    uint64_t offset = 0;
    uint32_t vertex = 0;
    uint16_t length = 0;
    uint8_t component = 0;
    uint8_t is_double = 0;  ///< binary only: float64 (else float32)
  };
  enum class Encoding : uint8_t { Ascii, BinaryLittleEndian, BinaryBigEndian };

  /// The whole input file, byte for byte (empty: not usable).
  std::string bytes;
  Encoding encoding = Encoding::Ascii;
  /// The first byte after the header's `format` line, where the frame's
  /// comment line goes.
  uint64_t comment_offset = 0;
  /// In file order (increasing offset): per vertex its x, y, z and, with
  /// normals, nx, ny, nz.
  std::vector<Span> spans;
  size_t vertex_count = 0;
  bool has_normals = false;

  /// Whether frames can be written in this layout.
  bool usable() const { return !bytes.empty(); }
};

/// readPly (morph/io.h) that also fills `layout` with what an OBJ frame
/// carries of the PLY (as readPly with an ObjLayout, morph/obj_frame.h) and
/// `ply` with the input itself (see above; left unusable where the
/// coordinates are integers). The same checks as readPly; no output is
/// touched on failure.
Status readPly(const std::string& path, Mesh* out, ObjLayout* layout, PlyLayout* ply);

/// Writes `positions` (and `normals`, required exactly when ply.has_normals,
/// one per vertex) into a copy of the input PLY and saves it atomically to
/// `path` (morph/io.h writeFileAtomic), with `comment` (one line, no
/// newline) as the header's first comment. Fails naming `path` when the
/// counts do not match the layout or the file cannot be written.
Status writePlyFrame(const std::string& path, const std::vector<glm::vec3>& positions,
                     const std::vector<glm::vec3>& normals, const PlyLayout& ply, const std::string& comment);

}  // namespace morph
