// tools/cli/bench_report.cpp — `morph bench`: what it reports. The table on
// stdout, everything with every sample to --json, one row per (mesh, kernel)
// to --csv; and the same for `morph bench --rig` (table and JSON).
#include <cstdio>

#include <nlohmann/json.hpp>

#include "bench.h"
#include "morph/io.h"
#include "morph/vk/rig.h"

namespace morph::tools::bench {
namespace {

using J = nlohmann::ordered_json;

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char ch : s) q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return q + "\"";
}

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

std::string apiVersion(uint32_t v) {
  return std::to_string(VK_API_VERSION_MAJOR(v)) + "." + std::to_string(VK_API_VERSION_MINOR(v)) + "." +
         std::to_string(VK_API_VERSION_PATCH(v));
}

void addStats(J* j, const Stats& s) {
  (*j)["min_ms"] = s.min;
  (*j)["median_ms"] = s.median;
  (*j)["p95_ms"] = s.p95;
  (*j)["max_ms"] = s.max;
  (*j)["mean_ms"] = s.mean;
}

// The "device" object of the plan report.
J deviceJson(const DeviceReport& d) {
  return {{"name", d.name},
          {"driver", d.driver},
          {"api_version", apiVersion(d.properties.apiVersion)},
          {"vendor_id", d.properties.vendorID},
          {"device_id", d.properties.deviceID},
          {"cpu_implementation", d.cpu},
          {"timestamp_period_ns", d.period_ns},
          {"timestamp_valid_bits", d.valid_bits},
          {"output_device_local", d.output_local}};
}

// The "meshes" array of the plan report.
J meshesJson(const std::vector<MeshResult>& results) {
  J meshes = J::array();
  for (const MeshResult& r : results) {
    J kernels = J::array();
    for (const KernelResult& k : r.kernels) {
      J kj = {{"kernel", k.kernel}, {"clock", k.clock}, {"bytes_read_per_vertex", k.bytes_read},
              {"bytes_written_per_vertex", k.bytes_written}};
      addStats(&kj, k.stats);
      kj["mvertices_per_s"] = k.mvertices_per_s;
      kj["gb_per_s"] = k.gb_per_s;
      kj["samples_ms"] = k.samples_ms;
      kernels.push_back(std::move(kj));
    }
    meshes.push_back({{"mesh", r.mesh},
                      {"requested_vertices", r.requested},
                      {"vertices", r.vertices},
                      {"triangles", r.triangles},
                      {"plane", r.plane},
                      {"preprocess_ms", r.preprocess_ms},
                      {"kernels", std::move(kernels)},
                      {"arc_uniform_over_lerp_time", r.arc_over_lerp},
                      {"arc_uniform_over_copy_gb_per_s", r.arc_over_copy_gbs},
                      {"arc_keyed_over_arc_uniform_time", r.keyed_over_uniform},
                      {"arc_interleaved_over_arc_uniform_time", r.interleaved_over_uniform}});
  }
  return meshes;
}

// The "instances" array of the plan report.
J instancesJson(const std::vector<InstanceResult>& results) {
  J all = J::array();
  for (const InstanceResult& r : results) {
    J j = {{"instances", r.instances}, {"requested_vertices_per_instance", r.requested},
           {"vertices_per_instance", r.vertices}};
    if (!r.skipped.empty()) {
      j["skipped"] = r.skipped;
      all.push_back(std::move(j));
      continue;
    }
    for (const KernelResult* k : {&r.instanced, &r.separate, &r.single}) {
      J kj = {{"clock", k->clock}};
      addStats(&kj, k->stats);
      kj["mvertices_per_s"] = k->mvertices_per_s;
      kj["samples_ms"] = k->samples_ms;
      j[k->kernel] = std::move(kj);
    }
    j["instances_over_separate_calls_time"] = r.over_separate;
    j["instances_over_one_dispatch_time"] = r.over_single;
    all.push_back(std::move(j));
  }
  return all;
}

