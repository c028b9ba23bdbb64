// fuzz/fuzz_common.h — what every fuzz target checks beyond "no crash".
//
// A violated property prints one line naming it and traps, so libFuzzer saves
// the input as a crash. The properties:
//  - a reader that fails says why in one line that starts with the file's path
//    (morph/io.h);
//  - a mesh a reader accepts passes validateMesh (the readers check everything
//    validateMesh does) and round-trips through writeObj + readObj bit for bit;
//  - an accepted pair preprocesses; t = 0 returns the initial positions and
//    t = 1 the target positions bit for bit, for every method; t = 0.5 is
//    finite when every input coordinate is below 1e6 in magnitude; two
//    buildPlan runs give bit-identical plans, two evaluations identical frames.
#pragma once

#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "morph/evaluate.h"
#include "morph/io.h"
#include "morph/mesh.h"
#include "morph/morph.h"
#include "morph/plan.h"

#define MORPH_FUZZ_CHECK(condition)                                                            \
  do {                                                                                         \
    if (!(condition)) {                                                                        \
      std::fprintf(stderr, "%s:%d: property violated: %s\n", __FILE__, __LINE__, #condition); \
      __builtin_trap();                                                                        \
    }                                                                                          \
  } while (0)

namespace morph::fuzz {

/// A private directory (mkdtemp under $TMPDIR or /tmp) holding the input
/// file(s); removed with its contents when the process exits normally. The
/// readers take paths, and glTF resolves relative URIs against the file's
/// directory, so an empty private one keeps inputs from reaching other files.
class Scratch {
 public:
  static Scratch& get() {
    static Scratch scratch;
    return scratch;
  }

  /// Writes `size` bytes to DIR/NAME (replacing it) and returns the path.
  std::string write(const std::string& name, const uint8_t* data, size_t size) {
    const std::string path = dir_ + "/" + name;
    std::FILE* file = std::fopen(path.c_str(), "wb");
    MORPH_FUZZ_CHECK(file != nullptr);
    MORPH_FUZZ_CHECK(size == 0 || std::fwrite(data, 1, size, file) == size);
    MORPH_FUZZ_CHECK(std::fclose(file) == 0);
    remember(path);
    return path;
  }

  /// A path in the directory for a writer's output.
  std::string path(const std::string& name) {
    const std::string path = dir_ + "/" + name;
    remember(path);
    return path;
  }

  /// Creates the folder DIR/NAME (removed at exit, after what is in it).
  std::string folder(const std::string& name) {
    const std::string path = dir_ + "/" + name;
    MORPH_FUZZ_CHECK(::mkdir(path.c_str(), 0700) == 0);
    folders_.push_back(path);
    return path;
  }

  /// Creates DIR/NAME as a symbolic link to `target`.
  void symlink(const std::string& target, const std::string& name) {
    MORPH_FUZZ_CHECK(::symlink(target.c_str(), path(name).c_str()) == 0);
  }

  /// Creates DIR/NAME as a FIFO that nobody writes.
  void fifo(const std::string& name) { MORPH_FUZZ_CHECK(::mkfifo(path(name).c_str(), 0600) == 0); }

 private:
  Scratch() {
    const char* tmp = std::getenv("TMPDIR");
    std::string pattern = std::string(tmp != nullptr && *tmp != 0 ? tmp : "/tmp") + "/morph-fuzz-XXXXXX";
    MORPH_FUZZ_CHECK(::mkdtemp(pattern.data()) != nullptr);
    dir_ = pattern;
  }
  ~Scratch() {
    for (const std::string& file : files_) ::unlink(file.c_str());
    for (auto it = folders_.rbegin(); it != folders_.rend(); ++it) ::rmdir(it->c_str());
    ::rmdir(dir_.c_str());
  }
  void remember(const std::string& path) {
    for (const std::string& file : files_)
      if (file == path) return;
    files_.push_back(path);
  }

  std::string dir_;
  std::vector<std::string> files_;
  std::vector<std::string> folders_;
};

/// A failed reader's message: one line, starting with "PATH:".
inline void checkFailure(const Status& status, const std::string& path) {
  MORPH_FUZZ_CHECK(!status.ok());
  MORPH_FUZZ_CHECK(status.message.compare(0, path.size() + 1, path + ":") == 0);
  MORPH_FUZZ_CHECK(status.message.find('\n') == std::string::npos);
  MORPH_FUZZ_CHECK(status.message.size() > path.size() + 1);
}

inline bool sameBits(const void* a, const void* b, size_t bytes) {
  return bytes == 0 || std::memcmp(a, b, bytes) == 0;
}

inline bool sameMesh(const Mesh& a, const Mesh& b) {
  return a.positions.size() == b.positions.size() && a.triangles.size() == b.triangles.size() &&
         sameBits(a.positions.data(), b.positions.data(), a.positions.size() * sizeof(glm::vec3)) &&
         sameBits(a.triangles.data(), b.triangles.data(), a.triangles.size() * sizeof(Triangle));
}

/// writeObj then readObj gives the same mesh, bit for bit (9 digits round-trip
/// a float; triangles are written as 3-corner faces).
inline void checkObjRoundTrip(const Mesh& mesh) {
  const std::string path = Scratch::get().path("roundtrip.obj");
  MORPH_FUZZ_CHECK(writeObj(path, mesh.positions, mesh.triangles, "fuzz").ok());
  Mesh back;
  MORPH_FUZZ_CHECK(readObj(path, &back).ok());
  MORPH_FUZZ_CHECK(sameMesh(mesh, back));
}

inline bool moderate(const std::vector<glm::vec3>& positions) {
  for (const glm::vec3& p : positions)
    for (int c = 0; c < 3; ++c)
      if (!(std::fabs(p[c]) < 1e6f)) return false;
  return true;
}

inline bool allFinite(const std::vector<glm::vec3>& positions) {
  for (const glm::vec3& p : positions)
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) return false;
  return true;
}

inline bool samePlan(const Plan& a, const Plan& b) {
  if (a.records.size() != b.records.size() || a.axes.size() != b.axes.size() ||
      a.targets.size() != b.targets.size() || a.report.trials.size() != b.report.trials.size() || a.report.chosen != b.report.chosen ||
      a.report.missing_normals != b.report.missing_normals)
    return false;
  if (!sameBits(a.records.data(), b.records.data(), a.records.size() * sizeof(gpu::MorphArcRecord)) ||
      !sameBits(a.axes.data(), b.axes.data(), a.axes.size() * sizeof(uint32_t)) ||
      !sameBits(a.targets.data(), b.targets.data(), a.targets.size() * sizeof(glm::vec3)) ||
      !sameBits(&a.report.volume_initial, &b.report.volume_initial, sizeof(double)) ||
      !sameBits(&a.report.volume_target, &b.report.volume_target, sizeof(double)))
    return false;
  for (size_t i = 0; i < a.report.trials.size(); ++i)
    if (!sameBits(&a.report.trials[i].volume_half, &b.report.trials[i].volume_half, sizeof(double))) return false;
  return true;
}

/// Preprocesses `pair` with `options` twice and evaluates every method at
/// t = 0, 0.5, 1 (twice at 0.5), checking the properties in the file comment.
inline void checkPlan(const MeshPair& pair, const PlanOptions& options) {
  Plan plan, again;
  const Status built = buildPlan(pair, options, &plan);
  if (options.centres == Centres::ArapMidpoint && !built) {
    // The one documented failure (arap/arap.h): a stiffness matrix that is
    // not positive definite in floating point (near-degenerate triangles).
    // It must be one line, say so, and be reproducible.
    MORPH_FUZZ_CHECK(built.message.find('\n') == std::string::npos);
    MORPH_FUZZ_CHECK(built.message.rfind("arap: ", 0) == 0);
    MORPH_FUZZ_CHECK(!buildPlan(pair, options, &again).ok());
    return;
  }
  MORPH_FUZZ_CHECK(built.ok());
  MORPH_FUZZ_CHECK(buildPlan(pair, options, &again).ok());
  MORPH_FUZZ_CHECK(samePlan(plan, again));
  const size_t n = pair.vertexCount();
  MORPH_FUZZ_CHECK(plan.vertexCount() == n && plan.axes.size() == n && plan.targets.size() == n);
  MORPH_FUZZ_CHECK(plan.report.chosen < plan.report.trials.size());
  const size_t bytes = n * sizeof(glm::vec3);
  const bool finiteExpected = moderate(pair.from) && moderate(pair.to);
  for (Evaluation method : {Evaluation::Projection, Evaluation::Uniform, Evaluation::Linear}) {
    MORPH_FUZZ_CHECK(sameBits(evaluate(plan, 0.0f, method).data(), pair.from.data(), bytes));
    MORPH_FUZZ_CHECK(sameBits(evaluate(plan, 1.0f, method).data(), pair.to.data(), bytes));
    const std::vector<glm::vec3> half = evaluate(plan, 0.5f, method);
    MORPH_FUZZ_CHECK(sameBits(evaluate(again, 0.5f, method).data(), half.data(), bytes));
    if (finiteExpected) MORPH_FUZZ_CHECK(allFinite(half));
  }
}

/// The default options with `planes` candidate planes (3, 9 or 12).
inline PlanOptions optionsWithPlanes(int planes) {
  PlanOptions options;
  options.planes = candidatePlanes(planes);
  return options;
}

/// A mesh a reader accepted: it is valid, round-trips through OBJ, and morphs
/// (to `to`, or to itself turned by 90° about z — exact in float) with the
/// default 12 planes.
inline void checkAcceptedMesh(const Mesh& mesh) {
  MORPH_FUZZ_CHECK(validateMesh(mesh).ok());
  checkObjRoundTrip(mesh);
  Mesh turned = mesh;
  for (glm::vec3& p : turned.positions) p = glm::vec3(-p.y, p.x, p.z);
  MeshPair pair;
  MORPH_FUZZ_CHECK(validatePair(mesh, turned, &pair).ok());
  checkPlan(pair, optionsWithPlanes(12));
}

}  // namespace morph::fuzz
