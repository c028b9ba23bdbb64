// python/src/arrays.cpp — see arrays.h.
#include "arrays.h"

#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>

namespace morph::python {
namespace {

static_assert(sizeof(glm::vec3) == 3 * sizeof(float) && alignof(glm::vec3) == alignof(float),
              "a (V, 3) float32 array must be laid out as V glm::vec3");

std::string shapeText(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t d = 0; d < a.ndim(); ++d) s += (d ? ", " : "") + std::to_string(a.shape(d));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

[[noreturn]] void fail(const char* name, const std::string& why) {
  throw py::value_error(std::string(name) + ": " + why);
}

// `object` as an array of shape (N, 3), or ValueError.
py::array rows3(const py::handle& object, const char* name, const char* what) {
  py::array a = py::array::ensure(object);
  if (!a) fail(name, std::string("expected an array of shape (N, 3) of ") + what + ", got " +
                         std::string(py::str(py::type::handle_of(object).attr("__name__"))));
  if (a.ndim() != 2 || a.shape(1) != 3)
    fail(name, std::string("expected an array of shape (N, 3) of ") + what + ", got shape " + shapeText(a));
  return a;
}

std::string dtypeName(const py::array& a) { return py::str(a.dtype()); }

// Calls f(row, column, value) for every element of the (N, 3) array of T, at
// any strides and alignment.
template <typename T, typename F>
void forEach(const py::array& a, F&& f) {
  const char* base = static_cast<const char*>(a.data());
  const py::ssize_t rows = a.shape(0), s0 = a.strides(0), s1 = a.strides(1);
  for (py::ssize_t i = 0; i < rows; ++i)
    for (py::ssize_t j = 0; j < 3; ++j) {
      T value;
      std::memcpy(&value, base + i * s0 + j * s1, sizeof value);
      f(size_t(i), size_t(j), value);
    }
}

template <typename T>
bool readIndices(const py::array& a, const char* name, std::vector<Triangle>* out) {
  if (!py::isinstance<py::array_t<T>>(a)) return false;
  out->resize(size_t(a.shape(0)));
  forEach<T>(a, [&](size_t i, size_t j, T v) {
    bool negative = false;
    if constexpr (std::is_signed_v<T>) negative = v < 0;
    if (negative || uint64_t(v) > std::numeric_limits<uint32_t>::max())
      fail(name, "triangle " + std::to_string(i) + " has vertex index " + std::to_string(v) +
                     " out of range (indices are 32-bit unsigned)");
    (*out)[i][j] = uint32_t(v);
  });
  return true;
}

}  // namespace

void throwValueError(const Status& status) {
  if (!status) throw py::value_error(status.message);
}

void throwRuntimeError(const Status& status) {
  if (!status) throw std::runtime_error(status.message);
}

std::vector<glm::vec3> toPositions(const py::handle& object, const char* name) {
  const py::array a = rows3(object, name, "float32");
  std::vector<glm::vec3> out(size_t(a.shape(0)));
  if (py::isinstance<py::array_t<float>>(a)) {
    if ((a.flags() & py::array::c_style) && !out.empty())
      std::memcpy(out.data(), a.data(), out.size() * sizeof(glm::vec3));
    else
      forEach<float>(a, [&](size_t i, size_t j, float v) { out[i][int(j)] = v; });
  } else if (py::isinstance<py::array_t<double>>(a)) {
    forEach<double>(a, [&](size_t i, size_t j, double v) { out[i][int(j)] = float(v); });
  } else {
    fail(name, "expected float32 (or float64) values, got " + dtypeName(a));
  }
  return out;
}

std::vector<Triangle> toTriangles(const py::handle& object, const char* name) {
  const py::array a = rows3(object, name, "integers");
  std::vector<Triangle> out;
  if (readIndices<uint32_t>(a, name, &out) || readIndices<int32_t>(a, name, &out) ||
      readIndices<int64_t>(a, name, &out) || readIndices<uint64_t>(a, name, &out) ||
      readIndices<int16_t>(a, name, &out) || readIndices<uint16_t>(a, name, &out) ||
      readIndices<int8_t>(a, name, &out) || readIndices<uint8_t>(a, name, &out))
    return out;
  fail(name, "expected integer indices (uint32, int32, int64, …), got " + dtypeName(a));
}

std::vector<double> toDoubles(const py::handle& object, const char* name) {
  py::array a = py::array::ensure(object);
  if (!a || a.ndim() != 1)
    fail(name, "expected a 1-D sequence of numbers" + (a ? ", got shape " + shapeText(a) : std::string()));
  const char kind = a.dtype().kind();
  if (kind != 'f' && kind != 'i' && kind != 'u') fail(name, "expected numbers, got " + dtypeName(a));
  const auto d = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(a);
  return std::vector<double>(d.data(), d.data() + d.size());
}

py::array_t<float> newPositions(size_t rows) {
  return py::array_t<float>(std::vector<py::ssize_t>{py::ssize_t(rows), 3});
}

float* checkedOut(const py::handle& object, size_t rows) {
  if (!py::isinstance<py::array_t<float>>(object))
    throw py::value_error("out: expected a float32 numpy array of shape (" + std::to_string(rows) + ", 3)");
  py::array_t<float> a = py::reinterpret_borrow<py::array_t<float>>(object);
  if (a.ndim() != 2 || size_t(a.shape(0)) != rows || a.shape(1) != 3)
    fail("out", "expected shape (" + std::to_string(rows) + ", 3), got " + shapeText(a));
  if (!(a.flags() & py::array::c_style)) fail("out", "must be C-contiguous");
  if (!a.writeable()) fail("out", "is read-only");
  return a.mutable_data();
}

py::array_t<float> ownPositions(std::vector<glm::vec3>&& values) {
  auto* owned = new std::vector<glm::vec3>(std::move(values));
  py::capsule owner(owned, [](void* p) { delete static_cast<std::vector<glm::vec3>*>(p); });
  return py::array_t<float>({py::ssize_t(owned->size()), py::ssize_t(3)},
                            {py::ssize_t(sizeof(glm::vec3)), py::ssize_t(sizeof(float))},
                            reinterpret_cast<const float*>(owned->data()), owner);
}

py::array_t<uint32_t> ownTriangles(std::vector<Triangle>&& values) {
  auto* owned = new std::vector<Triangle>(std::move(values));
  py::capsule owner(owned, [](void* p) { delete static_cast<std::vector<Triangle>*>(p); });
  return py::array_t<uint32_t>({py::ssize_t(owned->size()), py::ssize_t(3)},
                               {py::ssize_t(sizeof(Triangle)), py::ssize_t(sizeof(uint32_t))},
                               reinterpret_cast<const uint32_t*>(owned->data()), owner);
}

py::array_t<double> ownDoubles(std::vector<double>&& values) {
  auto* owned = new std::vector<double>(std::move(values));
  py::capsule owner(owned, [](void* p) { delete static_cast<std::vector<double>*>(p); });
  return py::array_t<double>({py::ssize_t(owned->size())}, {py::ssize_t(sizeof(double))}, owned->data(), owner);
}

}  // namespace morph::python