// The instance kernel's lines of the table on stdout.
void printInstances(const std::vector<InstanceResult>& results, bool cpu) {
  for (const InstanceResult& r : results) {
    if (!r.skipped.empty()) {
      std::printf("instances %zu x %zu vertices: skipped (%s)\n", r.instances, r.vertices, r.skipped.c_str());
      continue;
    }
    std::printf("instances %zu x %zu vertices, median ms: one instance call %.3f, %zu separate calls %.3f, one "
                "dispatch of %zu vertices %.3f; instances / separate %.2fx%s; instances / one dispatch %.2fx%s\n",
                r.instances, r.vertices, r.instanced.stats.median, r.instances, r.separate.stats.median,
                r.instances * r.vertices, r.single.stats.median, r.over_separate,
                cpu ? (r.over_separate <= kInstancesOverSeparateMax ? " (<= 0.5x: met)" : " (<= 0.5x: NOT met)") : "",
                r.over_single,
                cpu ? "" : (r.over_single <= kInstancesOverSingleMax ? " (<= 1.3x: met)" : " (<= 1.3x: NOT met)"));
  }
}

}  // namespace

void printPlans(const BenchOptions& o, const PlanBench& b) {
  const DeviceReport& d = b.device;
  std::printf("device: %s (%s); driver: %s; Vulkan %s\n", d.name.c_str(),
              d.cpu ? "a CPU implementation: its \"GPU\" time is CPU time, compare kernels only with each other"
                    : "GPU",
              d.driver.c_str(), apiVersion(d.properties.apiVersion).c_str());
  std::printf("timestamps: period %.3g ns, %u valid bits; %d frames after %d warm-up, one submit per frame; output %s\n",
              d.period_ns, d.valid_bits, o.frames, o.warmup, d.output_local ? "device-local" : "not device-local");
  std::printf("bytes per vertex per frame: arc %u read (plan record %u + axis word %u) + %u written; "
              "lerp 32 + 16; copy 16 + 16; cpu 36 + 12\n",
              kRecordBytes + kAxisBytes, kRecordBytes, kAxisBytes, kOutputBytes);
  std::printf("\n%-13s %9s %-15s %9s %9s %9s %9s %9s %8s\n", "mesh", "vertices", "kernel", "min ms", "median ms",
              "p95 ms", "max ms", "Mvert/s", "GB/s");
  for (const MeshResult& r : b.meshes)
    for (const KernelResult& k : r.kernels)
      std::printf("%-13s %9zu %-15s %9.3f %9.3f %9.3f %9.3f %9.1f %8.2f\n", r.mesh.c_str(), r.vertices,
                  k.kernel.c_str(), k.stats.min, k.stats.median, k.stats.p95, k.stats.max, k.mvertices_per_s,
                  k.gb_per_s);
  std::printf("\n");
  for (const MeshResult& r : b.meshes)
    std::printf("%s %zu vertices (%zu triangles, plane %s, preprocess %.0f ms): arc-uniform / lerp time %.2fx%s; "
                "arc GB/s / copy GB/s %.0f%%%s\n",
                r.mesh.c_str(), r.vertices, r.triangles, r.plane.c_str(), r.preprocess_ms, r.arc_over_lerp,
                r.vertices >= kTargetVertices ? (r.arc_over_lerp <= kArcOverLerpMax ? " (<= 1.25x: met)" : " (<= 1.25x: NOT met)") : "",
                100.0 * r.arc_over_copy_gbs,
                r.vertices >= kTargetVertices ? (r.arc_over_copy_gbs >= kArcOverCopyMin ? " (>= 85%: met)" : " (>= 85%: NOT met)") : "");
  for (const MeshResult& r : b.meshes)
    std::printf("%s %zu vertices: arc-keyed / arc-uniform time %.2fx%s\n", r.mesh.c_str(), r.vertices,
                r.keyed_over_uniform,
                r.vertices >= kTargetVertices
                    ? (r.keyed_over_uniform <= kKeyedOverUniformMax ? " (<= 1.1x: met)" : " (<= 1.1x: NOT met)")
                    : "");
  for (const MeshResult& r : b.meshes)
    std::printf("%s %zu vertices: arc-interleaved (stride %u, float3) / arc-uniform (vec4) time %.2fx%s\n",
                r.mesh.c_str(), r.vertices, kInterleavedStride, r.interleaved_over_uniform,
                r.vertices >= kTargetVertices ? (r.interleaved_over_uniform <= kInterleavedOverVec4Max
                                                     ? " (<= 1.1x: met)"
                                                     : " (<= 1.1x: NOT met)")
                                              : "");
  printInstances(b.instances, d.cpu);
  for (const OverheadResult& r : b.overheads)
    std::printf("overhead: record + submit + wait of the arc kernel, %zu vertex(es), wall clock: min %.3f, median %.3f, "
                "p95 %.3f, max %.3f ms\n",
                r.vertices, r.stats.min, r.stats.median, r.stats.p95, r.stats.max);
  const Targets& t = b.targets;
  if (t.any)
    std::printf("targets at >= 1M vertices (benchmarks, not tests): arc <= 1.25x lerp time: %s (worst %.2fx); "
                "arc >= 85%% of copy GB/s: %s (worst %.0f%%)\n",
                t.arc_vs_lerp ? "met" : "NOT met", t.worst_arc_vs_lerp, t.arc_vs_copy ? "met" : "NOT met",
                100.0 * t.worst_arc_vs_copy);
  if (t.any)
    std::printf("targets at >= 1M vertices: arc-keyed <= 1.1x arc-uniform time: %s (worst %.2fx); "
                "arc-interleaved <= 1.1x arc-uniform time: %s (worst %.2fx)\n",
                t.keyed_vs_uniform ? "met" : "NOT met", t.worst_keyed_vs_uniform,
                t.interleaved_vs_vec4 ? "met" : "NOT met", t.worst_interleaved_vs_vec4);
  else
    std::printf("targets: no size of >= 1M vertices was measured\n");
}

