#include "app/animation.h"

#include <algorithm>
#include <string>

namespace povtrace {

namespace {

// POV-Ray hands the clock and the frame identifiers to the scene as single-precision floats.
double asPovrayFloat(double value) { return double(float(value)); }

// +SF and +EF: 0 or a value of 1 and more is a frame number; a value between is a fraction of the
// frames, counted from 0 as POV-Ray counts it.
int subsetFrame(double value, int initialFrame, int finalFrame) {
    value = std::max(value, 0.0);
    if (value == 0.0 || value >= 1.0) return int(value);
    return int(float(double(finalFrame - initialFrame + 1) * value));
}

}  // namespace

AnimationPlan planAnimation(const Options& options) {
    AnimationPlan plan;
    const int givenInitial = options.initialFrame.value_or(0);
    const int givenFinal = options.finalFrame.value_or(0);
    const bool still = (givenInitial == 0 && givenFinal == 0) || (givenInitial == 1 && givenFinal == 1);
    if (still) {
        AnimationFrame frame;
        frame.clock = asPovrayFloat(options.clock);
        frame.clockOn = options.clockGiven;
        plan.frames.push_back(frame);
        return plan;
    }
    plan.animated = true;
    const int initialFrame = std::max(options.initialFrame.value_or(1), 0);
    int finalFrame = std::max(options.finalFrame.value_or(1), initialFrame);
    const int step = std::max(options.frameStep, 1);
    // A cyclic animation leaves out the last frame, which would repeat the first.
    if (options.cyclicAnimation) ++finalFrame;

    int first = initialFrame;
    if (options.subsetStartFrame)
        first = std::max(subsetFrame(*options.subsetStartFrame, initialFrame, finalFrame), initialFrame);
    int last = options.cyclicAnimation ? finalFrame - 1 : finalFrame;
    if (options.subsetEndFrame)
        last = std::max(subsetFrame(*options.subsetEndFrame, initialFrame, finalFrame), first);

    // 0/0 for a one-frame animation: POV-Ray's clock is then NaN, and so is ours.
    const double clockDelta = (options.finalClock - options.initialClock) / double(finalFrame - initialFrame);
    for (int number = first; number <= last; number += step) {
        AnimationFrame frame;
        frame.clock = asPovrayFloat(clockDelta * double(number - initialFrame) + options.initialClock);
        frame.clockOn = true;
        frame.clockDelta = asPovrayFloat(clockDelta);
        frame.frameNumber = number;
        frame.initialFrame = initialFrame;
        frame.finalFrame = finalFrame;
        frame.initialClock = asPovrayFloat(options.initialClock);
        frame.finalClock = asPovrayFloat(options.finalClock);
        plan.frames.push_back(frame);
    }
    for (int rest = finalFrame; rest >= 10; rest /= 10) ++plan.frameNumberDigits;
    return plan;
}

std::filesystem::path frameOutputPath(const std::filesystem::path& stillPath, const AnimationPlan& plan,
                                      const AnimationFrame& frame) {
    if (!plan.animated) return stillPath;
    std::string number = std::to_string(frame.frameNumber);
    if (int(number.size()) < plan.frameNumberDigits)
        number.insert(0, std::size_t(plan.frameNumberDigits) - number.size(), '0');
    std::filesystem::path path = stillPath;
    path.replace_filename(stillPath.stem().string() + number + stillPath.extension().string());
    return path;
}

}  // namespace povtrace
