// python/src/options.cpp — see options.h.
#include "options.h"

#include <cmath>

#include "arrays.h"

namespace morph::python {
namespace {

// One plane from a normal, named "(x,y,z)" by parsePlane with Python's
// shortest round-trip text of each component.
Plane planeFromNormal(double x, double y, double z) {
  std::string text;
  for (double v : {x, y, z}) text += (text.empty() ? "" : ",") + std::string(py::str(py::float_(v)));
  Plane plane;
  std::string error;
  if (!parsePlane(text, &plane, &error)) throw py::value_error("planes: " + error);
  return plane;
}

std::vector<Plane> planeList(const py::object& planes) {
  if (py::isinstance<py::bool_>(planes))
    throw py::value_error("planes: expected 3, 9 or 12, or normals, got a bool");
  if (py::isinstance<py::int_>(planes)) {
    const long count = planes.cast<long>();
    std::vector<Plane> list = candidatePlanes(count == int(count) ? int(count) : 0);
    if (list.empty()) throw py::value_error("planes must be 3, 9 or 12 (got " + std::to_string(count) + ")");
    return list;
  }
  py::array a = py::array::ensure(planes);
  if (a && a.ndim() == 1) {
    const std::vector<double> n = toDoubles(a, "planes");
    if (n.size() != 3) throw py::value_error("planes: a normal has 3 components, got " + std::to_string(n.size()));
    return {planeFromNormal(n[0], n[1], n[2])};
  }
  if (a && a.ndim() == 2 && a.shape(1) == 3 && a.shape(0) > 0) {
    const auto d = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(a);
    if (!d || (a.dtype().kind() != 'f' && a.dtype().kind() != 'i' && a.dtype().kind() != 'u'))
      throw py::value_error("planes: expected normals as numbers, got " + std::string(py::str(a.dtype())));
    std::vector<Plane> list;
    for (py::ssize_t k = 0; k < d.shape(0); ++k) list.push_back(planeFromNormal(d.at(k, 0), d.at(k, 1), d.at(k, 2)));
    return list;
  }
  throw py::value_error("planes: expected 3, 9 or 12, a normal (x, y, z) or a (K, 3) array of normals");
}

}  // namespace

MethodSpec methodByName(const std::string& name) {
  MethodSpec spec;
  throwValueError(parseMethod(name, &spec));
  return spec;
}

PlanOptions planOptions(const MethodSpec& method, const py::object& planes, const std::string& normals,
                        const std::string& scope, long threads, long segments) {
  PlanOptions options;
  if (segments < 1 || segments > long(kMaxKeyedSegments))
    throw py::value_error("segments must be between 1 and " + std::to_string(kMaxKeyedSegments) + " (got " +
                          std::to_string(segments) + ")");
  options.segments = uint32_t(segments);
  options.centres = method.centres();
  options.planes = planeList(planes);
  if (!parseNormalWeighting(normals, &options.normals))
    throw py::value_error("normals must be paper, gouraud, angle or area (got '" + normals + "')");
  if (scope == "mesh") options.scope = PlaneScope::Mesh;
  else if (scope == "parts") options.scope = PlaneScope::Parts;
  else if (scope == "regions") options.scope = PlaneScope::Regions;
  else throw py::value_error("scope must be mesh, parts or regions (got '" + scope + "')");
  if (options.scope != PlaneScope::Mesh && !method.usesPlanes())
    throw py::value_error("scope '" + scope + "' applies to method paper, uniform or linear (" + method.name() +
                          " uses no planes)");
  if (threads < 0 || threads > 65536)
    throw py::value_error("threads must be 0 (one per core) to 65536 (got " + std::to_string(threads) + ")");
  options.threads = unsigned(threads);
  return options;
}

float checkedT(double t, const char* name) {
  if (std::isnan(t)) throw py::value_error(std::string(name) + " is NaN");
  return float(t);
}

}  // namespace morph::python