Status writePlansJson(const BenchOptions& o, const PlanBench& b) {
  J over = J::array();
  for (const OverheadResult& r : b.overheads) {
    J oj = {{"what", "record + submit + wait of the arc kernel (uniform), wall clock"}, {"vertices", r.vertices}};
    addStats(&oj, r.stats);
    oj["samples_ms"] = r.samples_ms;
    over.push_back(std::move(oj));
  }
  const Targets& t = b.targets;
  J doc = {
      {"tool", "morph bench"},
      {"device", deviceJson(b.device)},
      {"settings",
       {{"frames", o.frames},
        {"warmup", o.warmup},
        {"sizes", o.sizes},
        {"instances", o.instances},
        {"instance_vertices", o.instance_vertices},
        {"submits_per_frame", 1},
        {"t", "0.05 + 0.9 * (k mod 19) / 18 for frame k"},
        {"face_rig", b.face_dir.empty() ? J(nullptr) : J(b.face_dir)}}},
      {"bytes_per_vertex",
       {{"plan_record", kRecordBytes},
        {"axis_word", kAxisBytes},
        {"arc", {{"read", kRecordBytes + kAxisBytes}, {"written", kOutputBytes}}},
        {"lerp", {{"read", 32}, {"written", kOutputBytes}}},
        {"copy", {{"read", 16}, {"written", kOutputBytes}}},
        {"cpu", {{"read", kRecordBytes + kAxisBytes}, {"written", 12}}}}},
      {"meshes", meshesJson(b.meshes)},
      {"instances", instancesJson(b.instances)},
      {"overhead", std::move(over)},
      {"targets",
       {{"min_vertices", kTargetVertices},
        {"measured", t.any},
        {"arc_over_lerp_time_max", kArcOverLerpMax},
        {"arc_over_lerp_time_met", t.any ? J(t.arc_vs_lerp) : J(nullptr)},
        {"arc_over_copy_gb_per_s_min", kArcOverCopyMin},
        {"arc_over_copy_gb_per_s_met", t.any ? J(t.arc_vs_copy) : J(nullptr)},
        {"arc_keyed_over_arc_uniform_time_max", kKeyedOverUniformMax},
        {"arc_keyed_over_arc_uniform_time_met", t.any ? J(t.keyed_vs_uniform) : J(nullptr)},
        {"arc_interleaved_over_arc_uniform_time_max", kInterleavedOverVec4Max},
        {"arc_interleaved_over_arc_uniform_time_met", t.any ? J(t.interleaved_vs_vec4) : J(nullptr)},
        {"instances_over_separate_calls_time_max (CPU implementations)", kInstancesOverSeparateMax},
        {"instances_over_one_dispatch_time_max (GPUs)", kInstancesOverSingleMax}}},
  };
  return writeFileAtomic(o.json, doc.dump(2) + "\n");
}

