// python/src/bindings.h — what each source file adds to the `morph` module.
#pragma once

#include <pybind11/pybind11.h>

namespace morph::python {

namespace py = pybind11;

/// morph.Morph (morph_object.cpp).
void bindMorph(py::module_& m);
/// morph.Rig (rig_object.cpp).
void bindRig(py::module_& m);

}  // namespace morph::python
