// GPU time per kernel from timestamp queries written around each dispatch.
#pragma once
#include <map>
#include <string>

#include "vk/context.h"

namespace hollow::vk {

class KernelTimer {
public:
    KernelTimer(Context& ctx, std::uint32_t capacity);
    ~KernelTimer();
    KernelTimer(const KernelTimer&) = delete;
    KernelTimer& operator=(const KernelTimer&) = delete;

    void reset(VkCommandBuffer cmd);
    // Returns the query pair for one dispatch of `kernel`; no-op when timestamps are unsupported or full.
    void begin(VkCommandBuffer cmd, std::size_t kernel);
    void end(VkCommandBuffer cmd);
    // After the command buffer completed: adds each pair's duration to its kernel's total.
    void collect();
    const std::map<std::size_t, double>& secondsPerKernel() const { return seconds_; }
    bool enabled() const { return pool_ != VK_NULL_HANDLE; }

private:
    Context& ctx_;
    VkQueryPool pool_ = VK_NULL_HANDLE;
    std::uint32_t capacity_;
    std::uint32_t used_ = 0;
    std::vector<std::size_t> kernelOfPair_;
    std::map<std::size_t, double> seconds_;
};

}  // namespace hollow::vk
