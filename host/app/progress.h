// Progress on stderr: a redrawn bar on a terminal, a plain line every few seconds otherwise.
#pragma once
#include <chrono>
#include <cstdint>
#include <string>

namespace hollow {

class Progress {
public:
    // total == 0: time-limited work of `seconds` seconds.
    Progress(std::uint64_t total, double seconds, bool quiet);
    // done: samples so far, fractional within a sample.
    void update(double done, double mpathsPerSecond);
    void finish();
    double elapsed() const;

private:
    std::uint64_t total_;
    double seconds_;
    bool quiet_;
    bool tty_;
    std::chrono::steady_clock::time_point start_;
    double lastPrint_ = -1e9;
};

}  // namespace hollow
