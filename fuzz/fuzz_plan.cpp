// libFuzzer target: validatePair and the preprocessing on arbitrary mesh pairs
// given as raw numbers. The bytes are read front to back, little-endian,
// zeros past the end:
//   flags (1 byte): bits 0–1 how coordinates are coded — 0 raw float bits
//     (NaN, Inf, denormals, huge), 1 int16 / 256, 2 int8 (a small grid, many
//     degenerate faces), 3 int8 · 2^-20 (tiny meshes); bit 2: the target is
//     the initial shape turned (angle and axis from the next byte) instead of
//     its own coordinates; bit 3: the target's triangle list differs in one
//     index; bits 4–5: normal weighting; bit 6: per-vertex axis centres (ARAP-midpoint arcs when the triangle count is odd)
//     instead of the paper's; bit 7: the target has one vertex more;
//   vertex count n (a byte, mod 65), triangle count m (a byte, mod 129), then
//   3m indices (a byte each: below 250 → byte mod n, else n + byte − 250, out
//   of range), then the 3n coordinates of the initial shape (4, 2 or 1 bytes
//   each), then either the turn (a byte: bits 0–1 the axis x, y, z or
//   (1,1,1)/√3, bits 2–7 the angle in 64ths of a turn) or the target's 3n
//   coordinates.
// Checks: validatePair accepts exactly when n, m ≥ 1, every index < n, every
// coordinate finite and the connectivity the same, and otherwise says why in
// one line; an accepted pair, with 3, 9 and 12 candidate planes, passes
// checkPlan (fuzz_common.h): endpoints bit for bit, finite at t = 0.5 for
// |coordinates| < 1e6, bit-identical plans and frames on a second run.
// Seeds: fuzz/corpus/plan/.
#include <cfloat>
#include <cmath>

#include "fuzz_common.h"

namespace {

// Takes values from the front of the input; zeros once it is used up.
class Input {
 public:
  Input(const uint8_t* data, size_t size) : p_(data), end_(data + size) {}

  template <class T>
  T take() {
    unsigned char bytes[sizeof(T)] = {};
    for (unsigned char& b : bytes)
      if (p_ != end_) b = *p_++;
    T value;
    std::memcpy(&value, bytes, sizeof value);
    return value;
  }

 private:
  const uint8_t* p_;
  const uint8_t* end_;
};

float coordinate(Input* in, unsigned coding) {
  switch (coding) {
    case 0: return in->take<float>();
    case 1: return static_cast<float>(in->take<int16_t>()) / 256.0f;
    case 2: return static_cast<float>(in->take<int8_t>());
    default: return std::ldexp(static_cast<float>(in->take<int8_t>()), -20);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace morph;
  Input in(data, size);
  const uint8_t flags = in.take<uint8_t>();
  const unsigned coding = flags & 3u;
  const bool turned = (flags & 4u) != 0;
  const bool otherTriangles = (flags & 8u) != 0;
  const NormalWeighting weighting = static_cast<NormalWeighting>((flags >> 4) & 3u);
  const bool vertexAxis = (flags & 64u) != 0;
  const bool extraVertex = (flags & 128u) != 0;
  const uint32_t n = in.take<uint8_t>() % 65u;
  const uint32_t m = in.take<uint8_t>() % 129u;

  Mesh from, to;
  bool indicesValid = true;
  for (uint32_t t = 0; t < m; ++t) {
    Triangle triangle;
    for (uint32_t& index : triangle) {
      const uint8_t byte = in.take<uint8_t>();
      index = byte < 250 && n > 0 ? byte % n : n + (byte >= 250 ? byte - 250u : 0u);
      indicesValid = indicesValid && index < n;
    }
    from.triangles.push_back(triangle);
  }
  to.triangles = from.triangles;
  if (otherTriangles && m > 0) to.triangles[m / 2][1] ^= 1u;
  const bool sameTriangles = from.triangles == to.triangles;

  for (uint32_t v = 0; v < n; ++v) {
    const float x = coordinate(&in, coding), y = coordinate(&in, coding), z = coordinate(&in, coding);
    from.positions.emplace_back(x, y, z);
  }
  if (turned) {
    const uint8_t byte = in.take<uint8_t>();
    const double angle = (byte >> 2) * (2.0 * kPi / 64.0);
    const double c = std::cos(angle), s = std::sin(angle);
    const unsigned axis = byte & 3u;  // x, y, z, or (1, 1, 1)/√3
    for (const glm::vec3& p : from.positions) {
      const glm::dvec3 q(p);
      glm::dvec3 r;
      if (axis == 0) r = {q.x, c * q.y - s * q.z, s * q.y + c * q.z};
      else if (axis == 1) r = {c * q.x + s * q.z, q.y, -s * q.x + c * q.z};
      else if (axis == 2) r = {c * q.x - s * q.y, s * q.x + c * q.y, q.z};
      else {  // Rodrigues about k = (1, 1, 1)/√3
        const glm::dvec3 k(1.0 / std::sqrt(3.0));
        r = q * c + glm::cross(k, q) * s + k * glm::dot(k, q) * (1.0 - c);
      }
      // Casting an out-of-range double to float is undefined: code it as inf.
      glm::vec3 f;
      for (int i = 0; i < 3; ++i)
        f[i] = std::fabs(r[i]) <= static_cast<double>(FLT_MAX) ? static_cast<float>(r[i])
                                                                  : (r[i] > 0 ? INFINITY : -INFINITY);
      to.positions.push_back(f);
    }
  } else {
    for (uint32_t v = 0; v < n; ++v) {
      const float x = coordinate(&in, coding), y = coordinate(&in, coding), z = coordinate(&in, coding);
      to.positions.emplace_back(x, y, z);
    }
  }
  if (extraVertex) to.positions.emplace_back(0.0f, 0.0f, 0.0f);

  const bool expected = n > 0 && m > 0 && indicesValid && fuzz::allFinite(from.positions) &&
                        fuzz::allFinite(to.positions) && !extraVertex && sameTriangles;
  MeshPair pair;
  const Status status = validatePair(from, to, &pair);
  MORPH_FUZZ_CHECK(status.ok() == expected);
  if (!status) {
    MORPH_FUZZ_CHECK(status.message.find('\n') == std::string::npos);
    return 0;
  }
  MORPH_FUZZ_CHECK(pair.vertexCount() == n && pair.triangles.size() == m);
  MORPH_FUZZ_CHECK(pair.diagnostics.degenerate_triangles <= m && pair.diagnostics.isolated_vertices < n);
  for (int planes : {3, 9, 12}) {
    PlanOptions options = fuzz::optionsWithPlanes(planes);
    options.normals = weighting;
    // The single-trial builders, which use no planes: per-vertex axes, or
    // arcs through the ARAP midpoint (arap/midpoint.h) for odd triangle counts.
    if (vertexAxis) options.centres = m % 2 ? Centres::ArapMidpoint : Centres::VertexAxis;
    fuzz::checkPlan(pair, options);
    if (vertexAxis) break;  // planes are not used
  }
  return 0;
}
