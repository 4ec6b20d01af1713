#include "vk/timestamps.h"

#include <vector>

#include "vk/check.h"

namespace hollow::vk {

KernelTimer::KernelTimer(Context& ctx, std::uint32_t capacity) : ctx_(ctx), capacity_(capacity) {
    if (!ctx.timestampsSupported || ctx.properties.limits.timestampPeriod <= 0.0f) {
        return;
    }
    VkQueryPoolCreateInfo info{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
    info.queryType = VK_QUERY_TYPE_TIMESTAMP;
    info.queryCount = capacity;
    HOLLOW_VK_CHECK(vkCreateQueryPool(ctx.device, &info, nullptr, &pool_));
}

KernelTimer::~KernelTimer() {
    if (pool_) {
        vkDestroyQueryPool(ctx_.device, pool_, nullptr);
    }
}

void KernelTimer::reset(VkCommandBuffer cmd) {
    used_ = 0;
    kernelOfPair_.clear();
    if (pool_) {
        vkCmdResetQueryPool(cmd, pool_, 0, capacity_);
    }
}

void KernelTimer::begin(VkCommandBuffer cmd, std::size_t kernel) {
    if (!pool_ || used_ + 2 > capacity_) {
        return;
    }
    vkCmdWriteTimestamp(cmd, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, pool_, used_);
    kernelOfPair_.push_back(kernel);
}

void KernelTimer::end(VkCommandBuffer cmd) {
    if (!pool_ || kernelOfPair_.size() * 2 != used_ + 2) {
        return;
    }
    vkCmdWriteTimestamp(cmd, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, pool_, used_ + 1);
    used_ += 2;
}

void KernelTimer::collect() {
    if (!pool_ || used_ == 0) {
        return;
    }
    std::vector<std::uint64_t> ticks(used_);
    HOLLOW_VK_CHECK(vkGetQueryPoolResults(ctx_.device, pool_, 0, used_, ticks.size() * sizeof(std::uint64_t),
                                          ticks.data(), sizeof(std::uint64_t),
                                          VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
    double period = ctx_.properties.limits.timestampPeriod * 1e-9;
    for (std::size_t i = 0; i < kernelOfPair_.size(); ++i) {
        seconds_[kernelOfPair_[i]] += double(ticks[2 * i + 1] - ticks[2 * i]) * period;
    }
    used_ = 0;
    kernelOfPair_.clear();
}

}  // namespace hollow::vk
