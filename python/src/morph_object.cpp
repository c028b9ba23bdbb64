// python/src/morph_object.cpp — morph.Morph: a morph::Morph and the pair it
// was made from (for its report and quality()). The GIL is released while the
// engine preprocesses, evaluates frames and measures them.
#include <chrono>
#include <cmath>
#include <mutex>

#include "arrays.h"
#include "bindings.h"
#include "device.h"
#include "morph/morph.h"
#include "morph/quality.h"
#include "options.h"
#include "report.h"

namespace morph::python {
namespace {

struct PyMorph {
  MeshPair pair;
  Morph morph;
  nlohmann::ordered_json report;  ///< planReport, made once with the Morph
  FrameDevice<vk::GpuFrames> device;
  /// quality()'s reference path, as `morph quality` makes it: an arap Morph
  /// of the same pair with the default options, built on first use.
  struct ArapPath {
    std::once_flag once;
    Morph morph;
    Status status;
  };
  mutable ArapPath arap;

  size_t vertices() const { return pair.vertexCount(); }
  /// The ARAP path's Morph, or its failure (GIL released).
  const Status& arapPath() const {
    std::call_once(arap.once, [&] { arap.status = Morph::create(pair, MethodSpec{MethodId::Arap}, {}, &arap.morph); });
    return arap.status;
  }
};

PyMorph* createMorph(const py::object& v_from, const py::object& v_to, const py::object& triangles,
                     const std::string& method, const py::object& planes, const std::string& normals,
                     const std::string& scope, long threads, long segments, const std::string& device,
                     bool validation) {
  const MethodSpec spec = methodByName(method);
  checkDevice(device, spec);
  const PlanOptions options = planOptions(spec, planes, normals, scope, threads, segments);
  Mesh from{toPositions(v_from, "v_from"), toTriangles(triangles, "triangles")};
  Mesh to{toPositions(v_to, "v_to"), {}};
  auto out = std::make_unique<PyMorph>();
  Status valid, created, opened;
  {
    py::gil_scoped_release release;
    to.triangles = from.triangles;
    valid = validatePair(from, to, &out->pair);
    if (valid) {
      from = {};
      to = {};
      const auto start = std::chrono::steady_clock::now();
      created = Morph::create(out->pair, spec, options, &out->morph);
      const double preprocess_ms =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
      if (created) {
        out->report = planReport(out->pair, out->morph, preprocess_ms);
        const Morph& m = out->morph;
        opened = out->device.open(device, [&](std::unique_ptr<vk::GpuFrames>* gpu) {
          if (!m.method().hasGpuPlan()) return Status::failure(std::string("method ") + m.method().name() +
                                                               " runs on the CPU only");
          return vk::GpuFrames::create(m.plan(), contextOptions(validation), gpu);
        });
      }
    }
  }
  throwValueError(valid);
  throwRuntimeError(created);
  throwRuntimeError(opened);
  return out.release();
}

// The shape at t on the Morph's device (GIL released).
Status deviceFrame(const PyMorph& self, float t, glm::vec3* out) {
  return self.device.frame([&](vk::GpuFrames& gpu) { return gpu.evaluate(t, self.morph.evaluation(), out); },
                           [&] { self.morph.frame(t, out); });
}

py::array_t<float> frame(const PyMorph& self, double t, const py::object& out) {
  const float tf = checkedT(t, "t");
  py::array_t<float> result;
  float* data;
  if (out.is_none()) {
    result = newPositions(self.vertices());
    data = result.mutable_data();
  } else {
    data = checkedOut(out, self.vertices());
    result = py::reinterpret_borrow<py::array_t<float>>(out);
  }
  Status s;
  {
    py::gil_scoped_release release;
    s = deviceFrame(self, tf, reinterpret_cast<glm::vec3*>(data));
  }
  throwRuntimeError(s);
  return result;
}

py::array_t<float> frames(const PyMorph& self, const py::object& ts) {
  const std::vector<double> values = toDoubles(ts, "ts");
  std::vector<float> t(values.size());
  for (size_t k = 0; k < values.size(); ++k) t[k] = checkedT(values[k], "ts: a value");
  const size_t n = self.vertices();
  py::array_t<float> result(std::vector<py::ssize_t>{py::ssize_t(t.size()), py::ssize_t(n), 3});
  glm::vec3* data = reinterpret_cast<glm::vec3*>(result.mutable_data());
  Status s;
  {
    py::gil_scoped_release release;
    for (size_t k = 0; k < t.size() && s; ++k) s = deviceFrame(self, t[k], data + k * n);
  }
  throwRuntimeError(s);
  return result;
}

py::dict quality(const PyMorph& self, long count, const py::object& reference, bool with_path) {
  if (count < 2) throw py::value_error("frames must be at least 2 (got " + std::to_string(count) + ")");
  std::vector<glm::vec3> ref;
  if (!reference.is_none()) {
    ref = toPositions(reference, "reference");
    if (ref.size() != self.vertices())
      throw py::value_error("reference: has " + std::to_string(ref.size()) + " vertices, the morph " +
                            std::to_string(self.vertices()));
    for (size_t i = 0; i < ref.size(); ++i)
      if (!std::isfinite(ref[i].x) || !std::isfinite(ref[i].y) || !std::isfinite(ref[i].z))
        throw py::value_error("reference: vertex " + std::to_string(i) + " has a non-finite coordinate");
  }
  QualityMeasures measures;
  Status path_status;
  {
    py::gil_scoped_release release;
    if (with_path) path_status = self.arapPath();
    const bool path = with_path && path_status;
    QualityMeter meter(self.pair, reference.is_none() ? nullptr : &ref);
    std::vector<glm::vec3> shape(self.vertices()), arap(path ? self.vertices() : 0);
    for (long k = 0; k < count; ++k) {
      const float t = float(k) / float(count - 1);  // as `morph quality` and `morph run`
      self.morph.frame(t, shape.data());
      if (path) self.arap.morph.frame(t, arap.data());
      meter.add(t, shape, path ? &arap : nullptr);
    }
    measures = meter.result();
  }
  if (!path_status)  // as `morph quality`: said in one line, the rest measured
    PyErr_WarnEx(PyExc_RuntimeWarning, ("no distance to the ARAP path: " + path_status.message).c_str(), 1);
  return qualityDict(std::move(measures), !reference.is_none(), with_path && path_status);
}

py::array_t<double> gpuTolerance(const PyMorph& self, double t) {
  const float tf = checkedT(t, "t");
  if (!self.morph.method().hasGpuPlan())
    throw py::value_error(std::string("method ") + self.morph.method().name() + " has no GPU evaluation");
  return ownDoubles(gpuBounds(self.morph, tf));
}

}  // namespace

void bindMorph(py::module_& m) {
  py::class_<PyMorph>(m, "Morph", R"doc(
One morph of one mesh pair by one method: the preprocessing runs once, here,
and frame(t) gives the shape at any t (the engine's CPU reference).

Morph(v_from, v_to, triangles, method="keyed", planes=12, normals="paper",
      scope="mesh", threads=0, segments=12, device="cpu", validation=False)

v_from, v_to: (V, 3) float32 arrays, the initial and the target shape (float64
    is accepted and rounded to float32; any strides). Vertex i of one
    corresponds to vertex i of the other.
triangles: (T, 3) integer array (uint32, int32, int64, …), shared by both.
method: one of morph.methods(): linear, paper, uniform, axis, midpoint, keyed
    (the default: arcs along the as-rigid-as-possible path), arap.
planes: candidate transformation planes: 3, 9 or 12 (the paper's nested
    sets), one normal (x, y, z), or a (K, 3) array of normals. Used by linear,
    paper and uniform; ignored by the others.
normals: vertex normal weighting: paper, gouraud, angle or area (linear,
    paper and uniform).
scope: which parts choose a plane of their own: "mesh" (the paper),
    "parts" (every connected part) or "regions" (parts split where the
    vertices' rotation axes differ); not "mesh" only with linear, paper, uniform.
threads: preprocessing threads, 0 for one per core (the plan is the same for
    every value).
segments: with keyed, the arc segments per vertex, 1 to 16.
device: where frame() and frames() evaluate: "cpu" (the engine's CPU
    evaluator, bit for bit), "gpu" (the Vulkan compute kernel, as
    `morph run --device gpu`: within gpu_tolerance(t) of the CPU, exact at
    t <= 0 and t >= 1) or "auto" (the GPU when a Vulkan device can be
    created and the method has a GPU plan, else the CPU). The device is the
    default of `morph run` (lavapipe if present; MORPH_DEVICE picks another).
    m.device says which one was chosen; quality() always measures CPU frames.
validation: with a GPU, enable the Khronos validation layer (with
    synchronisation validation); m.validation_messages counts its messages.

Raises ValueError for bad arrays or names (the engine's message, e.g.
"initial mesh: vertex 3 has a non-finite coordinate"; "device must be cpu,
gpu or auto (got 'x')"; device="gpu" with arap) and RuntimeError when the
preprocessing fails (e.g. "arap: ...") or device="gpu" finds no usable
device ("device gpu: no Vulkan driver found"). The GIL is released while it
runs.
)doc")
      .def(py::init(&createMorph), py::arg("v_from"), py::arg("v_to"), py::arg("triangles"),
           py::arg("method") = "keyed", py::arg("planes") = 12, py::arg("normals") = "paper",
           py::arg("scope") = "mesh", py::arg("threads") = 0,
           py::arg("segments") = int(morph::PlanOptions{}.segments),  // the engine's default
           py::arg("device") = "cpu",
           py::arg("validation") = false)
      .def("frame", &frame, py::arg("t"), py::arg("out") = py::none(), R"doc(
The shape at t as a new (V, 3) float32 array (or written into `out`, a
C-contiguous writable (V, 3) float32 array, which is returned).

t is rounded to float32, as the engine takes it; t <= 0 gives v_from and
t >= 1 gives v_to bit for bit. On the CPU the values are those of the
engine's CPU evaluator (Morph::frame), bit for bit; on the GPU within
gpu_tolerance(t) of them. NaN is a ValueError; a device error is a
RuntimeError with device="gpu" and, with "auto", a fall back to the CPU for
this and every later frame. Releases the GIL.
)doc")
      .def("frames", &frames, py::arg("ts"), R"doc(
The shapes at every t of the 1-D sequence ts, as a new (N, V, 3) float32
array: frames(ts)[k] equals frame(ts[k]). Releases the GIL.
)doc")
      .def("quality", &quality, py::arg("frames") = 41, py::arg("reference") = py::none(), py::arg("path") = true,
           R"doc(
Measures the frames at t = k/(frames - 1), k = 0 .. frames-1 (morph/quality.h
QualityMeter, as `morph quality` does, on the CPU), and returns a dict:
max_volume_deviation, max_area_deviation, max_edge_distortion (relative),
max_collapsed_triangles, and the curves t, volume, area, edge_distortion
(float64 arrays of length frames). With path (the default), the distance to
the ARAP path (an arap Morph of the same pair, default options, at the same
t; built on the first call and kept), relative to the bounding diagonal:
max_path_mean and max_path_vertex (`morph quality`'s arap mean and max) and
the curve path_mean; where ARAP's preprocessing fails, a RuntimeWarning
"no distance to the ARAP path: ..." and no path keys. With reference, a
(V, 3) shape (e.g. a sculpted t = 0.5 pose), also reference_rms,
reference_max (relative to the bounding diagonal) and reference_t (the frame
nearest t = 0.5 they were taken at). Releases the GIL.
)doc")
      .def("gpu_tolerance", &gpuTolerance, py::arg("t"), R"doc(
Per vertex, the largest distance between a conforming Vulkan
implementation's frame(t) and the CPU's (morph/vk/tolerance.h, the bound
the GPU conformance tests use), as a new (V,) float64 array: about 2^-16 to
2^-15 of the vertex's coordinates and arc radius, 0 at t <= 0 and t >= 1.
ValueError for arap (no GPU evaluation).
)doc")
      .def_property_readonly("device", [](const PyMorph& self) { return self.device.device(); },
                             R"doc(
Where frame() and frames() evaluate now: "gpu" or "cpu" (device="auto"
without a usable device, or after a device error, is "cpu").
)doc")
      .def_property_readonly("device_info", [](const PyMorph& self) { return self.device.info(); },
                             R"doc(
The device as report.json's "device" field gives it: "gpu: NAME (DRIVER)",
"cpu", or "cpu (device auto: WHY)" when device="auto" fell back.
)doc")
      .def_property_readonly("validation_messages",
                             [](const PyMorph& self) { return self.device.validationMessages(); }, R"doc(
The Vulkan validation messages seen so far (validation=True; each is also
printed to stderr); 0 on the CPU.
)doc")
      .def_property_readonly("method", [](const PyMorph& self) { return std::string(self.morph.method().name()); },
                             "The method's name, e.g. 'uniform'.")
      .def_property_readonly("vertex_count", &PyMorph::vertices, "V, the number of vertices.")
      .def_property_readonly("report", [](const PyMorph& self) { return toPython(self.report); },
                             R"doc(
The preprocessing's report as a new dict, with report.json's field names
and values (made by morph/plan_report.h, the code that writes report.json):
method, normals, vertices, triangles, degenerate_triangles,
isolated_vertices, duplicate_triangles, non_manifold_edges, missing_normals,
closed, boundary_components, volume_initial, volume_target,
volume_reference_half, planes (every trial: name, normal, volume_half,
deviation, counts), chosen_plane, counts, straight_paths (moving,
straight, fallback, turn_degrees, cause), and where the plan has them
per_part_planes (scope="parts"), regions (scope="regions"), midpoint
(midpoint, arap) and keyed (keyed); timing_ms holds preprocess
(milliseconds).
)doc")
      .def("__repr__", [](const PyMorph& self) {
        return "<morph.Morph " + std::string(self.morph.method().name()) + ", " + std::to_string(self.vertices()) +
               " vertices, plane " + self.morph.plan().report.chosenTrial().plane.name + ">";
      });
}

}  // namespace morph::python
