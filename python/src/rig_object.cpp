// python/src/rig_object.cpp — morph.Rig: a morph::Rig (morph/rig.h) built
// from numpy arrays, evaluated by evaluateRig or, with device="gpu" or
// "auto", the rig kernel (morph/vk/gpu_frames.h GpuRigFrames). The GIL is
// released while the targets' plans are built and while frames are evaluated.
#include <pybind11/stl.h>

#include "arrays.h"
#include "bindings.h"
#include "device.h"
#include "morph/rig.h"
#include "options.h"

namespace morph::python {
namespace {

struct PyRig {
  Rig rig;
  std::string method;
  FrameDevice<vk::GpuRigFrames> device;
};

// buildRig's failure as the right exception: the inputs' (validateMesh,
// validatePair, names) are ValueErrors, a plan's failure a RuntimeError.
[[noreturn]] void throwRigFailure(const Status& s, const Mesh& neutral, const std::vector<NamedMesh>& targets) {
  if (s.message.rfind("neutral mesh: ", 0) == 0 || s.message == "a target has an empty name")
    throw py::value_error(s.message);
  for (const NamedMesh& t : targets) {
    if (s.message.rfind(t.name + ": ", 0) != 0) continue;
    MeshPair pair;
    if (!validatePair(neutral, t.mesh, &pair)) throw py::value_error(s.message);
  }
  throw std::runtime_error(s.message);
}

PyRig* createRig(const py::object& neutral, const py::dict& targets, const py::object& triangles,
                 const std::string& method, const py::object& planes, const std::string& normals, long threads,
                 long segments, const std::string& device, bool validation) {
  const MethodSpec spec = methodByName(method);
  checkDeviceName(device);
  if (spec.id == MethodId::Midpoint || spec.id == MethodId::Arap)
    throw py::value_error("a rig's method must be keyed, paper, uniform, linear or axis (got '" + method + "')");
  const PlanOptions options = planOptions(spec, planes, normals, "mesh", threads, segments);
  Mesh base{toPositions(neutral, "neutral"), toTriangles(triangles, "triangles")};
  std::vector<NamedMesh> meshes;
  for (const auto& [key, value] : targets) {
    if (!py::isinstance<py::str>(key)) throw py::value_error("targets: every name must be a str");
    const std::string name = key.cast<std::string>();
    const std::string what = "targets['" + name + "']";
    meshes.push_back({name, {toPositions(value, what.c_str()), base.triangles}});
  }
  auto out = std::make_unique<PyRig>();
  out->method = spec.name();
  Status built, opened;
  {
    py::gil_scoped_release release;
    built = buildRig(base, meshes, options, spec.evaluation(), &out->rig);
    if (built) {
      const Rig& rig = out->rig;
      opened = out->device.open(device, [&](std::unique_ptr<vk::GpuRigFrames>* gpu) {
        return vk::GpuRigFrames::create(rig, contextOptions(validation), gpu);
      });
    }
  }
  if (!built) throwRigFailure(built, base, meshes);
  throwRuntimeError(opened);
  return out.release();
}

// The weights, one per target: from a dict by name (absent: 0) or a sequence.
std::vector<float> weightVector(const PyRig& self, const py::object& weights) {
  const size_t k = self.rig.targets.size();
  std::vector<float> w(k, 0.0f);
  if (py::isinstance<py::dict>(weights)) {
    for (const auto& [key, value] : weights.cast<py::dict>()) {
      const std::string name = py::str(key);
      size_t i = 0;
      while (i < k && self.rig.targets[i].name != name) ++i;
      if (i == k) throw py::value_error("weights: no target '" + name + "' in the rig");
      try {
        w[i] = float(value.cast<double>());
      } catch (const py::cast_error&) {
        throw py::value_error("weights: '" + name + "' is not a number");
      }
    }
    return w;
  }
  const std::vector<double> values = toDoubles(weights, "weights");
  if (values.size() != k)
    throw py::value_error("weights: expected " + std::to_string(k) + " (one per target), got " +
                          std::to_string(values.size()));
  for (size_t i = 0; i < k; ++i) w[i] = float(values[i]);
  return w;
}

py::array_t<float> rigFrame(const PyRig& self, const py::object& weights, const py::object& out) {
  const std::vector<float> w = weightVector(self, weights);
  py::array_t<float> result;
  float* data;
  if (out.is_none()) {
    result = newPositions(self.rig.vertexCount());
    data = result.mutable_data();
  } else {
    data = checkedOut(out, self.rig.vertexCount());
    result = py::reinterpret_borrow<py::array_t<float>>(out);
  }
  Status s;
  {
    py::gil_scoped_release release;
    glm::vec3* positions = reinterpret_cast<glm::vec3*>(data);
    s = self.device.frame([&](vk::GpuRigFrames& gpu) { return gpu.evaluate(w, positions); },
                          [&] { evaluateRig(self.rig, w.data(), positions); });
  }
  throwRuntimeError(s);
  return result;
}

py::array_t<double> rigTolerance(const PyRig& self, const py::object& weights) {
  const std::vector<float> w = weightVector(self, weights);
  std::vector<double> bounds;
  {
    py::gil_scoped_release release;
    bounds = gpuRigBounds(self.rig, w);
  }
  return ownDoubles(std::move(bounds));
}

py::dict rigPlanes(const PyRig& self) {
  py::dict d;
  for (const RigTarget& t : self.rig.targets) d[py::str(t.name)] = t.plane;
  return d;
}

}  // namespace

void bindRig(py::module_& m) {
  py::class_<PyRig>(m, "Rig", R"doc(
A face rig: a neutral mesh and named targets, each morphed along its own plan
(neutral -> target), blended per frame by one weight per target
(morph/rig.h).

Rig(neutral, targets, triangles, method="keyed", planes=12, normals="paper",
    threads=0, segments=2, device="cpu", validation=False)

neutral: (V, 3) float32 array (float64 accepted, rounded).
targets: dict name -> (V, 3) array, in the order frame()'s weight sequences use.
triangles: (T, 3) integer array, shared by every shape.
method: keyed (an ARAP interpolation per target: slower to build, K records
per entry), paper, uniform, linear or axis (not midpoint or arap).
planes, normals, threads, segments: as for morph.Morph.
device: where frame() evaluates: "cpu" (evaluateRig, the reference), "gpu"
    (the rig kernel, as `morph rig --device gpu`: within gpu_tolerance(w) of
    the CPU) or "auto" (the GPU when a Vulkan device can be created, else the
    CPU); rig.device says which. validation: as for morph.Morph.

A frame with one weight w > 0 (the others 0) is that target's plan at t = w,
bit for bit, on the vertices the target moves
(morph.Morph(neutral, target, triangles, method, segments=...).frame(w));
the vertices it does not move stay at their neutral positions exactly. For
keyed, "moves" includes moving on the way and coming back (ARAP bends more
of the mesh than the target changes), so the frame is the Morph's on every
vertex.
Raises ValueError for bad arrays, names, weights or device; RuntimeError when a
target's plan fails or device="gpu" finds no usable device ("device gpu: no
Vulkan device: ...").
)doc")
      .def(py::init(&createRig), py::arg("neutral"), py::arg("targets"), py::arg("triangles"),
           py::arg("method") = "keyed", py::arg("planes") = 12, py::arg("normals") = "paper",
           py::arg("threads") = 0, py::arg("segments") = 2, py::arg("device") = "cpu",
           py::arg("validation") = false)
      .def("frame", &rigFrame, py::arg("weights"), py::arg("out") = py::none(), R"doc(
The rig's shape for `weights` as a new (V, 3) float32 array (or in `out`,
as Morph.frame). weights: a dict name -> weight (targets not named weigh 0)
or a sequence of one weight per target, in targets order. w <= 0 (or NaN):
inactive; w >= 1: the whole target. Weights are rounded to float32. On
the GPU (rig.device == "gpu") within gpu_tolerance(weights) of the CPU; a
device error is a RuntimeError with device="gpu" and, with "auto", a fall
back to the CPU for this and every later frame. Releases the GIL.
)doc")
      .def("gpu_tolerance", &rigTolerance, py::arg("weights"), R"doc(
Per vertex, the largest distance between a conforming Vulkan
implementation's frame(weights) and the CPU's (morph/vk/rig_tolerance.h,
the bound of the GPU rig tests), as a new (V,) float64 array. weights as
for frame().
)doc")
      .def_property_readonly("device", [](const PyRig& self) { return self.device.device(); },
                             "Where frame() evaluates now: \"gpu\" or \"cpu\" (as Morph.device).")
      .def_property_readonly("device_info", [](const PyRig& self) { return self.device.info(); },
                             "\"gpu: NAME (DRIVER)\", \"cpu\" or \"cpu (device auto: WHY)\" (as Morph.device_info).")
      .def_property_readonly("validation_messages",
                             [](const PyRig& self) { return self.device.validationMessages(); },
                             "The Vulkan validation messages so far (validation=True); 0 on the CPU.")
      .def_property_readonly("targets", [](const PyRig& self) {
        std::vector<std::string> names;
        for (const RigTarget& t : self.rig.targets) names.push_back(t.name);
        return names;
      }, "The target names, in order.")
      .def_property_readonly("planes", &rigPlanes,
                             "dict name -> the plane each target's plan chose ('' for axis).")
      .def_property_readonly("method", [](const PyRig& self) { return self.method; }, "The method's name.")
      .def_property_readonly("vertex_count", [](const PyRig& self) { return self.rig.vertexCount(); },
                             "V, the number of vertices.")
      .def_property_readonly("entry_count", [](const PyRig& self) { return self.rig.entryCount(); },
                             "The (target, vertex) pairs the rig stores: the vertices each target moves, summed.")
      .def_property_readonly("segments", [](const PyRig& self) { return self.rig.segments; },
                             "Records per entry: K for keyed, else 1.")
      .def("__repr__", [](const PyRig& self) {
        return "<morph.Rig " + self.method + ", " + std::to_string(self.rig.vertexCount()) + " vertices, " +
               std::to_string(self.rig.targets.size()) + " targets>";
      });
}

}  // namespace morph::python
