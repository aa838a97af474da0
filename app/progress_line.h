#pragma once
// The line that shows how far tracing has got, rewritten in place on a terminal:
//   povtrace: traced 45% (52 of 117 blocks), about 12 s left

#include <chrono>
#include <cstddef>

namespace povtrace {

class ProgressLine {
public:
    explicit ProgressLine(bool shown);
    bool shown() const { return shown_; }
    // Redraws the line, at most a few times a second.
    void update(std::size_t done, std::size_t all);
    // Clears the line, so that what follows starts on a clean one.
    void finish();

private:
    using Clock = std::chrono::steady_clock;
    bool shown_;
    bool drawn_ = false;
    Clock::time_point start_, lastDrawn_;
};

}  // namespace povtrace
