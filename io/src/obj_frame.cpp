// Writing a frame in the structure of its input OBJ (morph/obj_frame.h), and
// pointing the frame's `mtllib` names at the input's .mtl files.
#include "morph/obj_frame.h"

#include <cmath>
#include <filesystem>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "morph/io.h"
#include "detail.h"

namespace morph {
namespace {

namespace fs = std::filesystem;

inline bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

// Statement i of the layout (keyword and arguments).
std::string_view statement(const ObjLayout& l, size_t i) {
  const size_t begin = l.statement_offsets[i];
  const size_t end = i + 1 < l.statement_offsets.size() ? l.statement_offsets[i + 1] : l.statements.size();
  return std::string_view(l.statements).substr(begin, end - begin);
}

// Why the layout cannot carry these positions and normals ("" when it can).
std::string mismatch(const std::vector<glm::vec3>& positions, const std::vector<glm::vec3>& normals,
                     const ObjLayout& l) {
  if (positions.size() != l.vertex_count)
    return std::to_string(positions.size()) + " positions for a layout of " + std::to_string(l.vertex_count) +
           " vertices";
  if (!l.vertex_colours.empty() && l.vertex_colours.size() != positions.size())
    return std::to_string(l.vertex_colours.size()) + " colours for " + std::to_string(positions.size()) + " vertices";
  if (normals.size() != (l.hasNormals() ? positions.size() : 0))
    return std::to_string(normals.size()) + " normals for " + std::to_string(positions.size()) +
           " vertices (the layout " + (l.hasNormals() ? "has" : "has no") + " normals)";
  const size_t corners = l.corner_vertex.size();
  if (l.face_offsets.empty() || l.face_offsets.back() != corners ||
      (!l.corner_texcoord.empty() && l.corner_texcoord.size() != corners) ||
      (!l.corner_has_normal.empty() && l.corner_has_normal.size() != corners) ||
      l.statement_offsets.size() != l.statement_faces.size() || l.header_statements > l.statement_faces.size())
    return "a layout whose lists disagree";
  for (uint32_t v : l.corner_vertex)
    if (v >= positions.size()) return "a corner's vertex " + std::to_string(v) + " out of range";
  for (uint32_t t : l.corner_texcoord)
    if (t != ObjLayout::kNone && t >= l.texcoord_count)
      return "a corner's texture coordinate " + std::to_string(t) + " out of range";
  for (size_t i = 0; i < positions.size(); ++i) {
    const glm::vec3& p = positions[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      return "vertex " + std::to_string(i) + " has a non-finite coordinate";
  }
  for (size_t i = 0; i < normals.size(); ++i) {
    const glm::vec3& n = normals[i];
    if (!std::isfinite(n.x) || !std::isfinite(n.y) || !std::isfinite(n.z))
      return "normal " + std::to_string(i) + " has a non-finite coordinate";
  }
  return {};
}

// The polygons, each preceded by the statements that came before it.
void appendFaces(std::string* text, const ObjLayout& l) {
  size_t next = 0;  // the next statement
  const size_t faces = l.faceCount();
  for (size_t f = 0; f <= faces; ++f) {
    for (; next < l.statement_faces.size() && l.statement_faces[next] <= f; ++next) {
      if (next < l.header_statements) continue;  // written at the top
      text->append(statement(l, next));
      *text += '\n';
    }
    if (f == faces) break;
    *text += 'f';
    for (uint32_t c = l.face_offsets[f]; c < l.face_offsets[f + 1]; ++c) {
      const uint64_t v = uint64_t{l.corner_vertex[c]} + 1;
      *text += ' ';
      io_detail::appendIndex(text, v);
      const bool has_t = !l.corner_texcoord.empty() && l.corner_texcoord[c] != ObjLayout::kNone;
      const bool has_n = !l.corner_has_normal.empty() && l.corner_has_normal[c] != 0;
      if (has_t || has_n) *text += '/';
      if (has_t) io_detail::appendIndex(text, uint64_t{l.corner_texcoord[c]} + 1);
      if (has_n) {
        *text += '/';
        io_detail::appendIndex(text, v);  // one fresh normal per vertex
      }
    }
    *text += '\n';
  }
}

}  // namespace

void relocateMaterialLibraries(const std::string& obj_path, const std::string& frame_folder, ObjLayout* layout) {
  std::error_code ec;
  const std::string from_folder = io_detail::folderOf(obj_path);
  const std::string to_folder = fs::weakly_canonical(fs::absolute(frame_folder, ec), ec).string();
  if (ec) return;
  ObjLayout& l = *layout;
  std::string statements;
  std::vector<size_t> offsets;
  for (size_t i = 0; i < l.statement_offsets.size(); ++i) {
    offsets.push_back(statements.size());
    const std::string_view s = statement(l, i);
    if (s.substr(0, 6) != "mtllib" || (s.size() > 6 && !isBlank(s[6]))) {
      statements.append(s);
      continue;
    }
    // `mtllib a.mtl b.mtl`: names separated by blanks.
    statements += "mtllib";
    for (size_t p = 6; p < s.size();) {
      while (p < s.size() && isBlank(s[p])) ++p;
      size_t e = p;
      while (e < s.size() && !isBlank(s[e])) ++e;
      if (e > p) statements += " " + io_detail::relocated(std::string(s.substr(p, e - p)), from_folder, to_folder);
      p = e;
    }
  }
  l.statements = std::move(statements);
  l.statement_offsets = std::move(offsets);
}

Status writeObjFrame(const std::string& path, const std::vector<glm::vec3>& positions,
                     const std::vector<glm::vec3>& normals, const ObjLayout& layout, const std::string& comment) {
  if (const std::string why = mismatch(positions, normals, layout); !why.empty())
    return Status::failure(path + ": cannot write the frame: " + why);
  std::string text;
  text.reserve(positions.size() * (normals.empty() ? 40 : 80) + layout.texcoord_lines.size() +
               layout.corner_vertex.size() * 16 + layout.statements.size() + comment.size() + 64);
  io_detail::appendComment(&text, comment);
  for (size_t i = 0; i < layout.header_statements && i < layout.statement_offsets.size(); ++i) {
    text.append(statement(layout, i));
    text += '\n';
  }
  if (layout.vertex_colours.empty()) {
    io_detail::appendVectors(&text, "v ", positions);
  } else {
    for (size_t i = 0; i < positions.size(); ++i) {
      const glm::vec3 &p = positions[i], &c = layout.vertex_colours[i];
      text += 'v';
      for (float value : {p.x, p.y, p.z, c.x, c.y, c.z}) {
        text += ' ';
        io_detail::appendFloat(&text, value);
      }
      text += '\n';
    }
  }
  text += layout.texcoord_lines;
  io_detail::appendVectors(&text, "vn ", normals);
  appendFaces(&text, layout);
  return writeFileAtomic(path, text);
}

}  // namespace morph
