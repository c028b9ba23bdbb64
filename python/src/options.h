// python/src/options.h — the keyword arguments of morph.Morph and morph.Rig
// as the engine's MethodSpec and PlanOptions; every bad name or value is a
// ValueError with one line.
#pragma once

#include <string>

#include <pybind11/pybind11.h>

#include "morph/morph.h"

namespace morph::python {

namespace py = pybind11;

/// The method by name (morph::parseMethod; its message on failure).
MethodSpec methodByName(const std::string& name);

/// PlanOptions from the keywords: `planes` is 3, 9 or 12 (candidatePlanes),
/// one normal (x, y, z) or K normals as a (K, 3) array (each through
/// parsePlane); `normals` a parseNormalWeighting name; `scope` "mesh",
/// "parts" or "regions" (not "mesh" only for methods that use planes);
/// `threads` ≥ 0 (0: one per core); `segments` 1 … kMaxKeyedSegments (16; keyed).
PlanOptions planOptions(const MethodSpec& method, const py::object& planes, const std::string& normals,
                        const std::string& scope, long threads, long segments = 12);

/// `t` as the engine's float; ValueError for NaN.
float checkedT(double t, const char* name);

}  // namespace morph::python
