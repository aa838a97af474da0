// POV-Ray's animation loop. Every expected value here is what Debian's povray 3.7.0.10 printed with
// #debug for frame_number, clock, clock_delta, initial_frame and final_frame, and the files it wrote,
// under the same switches.

#include "app/animation.h"

#include <gtest/gtest.h>

#include <initializer_list>
#include <string>
#include <vector>

namespace povtrace {
namespace {

AnimationPlan plan(std::initializer_list<std::string> arguments) {
    OptionParser parser;
    for (const std::string& argument : arguments) parser.parseArgument(argument);
    EXPECT_FALSE(parser.hasFatal());
    return planAnimation(parser.options());
}

std::vector<int> frameNumbers(const AnimationPlan& p) {
    std::vector<int> numbers;
    for (const AnimationFrame& frame : p.frames) numbers.push_back(frame.frameNumber);
    return numbers;
}

TEST(Animation, AStillIsFrameZeroAtTheClockOption) {
    const AnimationPlan still = plan({});
    EXPECT_FALSE(still.animated);
    ASSERT_EQ(still.frames.size(), 1u);
    EXPECT_EQ(still.frames[0].frameNumber, 0);
    EXPECT_FALSE(still.frames[0].clockOn);
    EXPECT_EQ(still.frames[0].finalFrame, 0);

    const AnimationPlan clocked = plan({"+K0"});
    EXPECT_TRUE(clocked.frames[0].clockOn);  // clock_on says the option was given, not that it is non-zero
    EXPECT_DOUBLE_EQ(plan({"+K0.5"}).frames[0].clock, 0.5);
}

TEST(Animation, BothFramesZeroOrBothOneIsAStill) {
    EXPECT_FALSE(plan({"+KFF0"}).animated);
    EXPECT_FALSE(plan({"+KFI1", "+KFF1"}).animated);
    EXPECT_FALSE(plan({"+KI2", "+KF3"}).animated);
    EXPECT_TRUE(plan({"+KFF1"}).animated);  // initial frame unset counts as 0
    EXPECT_TRUE(plan({"+KFI3"}).animated);
    EXPECT_EQ(frameNumbers(plan({"+KFI3"})), std::vector<int>{3});
}

TEST(Animation, TenFramesFromClockZeroToOne) {
    const AnimationPlan p = plan({"+KFF10"});
    EXPECT_EQ(frameNumbers(p), (std::vector<int>{1, 2, 3, 4, 5, 6, 7, 8, 9, 10}));
    EXPECT_NEAR(p.frames[1].clock, 0.1111, 5e-5);
    EXPECT_NEAR(p.frames[9].clock, 1.0, 1e-6);
    EXPECT_NEAR(p.frames[0].clockDelta, 0.1111, 5e-5);
    EXPECT_EQ(p.frames[0].initialFrame, 1);
    EXPECT_EQ(p.frames[0].finalFrame, 10);
    EXPECT_EQ(frameOutputPath("out/a.png", p, p.frames[2]), "out/a03.png");
}

TEST(Animation, CyclicLeavesOutTheFrameThatRepeatsTheFirst) {
    const AnimationPlan p = plan({"+KFI0", "+KFF4", "+KI0", "+KF2", "+KC"});
    EXPECT_EQ(frameNumbers(p), (std::vector<int>{0, 1, 2, 3, 4}));
    EXPECT_EQ(p.frames[0].finalFrame, 5);
    EXPECT_NEAR(p.frames[0].clockDelta, 0.4, 1e-6);
    EXPECT_NEAR(p.frames[4].clock, 1.6, 1e-6);
    EXPECT_EQ(frameOutputPath("a.png", p, p.frames[4]), "a4.png");
}

TEST(Animation, SubsetsByFrameAndByFraction) {
    EXPECT_EQ(frameNumbers(plan({"+KFF10", "+SF3", "+EF3"})), std::vector<int>{3});
    EXPECT_EQ(frameNumbers(plan({"+KFF7", "+SF5", "+EF20"})).size(), 16u);  // past the final frame
    EXPECT_EQ(frameNumbers(plan({"+KFF7", "+SF0.5", "+EF0.5"})), std::vector<int>{3});
    EXPECT_EQ(frameNumbers(plan({"+KFF7", "+SF0.3", "+EF0.99"})), (std::vector<int>{2, 3, 4, 5, 6}));
    EXPECT_EQ(frameNumbers(plan({"+KFI3", "+KFF9", "+SF0.5", "+EF0.5"})), std::vector<int>{3});
    const AnimationPlan hundred = plan({"+KFF100", "+SF0.5", "+EF0.5"});
    EXPECT_EQ(frameNumbers(hundred), std::vector<int>{50});
    EXPECT_NEAR(hundred.frames[0].clock, 0.4949, 5e-5);
    EXPECT_EQ(frameOutputPath("a.png", hundred, hundred.frames[0]), "a050.png");
}

TEST(Animation, FrameStep) {
    EXPECT_EQ(frameNumbers(plan({"+KFF12", "+STP5"})), (std::vector<int>{1, 6, 11}));
    EXPECT_EQ(frameNumbers(plan({"+KFF12", "+SF2", "+STP5"})), (std::vector<int>{2, 7, 12}));
    EXPECT_EQ(frameNumbers(plan({"+KFF2", "+STP2"})), std::vector<int>{1});
}

TEST(Animation, IniKeys) {
    OptionParser parser;
    parser.parseIniText("Initial_Frame=1\nFinal_Frame=30\nInitial_Clock=0\nFinal_Clock=2\nCyclic_Animation=on\n",
                        "anim.ini", {});
    const AnimationPlan p = planAnimation(parser.options());
    EXPECT_EQ(p.frames.size(), 30u);
    EXPECT_EQ(p.frames[0].finalFrame, 31);
    EXPECT_NEAR(p.frames[1].clock, 2.0 / 30.0, 1e-6);
}

}  // namespace
}  // namespace povtrace
