// Reading the conformance suite's case files (morph/vk/conformance.h
// loadCaseFile): JSON records of arcs, numbers or expressions such as
// "pi - 1e-6", packed as buildPlan packs them.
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
  for (const json& rj : doc["records"]) {
    const size_t index = c.plan.records.size();
    const std::string where = path + ": record " + std::to_string(index);
    if (!rj.is_object()) return Status::failure(where + " is not an object");
    glm::dvec3 pd(0.0);
    if (!rj.contains("P") || !readVec(rj["P"], &pd)) return Status::failure(where + ": \"P\" must be [x, y, z]");
    const glm::vec3 p(pd);
    double theta = 0.0;
    if (rj.contains("theta") && !readNumber(rj["theta"], &theta))
      return Status::failure(where + ": \"theta\" must be a number or an expression such as \"pi - 1e-6\"");
    if (!(theta >= 0.0 && theta <= kPi)) return Status::failure(where + ": \"theta\" must be in [0, pi]");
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
      glm::dvec3 axis(0.0);
      glm::dvec3 e1(0.0);
      if (rj.contains("centre") == rj.contains("e1"))
        return Status::failure(where + ": an arc needs one of \"centre\" and \"e1\"");
      if (rj.contains("centre") && !readVec(rj["centre"], &arc.centre))
        return Status::failure(where + ": \"centre\" must be [x, y, z]");
      if (rj.contains("e1")) {
        if (!readVec(rj["e1"], &e1)) return Status::failure(where + ": \"e1\" must be [x, y, z]");
        arc.centre = glm::dvec3(p) - e1;  // from P as rounded to float
      }
      if (!rj.contains("axis") || !readVec(rj["axis"], &axis) || !(glm::length(axis) > 0.0))
        return Status::failure(where + ": an arc needs a non-zero \"axis\": [x, y, z]");
      arc.axis = glm::normalize(axis);
      arc.theta = theta;
      // The record stores the axis as an angle about e1: it must be
      // perpendicular to P − C (to float's rounding of P).
      const glm::dvec3 radial = glm::dvec3(p) - arc.centre;
      if (std::abs(glm::dot(arc.axis, radial)) > 1e-6 * glm::length(radial))
        return Status::failure(where + ": \"axis\" must be perpendicular to P - centre");
      if (rj.contains("axial") && !readNumber(rj["axial"], &arc.axial))
        return Status::failure(where + ": \"axial\" must be a number");
      if (!has_target) target = arcPointUniform(arc, glm::dvec3(p), glm::dvec3(p), 1.0);
    } else {
      if (!has_target) return Status::failure(where + ": a straight line (theta 0) needs \"target\"");
      arc.linear = LinearReason::ZeroAngle;
    }
    bool expect_nonfinite = false;
    if (rj.contains("expect")) {
      if (rj["expect"] != "nonfinite") return Status::failure(where + ": \"expect\" can only be \"nonfinite\"");
      expect_nonfinite = true;
    }
    const glm::vec3 q(target);
    gpu::MorphArcRecord record;
    uint32_t axis_word = 0;
    packArc(arc, p, q, arc.isArc() ? kind : gpu::MORPH_KIND_LINE, &record, &axis_word);
    c.plan.records.push_back(record);
    c.plan.axes.push_back(axis_word);
    c.plan.targets.push_back(q);
    c.notes.push_back(rj.value("note", std::string()));
    c.expect_nonfinite.push_back(expect_nonfinite ? 1 : 0);
  }
  *out = std::move(c);
  return Status::success();
}

}  // namespace morph::vk
