// morph/morph.h — the one entry point: a mesh pair and a method → a Morph that
// gives the shape at any t on the CPU, and the plan the GPU evaluates.
//
//   morph::MeshPair pair;                       // morph/mesh.h validatePair
//   morph::MethodSpec method;                   // uniform unless parsed
//   if (morph::Status s = morph::parseMethod("axis", &method); !s) …
//   morph::Morph m;
//   if (morph::Status s = morph::Morph::create(pair, method, {}, &m); !s) …
//   std::vector<glm::vec3> half = m.frame(0.5f);   // the CPU reference
//   const morph::Plan& plan = m.plan();             // for morph/vk/embed.h
//
// Every command of the `morph` executable, the pictures and the benchmarks
// go through this header: the method names are decoded here and nowhere else.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "morph/mesh.h"
#include "morph/plan.h"
#include "morph/status.h"

namespace morph {

/// The methods, in the order `morph` lists them.
enum class MethodId : uint32_t {
  Linear,    ///< straight lines (1 − t)·P + t·P' (the paper's eq. 14–16): the baseline
  Paper,     ///< the paper as written: its arcs, central projection of the chord point (eq. 17–19)
  Uniform,   ///< the paper's arcs at constant angular speed (same plane choice as Paper)
  Axis,      ///< beyond the paper: each vertex's best-fit rotation axis, a screw motion
  Midpoint,  ///< beyond the paper: arcs through the as-rigid-as-possible t = 0.5 shape
  Arap,      ///< as-rigid-as-possible interpolation, a sparse solve per frame, CPU only
};

/// A method as the user names it, and what it means to the engine: which plan
/// it builds (Centres), how that plan's records are evaluated (Method: the
/// kernel of the CPU reference and the GPU), and whether frames come from ARAP
/// solves instead of the plan.
struct MethodSpec {
  MethodId id = MethodId::Uniform;

  /// "linear", "paper", "uniform", "axis", "midpoint" or "arap".
  const char* name() const;
  /// How the plan's records are evaluated: Paper for paper, Linear for linear,
  /// Uniform for every other method.
  Method kernel() const;
  /// Where the plan's circle centres come from.
  Centres centres() const;
  /// True for linear, paper and uniform: the paper's pipeline, which chooses
  /// transformation planes (PlanOptions::planes, scope) by volume.
  bool usesPlanes() const;
  /// False for arap alone: its frames are ARAP solves, not a plan's arcs, so
  /// there is nothing for the GPU kernel to evaluate.
  bool hasGpuPlan() const;
  /// True for midpoint and arap, whose preprocessing factorises the ARAP
  /// system (and can fail where that factorisation does).
  bool solvesArap() const;

  bool operator==(const MethodSpec& other) const { return id == other.id; }
  bool operator!=(const MethodSpec& other) const { return id != other.id; }
};

/// Every method, in MethodId order.
const std::vector<MethodSpec>& allMethods();
/// "linear, paper, uniform, axis, midpoint or arap", for messages and --help.
std::string methodNames();
/// The method used when none is named.
MethodSpec defaultMethod();
/// A method from its name; fails with "'NAME' is not linear, paper, …".
Status parseMethod(const std::string& name, MethodSpec* out);
/// A comma-separated list such as "linear,paper,uniform" (no spaces, no
/// repeats, at least one); errors name the bad entry and the list.
Status parseMethodList(const std::string& list, std::vector<MethodSpec>* out);

/// One morph of one mesh pair by one method: its preprocessing, done once by
/// create(), and the shape at any t. Holds its own copy of what it needs (the
/// pair may go away). Movable, not copyable; const calls may run concurrently.
class Morph {
 public:
  Morph();
  ~Morph();
  Morph(Morph&&) noexcept;
  Morph& operator=(Morph&&) noexcept;

  /// Runs the method's preprocessing on `pair` with `options` (their
  /// `centres` is set by the method): the paper's plane choice (linear,
  /// paper, uniform), the per-vertex axes (axis), one ARAP solve for the
  /// midpoint arcs (midpoint), or the ARAP factorisation and, from it, the
  /// midpoint plan (arap). Fails with one line (an empty plane list, an ARAP
  /// factorisation that fails: "arap: …"); writes nothing to *out then.
  static Status create(const MeshPair& pair, const MethodSpec& method, const PlanOptions& options, Morph* out);

  const MethodSpec& method() const;
  /// The options it was created with, `centres` as the method set it.
  const PlanOptions& options() const;
  size_t vertexCount() const;

  /// The shape at t on the CPU: writes vertexCount() positions to `out`
  /// (caller-owned). t ≤ 0 gives the initial positions and t ≥ 1 the target
  /// positions, bit for bit. For every method but arap this is
  /// morph/evaluate.h evaluate(plan(), t, kernel()), the reference the GPU is
  /// checked against; for arap, an ARAP solve rounded to float.
  void frame(float t, glm::vec3* out) const;
  std::vector<glm::vec3> frame(float t) const;

  /// The plan (records the GPU kernel evaluates with kernel(), and the
  /// preprocessing's report). For arap, the midpoint plan built from the same
  /// factorisation: its arcs are the GPU's nearest to ARAP's path, but arap's
  /// frames do not come from it (hasGpuPlan() is false).
  const Plan& plan() const;
  Method kernel() const { return method().kernel(); }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace morph
