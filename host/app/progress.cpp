#include "app/progress.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <unistd.h>

namespace hollow {

Progress::Progress(std::uint64_t total, double seconds, bool quiet)
    : total_(total), seconds_(seconds), quiet_(quiet), tty_(isatty(fileno(stderr)) != 0),
      start_(std::chrono::steady_clock::now()) {}

double Progress::elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void Progress::update(double done, double mpathsPerSecond) {
    if (quiet_) {
        return;
    }
    double t = elapsed();
    // Plain lines (logs, CI) at most every 5 s; the terminal bar at most 10 times a second.
    if (t - lastPrint_ < (tty_ ? 0.1 : 5.0) && !(total_ && done >= double(total_))) {
        return;
    }
    lastPrint_ = t;
    double fraction = total_ ? done / double(total_) : std::min(1.0, t / seconds_);
    double eta = fraction > 0.0 ? t / fraction - t : 0.0;
    char bar[31];
    int filled = int(fraction * 30.0);
    for (int i = 0; i < 30; ++i) {
        bar[i] = i < filled ? '#' : '.';
    }
    bar[30] = '\0';
    std::fprintf(stderr, "%s[%s] %.*f%s spp  %.2f Mpaths/s  %.1fs elapsed  ETA %.1fs%s", tty_ ? "\r" : "", bar,
                 done == std::floor(done) ? 0 : 1, done, total_ ? ("/" + std::to_string(total_)).c_str() : "", mpathsPerSecond, t, eta, tty_ ? "" : "\n");
    std::fflush(stderr);
}

void Progress::finish() {
    if (!quiet_ && tty_) {
        std::fprintf(stderr, "\n");
    }
}

}  // namespace hollow
