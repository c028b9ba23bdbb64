// The one entry point (morph/morph.h): method names, and the Morph that runs a
// method's preprocessing and gives its frames.
#include "morph/morph.h"

#include <array>
#include <utility>

#include "arap/arap.h"
#include "arap/midpoint.h"
#include "axis/vertex_axis.h"
#include "keyed/keyed_plan.h"
#include "morph/evaluate.h"
#include "paper/paper_plan.h"

namespace morph {
namespace {

struct MethodInfo {
  MethodId id;
  const char* name;
  Evaluation evaluation;
  Centres centres;
};

// The one table of the methods: their names and what each means.
constexpr std::array<MethodInfo, 7> kMethods = {{
    {MethodId::Linear, "linear", Evaluation::Linear, Centres::Planes},
    {MethodId::Paper, "paper", Evaluation::Projection, Centres::Planes},
    {MethodId::Uniform, "uniform", Evaluation::Uniform, Centres::Planes},
    {MethodId::Axis, "axis", Evaluation::Uniform, Centres::VertexAxis},
    {MethodId::Midpoint, "midpoint", Evaluation::Uniform, Centres::ArapMidpoint},
    {MethodId::Keyed, "keyed", Evaluation::Keyed, Centres::ArapKeys},
    {MethodId::Arap, "arap", Evaluation::Uniform, Centres::ArapMidpoint},
}};

const MethodInfo& info(MethodId id) { return kMethods[size_t(id)]; }

}  // namespace

const char* toString(Evaluation method) {
  switch (method) {
    case Evaluation::Projection: return "paper";
    case Evaluation::Uniform: return "uniform";
    case Evaluation::Linear: return "linear";
    case Evaluation::Keyed: return "keyed";
  }
  return "?";
}

// The dispatcher: each builder lives in its own folder and calls only down
// (into stages/), never back up here.
Status buildPlan(const MeshPair& pair, const PlanOptions& options, Plan* out) {
  switch (options.centres) {
    case Centres::VertexAxis: return buildVertexAxisPlan(pair, out);
    case Centres::ArapMidpoint: return buildMidpointPlan(pair, out);
    case Centres::ArapKeys: return buildKeyedPlan(pair, options.segments, options.threads, out);
    case Centres::Planes: break;
  }
  return paper::buildPaperPlan(pair, options, out);
}

Status buildPlanForPlane(const MeshPair& pair, const PlanOptions& options, const Plane& plane, Plan* out) {
  PlanOptions one = options;
  one.planes = {plane};
  return buildPlan(pair, one, out);
}

const char* MethodSpec::name() const { return info(id).name; }
Evaluation MethodSpec::evaluation() const { return info(id).evaluation; }
Centres MethodSpec::centres() const { return info(id).centres; }
bool MethodSpec::usesPlanes() const { return centres() == Centres::Planes; }
bool MethodSpec::hasGpuPlan() const { return id != MethodId::Arap; }
bool MethodSpec::solvesArap() const {
  return id == MethodId::Midpoint || id == MethodId::Keyed || id == MethodId::Arap;
}

const std::vector<MethodSpec>& allMethods() {
  static const std::vector<MethodSpec> all = [] {
    std::vector<MethodSpec> v;
    for (const MethodInfo& m : kMethods) v.push_back(MethodSpec{m.id});
    return v;
  }();
  return all;
}

std::string methodNames() {
  std::string out;
  for (size_t i = 0; i < kMethods.size(); ++i) {
    if (i > 0) out += i + 1 == kMethods.size() ? " or " : ", ";
    out += kMethods[i].name;
  }
  return out;
}

MethodSpec defaultMethod() { return MethodSpec{MethodId::Keyed}; }

Status parseMethod(const std::string& name, MethodSpec* out) {
  for (const MethodInfo& m : kMethods) {
    if (name == m.name) {
      *out = MethodSpec{m.id};
      return Status::success();
    }
  }
  return Status::failure("'" + name + "' is not " + methodNames());
}

Status parseMethodList(const std::string& list, std::vector<MethodSpec>* out) {
  std::vector<MethodSpec> methods;
  size_t start = 0;
  while (true) {
    const size_t comma = list.find(',', start);
    const std::string name = list.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    MethodSpec m;
    if (Status s = parseMethod(name, &m); !s) return Status::failure(s.message + " (in '" + list + "')");
    for (const MethodSpec& seen : methods)
      if (seen == m) return Status::failure("'" + name + "' is listed twice (in '" + list + "')");
    methods.push_back(m);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  *out = std::move(methods);
  return Status::success();
}

// Plan and factorisation are shared (const) by the Morphs of createAll that
// evaluate one plan with different evaluations.
struct Morph::Impl {
  MethodSpec method;
  PlanOptions options;
  std::shared_ptr<const Plan> plan;
  std::shared_ptr<const ArapInterpolation> arap;  // MethodId::Arap only: the frames come from here
};

Morph::Morph() = default;
Morph::~Morph() = default;
Morph::Morph(Morph&&) noexcept = default;
Morph& Morph::operator=(Morph&&) noexcept = default;

Status Morph::create(const MeshPair& pair, const MethodSpec& method, const PlanOptions& options, Morph* out) {
  auto impl = std::make_unique<Impl>();
  impl->method = method;
  impl->options = options;
  impl->options.centres = method.centres();
  auto plan = std::make_shared<Plan>();
  if (method.id == MethodId::Arap) {
    auto arap = std::make_shared<ArapInterpolation>();
    if (Status s = ArapInterpolation::create(pair, arap.get(), options.threads); !s) return s;
    if (Status s = buildMidpointPlan(pair, *arap, plan.get()); !s) return s;
    impl->arap = std::move(arap);
  } else {
    if (Status s = buildPlan(pair, impl->options, plan.get()); !s) return s;
  }
  impl->plan = std::move(plan);
  out->impl_ = std::move(impl);
  return Status::success();
}

Status Morph::createAll(const MeshPair& pair, const std::vector<MethodSpec>& methods, const PlanOptions& options,
                        std::vector<Morph>* out) {
  std::vector<Morph> morphs(methods.size());
  for (size_t m = 0; m < methods.size(); ++m) {
    const MethodSpec& method = methods[m];
    const Morph* same = nullptr;  // an earlier Morph whose plan this method evaluates too
    for (size_t k = 0; k < m && !same; ++k)
      if (method.hasGpuPlan() && methods[k].hasGpuPlan() && methods[k].centres() == method.centres()) same = &morphs[k];
    if (!same) {
      if (Status s = create(pair, method, options, &morphs[m]); !s) return s;
      continue;
    }
    auto impl = std::make_unique<Impl>(*same->impl_);
    impl->method = method;
    morphs[m].impl_ = std::move(impl);
  }
  *out = std::move(morphs);
  return Status::success();
}

const MethodSpec& Morph::method() const { return impl_->method; }
const PlanOptions& Morph::options() const { return impl_->options; }
size_t Morph::vertexCount() const { return impl_->plan->vertexCount(); }
const Plan& Morph::plan() const { return *impl_->plan; }

void Morph::frame(float t, glm::vec3* out) const {
  if (impl_->method.id == MethodId::Arap) impl_->arap->shape(double(t), out);
  else evaluate(*impl_->plan, t, impl_->method.evaluation(), out);
}

std::vector<glm::vec3> Morph::frame(float t) const {
  std::vector<glm::vec3> out(vertexCount());
  frame(t, out.data());
  return out;
}

}  // namespace morph
