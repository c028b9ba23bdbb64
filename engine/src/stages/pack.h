// stages/pack.h — packing one vertex's arc into the plan's record
// (morph/plan_layout.h), and completing a plan of one trial. Every builder
// (paper/, axis/, arap/) packs through here.
#pragma once

#include <cstdint>

#include <glm/vec3.hpp>

#include "morph/mesh.h"
#include "morph/plan.h"
#include "stages/circle.h"

namespace morph {

/// Packs one vertex's arc into its record and axis word. `p` is the vertex's
/// initial position (copied bit for bit), `p_target` its target. A linear arc,
/// θ rounding to 0 in float, or a radius outside [2^-60, 2^60] (where the
/// float evaluation would leave float's normal range) becomes a line
/// (MORPH_KIND_LINE); θ is clamped below π in float.
void packArc(const Arc& arc, const glm::vec3& p, const glm::vec3& p_target, uint32_t kind,
             gpu::MorphArcRecord* record, uint32_t* axis_word);

struct Boundary;  // stages/volume.h
/// Completes a plan built without candidate planes (Centres::VertexAxis,
/// Centres::ArapMidpoint, Centres::ArapKeys) whose records, axes and targets
/// are filled: sets its initial and target capped volumes (over `boundary`,
/// found for pair.triangles), `trial`'s t = 0.5 volume (by `evaluation`) and
/// deviation, and makes `trial` its single, chosen trial.
void finishSingleTrial(const MeshPair& pair, const Boundary& boundary, PlaneTrial trial, Plan* plan,
                       Evaluation evaluation = Evaluation::Uniform);

}  // namespace morph
