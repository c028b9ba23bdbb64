// tools/cli/bench_timing.cpp — `morph bench`: one frame timed on the device (a
// timestamp pair around it, the output buffer it writes) and the statistics
// of the samples.
#include <algorithm>
#include <cmath>

#include "bench.h"

namespace morph::tools::bench {

Stats summarize(std::vector<double> ms) {
  Stats s;
  if (ms.empty()) return s;
  std::sort(ms.begin(), ms.end());
  const size_t n = ms.size();
  s.min = ms.front();
  s.max = ms.back();
  s.median = n % 2 ? ms[n / 2] : 0.5 * (ms[n / 2 - 1] + ms[n / 2]);
  // Nearest rank: the smallest sample with at least 95 % of them at or below it.
  const size_t rank = size_t(std::ceil(0.95 * double(n)));
  s.p95 = ms[std::min(n, std::max<size_t>(rank, 1)) - 1];
  double sum = 0;
  for (double v : ms) sum += v;
  s.mean = sum / double(n);
  return s;
}

void finish(KernelResult* r, size_t vertices) {
  r->stats = summarize(r->samples_ms);
  const double seconds = r->stats.median * 1e-3;
  if (seconds > 0) {
    r->mvertices_per_s = double(vertices) / seconds * 1e-6;
    r->gb_per_s = double(r->bytes_read + r->bytes_written) * double(vertices) / seconds * 1e-9;
  }
}

float frameT(int k) { return 0.05f + 0.9f * float(k % 19) / 18.0f; }

double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

Status OutputBuffer::create(VkDeviceSize size) {
  release();
  vk::BufferRequest request;
  request.size = size;
  request.usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_VERTEX_BUFFER_BIT |
                  VK_BUFFER_USAGE_TRANSFER_DST_BIT | VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT;
  request.preferred = VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT;
  request.what = "the output";
  return vk::createBuffer(c_->resources(), request, &buffer_);
}

void OutputBuffer::release() { vk::destroyBuffer(c_->resources(), &buffer_); }

Status TimestampTimer::create() {
  uint32_t n = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(c_->physicalDevice(), &n, nullptr);
  std::vector<VkQueueFamilyProperties> families(n);
  vkGetPhysicalDeviceQueueFamilyProperties(c_->physicalDevice(), &n, families.data());
  const uint32_t family = c_->queueFamily();
  valid_bits_ = family < n ? families[family].timestampValidBits : 0;
  period_ns_ = double(c_->properties().limits.timestampPeriod);
  if (valid_bits_ == 0)
    return Status::failure(c_->deviceName() + ": queue family " + std::to_string(family) +
                           " does not support timestamps (timestampValidBits = 0" +
                           (c_->properties().limits.timestampComputeAndGraphics ? "" : ", timestampComputeAndGraphics = false") +
                           "); cannot time the kernels");
  if (period_ns_ <= 0) return Status::failure(c_->deviceName() + ": timestampPeriod is 0; cannot time the kernels");
  return vk::createTimestampPool(c_->resources(), 2, valid_bits_, period_ns_, &pool_);
}

Status TimestampTimer::time(const std::function<void(VkCommandBuffer)>& record, double* ms) {
  const vk::ResourceDevice& d = c_->resources();
  Status s = c_->submitAndWait([&](VkCommandBuffer cmd) {
    vk::cmdResetTimestamps(d, cmd, pool_);
    vk::cmdWriteTimestamp(d, cmd, pool_, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, 0);
    record(cmd);
    vk::cmdWriteTimestamp(d, cmd, pool_, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, 1);
  });
  if (!s) return s;
  return vk::readTimestampMs(d, pool_, 0, ms);
}

}  // namespace morph::tools::bench