Status writePlansCsv(const BenchOptions& o, const PlanBench& b) {
  std::string csv =
      "device,driver,mesh,vertices,triangles,kernel,clock,frames,warmup,bytes_read_per_vertex,"
      "bytes_written_per_vertex,min_ms,median_ms,p95_ms,max_ms,mean_ms,mvertices_per_s,gb_per_s\n";
  const std::string head = csvField(b.device.name) + "," + csvField(b.device.driver) + ",";
  const std::string runs = std::to_string(o.frames) + "," + std::to_string(o.warmup) + ",";
  auto stats = [](const Stats& s) {
    return fmt("%.6f", s.min) + "," + fmt("%.6f", s.median) + "," + fmt("%.6f", s.p95) + "," + fmt("%.6f", s.max) +
           "," + fmt("%.6f", s.mean);
  };
  for (const MeshResult& r : b.meshes)
    for (const KernelResult& k : r.kernels)
      csv += head + r.mesh + "," + std::to_string(r.vertices) + "," + std::to_string(r.triangles) + "," + k.kernel +
             "," + k.clock + "," + runs + std::to_string(k.bytes_read) + "," + std::to_string(k.bytes_written) + "," +
             stats(k.stats) + "," + fmt("%.3f", k.mvertices_per_s) + "," + fmt("%.3f", k.gb_per_s) + "\n";
  for (const OverheadResult& r : b.overheads)
    csv += head + "capsule-slice," + std::to_string(r.vertices) + ",,overhead-arc-uniform,wall-clock," + runs + ",," +
           stats(r.stats) + ",,\n";
  return writeFileAtomic(o.csv, csv);
}

void printRigs(const BenchOptions& o, const vk::Context& c, const std::vector<RigCase>& cases) {
  std::printf("device: %s; driver: %s; %d frames after %d warm-up, one submit per frame\n", c.deviceName().c_str(),
              c.driverInfo().c_str(), o.frames, o.warmup);
  std::printf("\n%-20s %9s %7s %9s %7s %-16s %9s %9s %9s\n", "rig", "vertices", "targets", "entries", "active",
              "kernel", "min ms", "median ms", "p95 ms");
  for (const RigCase& rc : cases)
    for (const KernelResult* k : {&rc.arc, &rc.linear, &rc.cpu})
      std::printf("%-20s %9zu %7zu %9zu %7zu %-16s %9.3f %9.3f %9.3f\n", rc.mesh.c_str(), rc.vertices, rc.targets,
                  rc.entries, rc.active, k->kernel.c_str(), k->stats.min, k->stats.median, k->stats.p95);
  std::printf("\n");
  for (const RigCase& rc : cases)
    std::printf("%s, %zu vertices, %zu targets (%zu entries, built in %.0f ms), %zu active: arc / linear rig "
                "kernel time %.2fx\n",
                rc.mesh.c_str(), rc.vertices, rc.targets, rc.entries, rc.build_ms, rc.active, rc.arc_over_linear);
}

Status writeRigsJson(const BenchOptions& o, const vk::Context& c, const std::vector<RigCase>& cases) {
  J list = J::array();
  for (const RigCase& rc : cases) {
    J kernels = J::array();
    for (const KernelResult* k : {&rc.arc, &rc.linear, &rc.cpu}) {
      J kj = {{"kernel", k->kernel}, {"clock", k->clock}};
      addStats(&kj, k->stats);
      kj["samples_ms"] = k->samples_ms;
      kernels.push_back(std::move(kj));
    }
    list.push_back({{"rig", rc.mesh}, {"vertices", rc.vertices}, {"targets", rc.targets}, {"entries", rc.entries},
                    {"active_targets", rc.active}, {"build_ms", rc.build_ms}, {"kernels", std::move(kernels)},
                    {"arc_over_linear_time", rc.arc_over_linear}});
  }
  const J doc = {{"tool", "morph bench --rig"},
                 {"device", {{"name", c.deviceName()}, {"driver", c.driverInfo()}}},
                 {"settings", {{"frames", o.frames}, {"warmup", o.warmup}, {"submits_per_frame", 1}}},
                 {"bytes_read_per_active_entry",
                  {{"arc", vk::GpuRig::kArcBytesPerEntry}, {"linear", vk::GpuRig::kLinearBytesPerEntry}}},
                 {"bytes_per_vertex", {{"read", 16 + 8}, {"written", kOutputBytes}}},
                 {"rigs", std::move(list)}};
  return writeFileAtomic(o.json, doc.dump(2) + "\n");
}

}  // namespace morph::tools::bench
