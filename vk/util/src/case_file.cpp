// Reading the conformance suite's case files (morph/vk/conformance.h
// loadCaseFile): JSON records of arcs, numbers or expressions such as
// "pi - 1e-6", packed as buildPlan packs them.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "morph/vk/conformance.h"
#include "stages/circle.h"
#include "stages/pack.h"

namespace morph::vk {
namespace {


// "pi - 1e-6", "pi/2", "0.5*pi", "(pi - 1e-3)/2": numbers, pi, + - * / ( ).
class Expression {
 public:
  explicit Expression(const std::string& s) : s_(s) {}
  bool parse(double* out) {
    pos_ = 0;
    ok_ = true;
    const double v = sum();
    skip();
    if (!ok_ || pos_ != s_.size()) return false;
    *out = v;
    return true;
  }

 private:
  void skip() {
    while (pos_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[pos_]))) ++pos_;
  }
  bool eat(char c) {
    skip();
    if (pos_ < s_.size() && s_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }
  double sum() {
    double v = product();
    for (;;) {
      if (eat('+')) v += product();
      else if (eat('-')) v -= product();
      else return v;
    }
  }
  double product() {
    double v = factor();
    for (;;) {
      if (eat('*')) v *= factor();
      else if (eat('/')) v /= factor();
      else return v;
    }
  }
  double factor() {
    skip();
    if (eat('-')) return -factor();
    if (eat('(')) {
      const double v = sum();
      if (!eat(')')) ok_ = false;
      return v;
    }
    if (s_.compare(pos_, 2, "pi") == 0) {
      pos_ += 2;
      return kPi;
    }
    const char* begin = s_.c_str() + pos_;
    char* end = nullptr;
    const double v = std::strtod(begin, &end);
    if (end == begin) {
      ok_ = false;
      return 0.0;
    }
    pos_ += size_t(end - begin);
    return v;
  }
  const std::string& s_;
  size_t pos_ = 0;
  bool ok_ = true;
};

using nlohmann::json;

bool readNumber(const json& j, double* out) {
  if (j.is_number()) {
    *out = j.get<double>();
    return true;
  }
  if (j.is_string()) return Expression(j.get<std::string>()).parse(out);
  return false;
}

bool readVec(const json& j, glm::dvec3* out) {
  if (!j.is_array() || j.size() != 3) return false;
  for (int i = 0; i < 3; ++i)
    if (!readNumber(j[i], &(*out)[i])) return false;
  return true;
}

std::string baseName(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  if (name.size() > 5 && name.compare(name.size() - 5, 5, ".json") == 0) name.resize(name.size() - 5);
  return name;
}

// One record of a case file, packed.
struct Parsed {
  gpu::MorphArcRecord record;
  uint32_t axis_word = 0;
  glm::vec3 target{0.0f};
  std::string note;
  bool expect_nonfinite = false;
};

// The arc's geometry of a record with θ > 0: centre (or e1), axis, axial part.
Status readArc(const json& rj, const std::string& where, const glm::vec3& p, bool keyed, Arc* arc) {
  glm::dvec3 axis(0.0), e1(0.0);
  if (rj.contains("centre") == rj.contains("e1")) return Status::failure(where + ": an arc needs one of \"centre\" and \"e1\"");
  if (rj.contains("centre") && !readVec(rj["centre"], &arc->centre))
    return Status::failure(where + ": \"centre\" must be [x, y, z]");
  if (rj.contains("e1")) {
    if (!readVec(rj["e1"], &e1)) return Status::failure(where + ": \"e1\" must be [x, y, z]");
    arc->centre = glm::dvec3(p) - e1;  // from P as rounded to float
  }
  if (!rj.contains("axis") || !readVec(rj["axis"], &axis) || !(glm::length(axis) > 0.0))
    return Status::failure(where + ": an arc needs a non-zero \"axis\": [x, y, z]");
  arc->axis = glm::normalize(axis);
  // The record stores the axis as an angle about e1: it must be
  // perpendicular to P − C (to float's rounding of P).
  const glm::dvec3 radial = glm::dvec3(p) - arc->centre;
  if (std::abs(glm::dot(arc->axis, radial)) > 1e-6 * glm::length(radial))
    return Status::failure(where + ": \"axis\" must be perpendicular to P - centre");
  if (rj.contains("axial")) {
    if (keyed) return Status::failure(where + ": a keyed arc has no \"axial\" part");
    if (!readNumber(rj["axial"], &arc->axial)) return Status::failure(where + ": \"axial\" must be a number");
  }
  return Status::success();
}

// One record (the format of morph/vk/conformance.h): packed by packArc as
// buildPlan packs it, or, keyed, as buildKeyedPlan does (θ up to 2π and the
// timing written in after packArc).
Status readRecord(const json& rj, const std::string& where, bool keyed, Parsed* out) {
  if (!rj.is_object()) return Status::failure(where + " is not an object");
  glm::dvec3 pd(0.0);
  if (!rj.contains("P") || !readVec(rj["P"], &pd)) return Status::failure(where + ": \"P\" must be [x, y, z]");
  const glm::vec3 p(pd);
  double theta = 0.0;
  if (rj.contains("theta") && !readNumber(rj["theta"], &theta))
    return Status::failure(where + ": \"theta\" must be a number or an expression such as \"pi - 1e-6\"");
  if (!keyed && !(theta >= 0.0 && theta <= kPi)) return Status::failure(where + ": \"theta\" must be in [0, pi]");
  if (keyed && !(theta >= 0.0 && theta < 2.0 * kPi)) return Status::failure(where + ": \"theta\" must be in [0, 2 pi)");
  double timing = 0.5;
  if (rj.contains("timing")) {
    if (!keyed) return Status::failure(where + ": \"timing\" is for keyed cases (with \"segments\") only");
    if (!readNumber(rj["timing"], &timing) || !(float(timing) > 0.0f && float(timing) < 1.0f))
      return Status::failure(where + ": \"timing\" must lie strictly between 0 and 1 (in float)");
  }
  Arc arc;
  glm::dvec3 target(0.0);
  const bool has_target = rj.contains("target");
  if (has_target && !readVec(rj["target"], &target)) return Status::failure(where + ": \"target\" must be [x, y, z]");
  uint32_t kind = gpu::MORPH_KIND_OWN;
  if (rj.contains("kind")) {
    const std::string k = rj["kind"].is_string() ? rj["kind"].get<std::string>() : std::string();
    if (k == "own") kind = gpu::MORPH_KIND_OWN;
    else if (k == "plane") kind = gpu::MORPH_KIND_PLANE;
    else if (k == "fallback") kind = gpu::MORPH_KIND_FALLBACK;
    else return Status::failure(where + ": \"kind\" must be own, plane or fallback");
  }
  if (theta > 0.0) {
    if (Status s = readArc(rj, where, p, keyed, &arc); !s) return s;
    arc.theta = theta;
    if (!has_target) target = arcPointUniform(arc, glm::dvec3(p), glm::dvec3(p), 1.0);
  } else {
    if (!has_target) return Status::failure(where + ": a straight line (theta 0) needs \"target\"");
    arc.linear = LinearReason::ZeroAngle;
  }
  if (rj.contains("expect")) {
    if (rj["expect"] != "nonfinite") return Status::failure(where + ": \"expect\" can only be \"nonfinite\"");
    out->expect_nonfinite = true;
  }
  out->target = glm::vec3(target);
  if (keyed) arc.theta = std::min(theta, kPi);  // packArc stores θ below π
  packArc(arc, p, out->target, arc.isArc() ? kind : gpu::MORPH_KIND_LINE, &out->record, &out->axis_word);
  if (keyed) {
    if (gpu::morphKind(out->axis_word) != gpu::MORPH_KIND_LINE)
      out->record.origin_angle.w = std::min(float(theta), std::nextafter(gpu::MORPH_TWO_PI, 0.0f));
    out->record.radius_axial.w = float(timing);
  }
  out->note = rj.value("note", std::string());
  return Status::success();
}

// The records of a keyed case: K·N, segment-major; per vertex P' of its last
// segment, its notes joined, "expect" of any of its records.
Status gatherKeyed(const std::string& path, const std::vector<Parsed>& parsed, uint32_t segments, CaseFile* c) {
  if (parsed.size() % segments != 0)
    return Status::failure(path + ": " + std::to_string(parsed.size()) + " records are not " +
                           std::to_string(segments) + " segments of the same vertices");
  const size_t n = parsed.size() / segments;
  c->plan.segments = segments;
  c->plan.targets.resize(n);
  c->notes.assign(n, std::string());
  c->expect_nonfinite.assign(n, 0);
  for (size_t i = 0; i < parsed.size(); ++i) {
    const size_t v = i % n;
    c->plan.records.push_back(parsed[i].record);
    c->plan.axes.push_back(parsed[i].axis_word);
    if (i / n + 1 == segments) c->plan.targets[v] = parsed[i].target;
    if (!parsed[i].note.empty()) c->notes[v] += (c->notes[v].empty() ? "" : " / ") + parsed[i].note;
    c->expect_nonfinite[v] |= parsed[i].expect_nonfinite ? 1 : 0;
  }
  return Status::success();
}

}  // namespace

