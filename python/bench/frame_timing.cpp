// The C++ side of docs/python.md's timing: Morph::frame on a mesh pair given
// as raw little-endian files (V·3 float32 each, T·3 uint32), as
// python/bench/time_frame.py writes them, timed REPS times at t = 0.37:
// into one caller-owned buffer (Morph::frame(t, out)) and into a new vector
// each time (Morph::frame(t)). Prints one line per way: NAME median_ms min_ms.
//
//   morph_python_frame_timing FROM.f32 TO.f32 TRIS.u32 METHOD REPS
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "morph/morph.h"

namespace {

template <typename T>
bool readRaw(const char* path, std::vector<T>* out) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) return false;
  const std::streamsize bytes = in.tellg();
  if (bytes <= 0 || bytes % std::streamsize(sizeof(T)) != 0) return false;
  out->resize(size_t(bytes) / sizeof(T));
  in.seekg(0);
  return bool(in.read(reinterpret_cast<char*>(out->data()), bytes));
}

template <typename F>
void timeIt(const char* name, int reps, F&& f) {
  std::vector<double> ms;
  for (int i = 0; i < reps; ++i) {
    const auto start = std::chrono::steady_clock::now();
    f();
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  }
  std::sort(ms.begin(), ms.end());
  std::printf("%s %.4f %.4f\n", name, ms[ms.size() / 2], ms.front());
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 6) {
    std::fprintf(stderr, "usage: %s FROM.f32 TO.f32 TRIS.u32 METHOD REPS\n", argv[0]);
    return 2;
  }
  morph::Mesh from, to;
  if (!readRaw(argv[1], &from.positions) || !readRaw(argv[2], &to.positions) || !readRaw(argv[3], &from.triangles)) {
    std::fprintf(stderr, "%s: cannot read the raw inputs\n", argv[0]);
    return 1;
  }
  to.triangles = from.triangles;
  morph::MeshPair pair;
  morph::MethodSpec method;
  morph::Morph m;
  morph::PlanOptions options;
  options.planes = morph::candidatePlanes(3);
  for (morph::Status s : {morph::validatePair(from, to, &pair), morph::parseMethod(argv[4], &method)})
    if (!s) return std::fprintf(stderr, "%s: %s\n", argv[0], s.message.c_str()), 1;
  if (morph::Status s = morph::Morph::create(pair, method, options, &m); !s)
    return std::fprintf(stderr, "%s: %s\n", argv[0], s.message.c_str()), 1;
  const int reps = std::max(1, std::atoi(argv[5]));
  std::vector<glm::vec3> out(m.vertexCount());
  timeIt("frame_into", reps, [&] { m.frame(0.37f, out.data()); });
  timeIt("frame_new", reps, [&] {
    std::vector<glm::vec3> shape = m.frame(0.37f);
    if (shape.empty()) std::abort();
  });
  return 0;
}
