// python/src/arrays.h — numpy arrays in and out of the engine's types.
//
// Input policy (docs/python.md "Errors"): positions are (N, 3) arrays of
// float32, or float64 rounded to the nearest float32; triangles are (T, 3)
// arrays of any integer type, every index in [0, 2^32 − 1] (the engine checks
// index < V itself). Any strides are accepted: the engine keeps its own float
// copy of every input, so reading a non-contiguous or float64 array costs no
// copy beyond that one. Anything else is a ValueError naming the argument:
// "v_from: expected float32 or float64 values, got int64". Values (NaN,
// infinities, indices past the vertex count) are left to the engine's own
// checks (validatePair) and their messages.
//
// Output: new C-contiguous float32 arrays the engine writes into directly.
#pragma once

#include <string>
#include <vector>

#include <glm/vec3.hpp>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "morph/mesh.h"
#include "morph/status.h"

namespace morph::python {

namespace py = pybind11;

/// Raises ValueError with the status's message when it failed.
void throwValueError(const Status& status);
/// Raises RuntimeError with the status's message when it failed.
void throwRuntimeError(const Status& status);

/// An (N, 3) float32 or float64 array (or anything numpy turns into one) as
/// positions; ValueError "NAME: …" on a wrong dtype or shape.
std::vector<glm::vec3> toPositions(const py::handle& array, const char* name);

/// An (T, 3) integer array as triangles; ValueError "NAME: …" on a wrong
/// dtype or shape, or an index below 0 or above 2^32 − 1.
std::vector<Triangle> toTriangles(const py::handle& array, const char* name);

/// A 1-D sequence of numbers as doubles (ValueError "NAME: …" otherwise).
std::vector<double> toDoubles(const py::handle& sequence, const char* name);

/// A new (rows, 3) float32 array, C-contiguous, uninitialised.
py::array_t<float> newPositions(size_t rows);

/// `out` checked as a writable, C-contiguous (rows, 3) float32 array: its
/// first float; ValueError "out: …" otherwise.
float* checkedOut(const py::handle& out, size_t rows);

/// Moves `values` into a new (values.size(), 3) array that owns them (no copy).
py::array_t<float> ownPositions(std::vector<glm::vec3>&& values);
py::array_t<uint32_t> ownTriangles(std::vector<Triangle>&& values);
py::array_t<double> ownDoubles(std::vector<double>&& values);

}  // namespace morph::python
