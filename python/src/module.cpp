// python/src/module.cpp — the `morph` Python module (docs/python.md): numpy
// arrays in and out of the public Morph API (morph/morph.h, morph/rig.h,
// morph/quality.h, morph/io.h). The classes live in morph_object.cpp and
// rig_object.cpp; this file adds the free functions.
#include <cerrno>
#include <cstring>
#include <utility>

#include <pybind11/stl.h>

#include "arrays.h"
#include "bindings.h"
#include "morph/io.h"
#include "morph/morph.h"

namespace morph::python {
namespace {

std::vector<std::string> methods() {
  std::vector<std::string> names;
  for (const MethodSpec& m : allMethods()) names.push_back(m.name());
  return names;
}

// readMesh's failure: "PATH: cannot open (…)" or "PATH: cannot read (…)" as
// OSError (FileNotFoundError, PermissionError, IsADirectoryError by the
// reason), anything else as ValueError.
[[noreturn]] void throwReadFailure(const std::string& path, const std::string& message) {
  if (message.rfind(path + ": cannot open (", 0) != 0 && message.rfind(path + ": cannot read (", 0) != 0)
    throw py::value_error(message);
  const char* type = "OSError";
  for (const auto& [code, name] : {std::pair{ENOENT, "FileNotFoundError"}, std::pair{EACCES, "PermissionError"},
                                   std::pair{EISDIR, "IsADirectoryError"}})
    if (message == path + ": cannot open (" + std::strerror(code) + ")") type = name;
  const py::object error = py::module_::import("builtins").attr(type)(message);
  PyErr_SetObject(reinterpret_cast<PyObject*>(Py_TYPE(error.ptr())), error.ptr());
  throw py::error_already_set();
}

// (positions, triangles) of a mesh file; `path` a str, bytes or os.PathLike.
py::tuple readMeshFile(const py::object& path) {
  const std::string name = py::bytes(py::module_::import("os").attr("fsencode")(path));
  Mesh mesh;
  Status status;
  {
    py::gil_scoped_release release;
    status = readMesh(name, &mesh);
  }
  if (!status) throwReadFailure(name, status.message);
  return py::make_tuple(ownPositions(std::move(mesh.positions)), ownTriangles(std::move(mesh.triangles)));
}

}  // namespace
}  // namespace morph::python

PYBIND11_MODULE(morph, m) {
  using namespace morph::python;
  m.doc() = R"doc(
Morph one triangle mesh into another along circular arcs (the morph C++
engine's public API, numpy in and numpy out).

    import morph
    v0, tris = morph.read_mesh("from.obj")
    v1, _ = morph.read_mesh("to.obj")
    m = morph.Morph(v0, v1, tris, method="uniform")
    half = m.frame(0.5)          # (V, 3) float32

See docs/python.md for the error policy and the timing.
)doc";
  m.attr("__version__") = MORPH_VERSION;
  m.def("methods", &methods, R"doc(
The method names, in the order `morph` lists them: linear, paper, uniform,
axis, midpoint, keyed, arap.
)doc");
  m.def("read_mesh", &readMeshFile, py::arg("path"), R"doc(
Reads an .obj or .ply file (morph::readMesh: polygons split into fans from
their first corner) into (positions, triangles): a (V, 3) float32 array and a
(T, 3) uint32 array. Raises OSError when the file cannot be opened and
ValueError for anything else, with the reader's one-line message
("PATH: line 3: ...").
)doc");
  bindMorph(m);
  bindRig(m);
}
