#include "output.h"

#include <cstdio>

namespace morph::tools {

std::string frameName(size_t index) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "frame_%04zu.obj", index);
  return buf;
}

}  // namespace morph::tools