Status loadCaseFile(const std::string& path, CaseFile* out) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Status::failure(path + ": cannot read the case file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  json doc = json::parse(buffer.str(), nullptr, /*allow_exceptions=*/false, /*ignore_comments=*/true);
  if (doc.is_discarded() || !doc.is_object()) return Status::failure(path + ": not a JSON object");
  CaseFile c;
  c.family = doc.value("family", baseName(path));
  c.description = doc.value("description", std::string());
  uint32_t segments = 1;
  if (doc.contains("segments")) {
    if (!doc["segments"].is_number_unsigned() || doc["segments"] < 1 || doc["segments"] > 8)
      return Status::failure(path + ": \"segments\" must be a whole number, 1 … 8");
    segments = doc["segments"].get<uint32_t>();
    c.keyed = true;
  }
  const json& ts = doc.contains("t") ? doc["t"] : json::array({0.25, 0.5, 0.75});
  if (!ts.is_array() || ts.empty()) return Status::failure(path + ": \"t\" must be a non-empty list of times");
  for (const json& tj : ts) {
    double t = 0.0;
    if (!readNumber(tj, &t) || !(t > 0.0 && t < 1.0) || !(float(t) > 0.0f && float(t) < 1.0f))
      return Status::failure(path + ": every \"t\" must lie strictly between 0 and 1 (in float)");
    c.t.push_back(float(t));
  }
  if (!doc.contains("records") || !doc["records"].is_array() || doc["records"].empty())
    return Status::failure(path + ": \"records\" must be a non-empty list");
  std::vector<Parsed> parsed;
  for (const json& rj : doc["records"]) {
    Parsed r;
    if (Status s = readRecord(rj, path + ": record " + std::to_string(parsed.size()), c.keyed, &r); !s) return s;
    parsed.push_back(std::move(r));
  }
  if (c.keyed) {
    if (Status s = gatherKeyed(path, parsed, segments, &c); !s) return s;
  } else {
    for (const Parsed& r : parsed) {
      c.plan.records.push_back(r.record);
      c.plan.axes.push_back(r.axis_word);
      c.plan.targets.push_back(r.target);
      c.notes.push_back(r.note);
      c.expect_nonfinite.push_back(r.expect_nonfinite ? 1 : 0);
    }
  }
  *out = std::move(c);
  return Status::success();
}

}  // namespace morph::vk
