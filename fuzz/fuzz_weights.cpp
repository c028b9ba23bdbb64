// libFuzzer target: the weights CSV and name map readers (morph/rig_io.h) on
// arbitrary bytes. The input is a name map and a CSV separated by the first
// NUL byte (no NUL: no map); the rig has targets "a", "b" and "jawOpen".
// Checked beyond fuzz_common.h's one-line failures: an accepted CSV has at
// least one frame, each of 3 weights in [0, 1]; its times are empty or one per
// frame, from 0, never going back; the same bytes parse to the same result.
// Seeds: fuzz/corpus/weights/.
#include <cstring>

#include "fuzz_common.h"
#include "morph/rig_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace morph;
  const std::vector<std::string> names = {"a", "b", "jawOpen"};
  const uint8_t* nul = static_cast<const uint8_t*>(std::memchr(data, 0, size));
  const std::string csv_path = nul ? fuzz::Scratch::get().write("w.csv", nul + 1, size_t(data + size - nul - 1))
                                   : fuzz::Scratch::get().write("w.csv", data, size);
  RigNameMap map;
  RigWeightsOptions options;
  if (nul) {
    const std::string map_path = fuzz::Scratch::get().write("map.csv", data, size_t(nul - data));
    const Status m = readRigNameMap(map_path, &map);
    if (!m) {
      fuzz::checkFailure(m, map_path);
      return 0;
    }
    for (const RigNameMap::Entry& e : map.entries) MORPH_FUZZ_CHECK(!e.column.empty() && e.line > 0);
    options.map = &map;
  }
  RigWeights w;
  const Status status = readRigWeights(csv_path, names, &w, options);
  if (!status) {
    // A map's entry naming no target fails on the map's line.
    fuzz::checkFailure(status, nul && status.message.rfind(map.path + ":", 0) == 0 ? map.path : csv_path);
    return 0;
  }
  MORPH_FUZZ_CHECK(!w.frames.empty());
  for (const std::vector<float>& f : w.frames) {
    MORPH_FUZZ_CHECK(f.size() == names.size());
    for (float x : f) MORPH_FUZZ_CHECK(x >= 0.0f && x <= 1.0f);
  }
  MORPH_FUZZ_CHECK(w.times.empty() || (w.times.size() == w.frames.size() && w.times[0] == 0.0));
  MORPH_FUZZ_CHECK(w.times.empty() == w.time_column.empty());
  for (size_t i = 1; i < w.times.size(); ++i) MORPH_FUZZ_CHECK(w.times[i] >= w.times[i - 1]);
  RigWeights again;
  MORPH_FUZZ_CHECK(readRigWeights(csv_path, names, &again, options).ok());
  MORPH_FUZZ_CHECK(again.frames == w.frames && again.times == w.times);
  return 0;
}
