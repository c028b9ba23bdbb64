// morph/straight_paths.h — how many vertices a Morph sends along straight
// lines (or the paper's fallback circles) where its method promised arcs,
// and why: what `morph run` says when a method quietly collapses into
// linear (docs/methods.md, "When arcs become lines").
#pragma once

#include <cstddef>
#include <string>

#include "morph/mesh.h"
#include "morph/morph.h"

namespace morph {

/// The likely cause, checked in this order.
enum class StraightCause : unsigned char {
  None,           ///< few straight paths (or the method is linear or arap)
  Scale,          ///< the meshes' size is outside the float range the arcs hold
  FarFromOrigin,  ///< the meshes lie so far from the origin that float positions lose their detail
  InsideOut,      ///< a closed mesh wound inside out (negative volume)
  HalfTurn,       ///< the pair turns by (nearly) half a turn as a whole
  Other,          ///< none of the above: the method's circles are undefined there
};

/// What straightPaths() found.
struct StraightPaths {
  size_t moving = 0;    ///< vertices with P' ≠ P (those that stay put are no collapse)
  size_t straight = 0;  ///< moving vertices every segment of whose record is a straight line
  size_t fallback = 0;  ///< vertices on the paper's fallback circles (side by a donor's sense)
  double turn_degrees = 0.0;  ///< the best-fit rotation of the whole pair (Kabsch), in degrees
  StraightCause cause = StraightCause::None;
  /// With a cause: one line without a trailing newline, e.g. "uniform sends
  /// 50 of 194 moving vertices (26 %) along straight lines: the pair turns by
  /// 180°, where its circles are undefined; try --method keyed".
  std::string message;
};

/// The fraction of moving vertices on straight lines or fallback circles
/// above which straightPaths() gives a cause and a message.
constexpr double kStraightPathsShare = 0.03;

/// Counts `morph`'s straight and fallback vertices from its plan and, when
/// they are more than kStraightPathsShare of the moving vertices, names the
/// likely cause and a better choice. `pair` is the one `morph` was made
/// from. Linear and arap (the reference, a solve per frame) never report.
StraightPaths straightPaths(const MeshPair& pair, const Morph& morph);

/// "none", "scale", "far_from_origin", "inside_out", "half_turn" or "other"
/// (report.json's straight_paths.cause).
const char* toString(StraightCause cause);

}  // namespace morph
