#include "app/progress_line.h"

#include <cstdio>

namespace povtrace {

ProgressLine::ProgressLine(bool shown) : shown_(shown), start_(Clock::now()), lastDrawn_(start_) {}

void ProgressLine::update(std::size_t done, std::size_t all) {
    if (!shown_ || all == 0) return;
    const Clock::time_point now = Clock::now();
    if (now - lastDrawn_ < std::chrono::milliseconds(200) && done < all) return;
    lastDrawn_ = now;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double fraction = double(done) / double(all);
    const double left = fraction > 0 ? elapsed * (1.0 - fraction) / fraction : 0.0;
    std::fprintf(stderr, "\rpovtrace: traced %3d%% (%zu of %zu blocks), about %.0f s left\033[K", int(100 * fraction), done,
                 all, left);
    std::fflush(stderr);
    drawn_ = true;
}

void ProgressLine::finish() {
    if (!drawn_) return;
    std::fprintf(stderr, "\r\033[K");
    std::fflush(stderr);
    drawn_ = false;
}

}  // namespace povtrace
