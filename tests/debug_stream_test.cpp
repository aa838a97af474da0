// The debug file as POV-Ray writes it; every expectation is what Debian's povray 3.7.0.10 wrote
// with +GD for the same #debug strings.

#include "app/debug_stream.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

namespace povtrace {
namespace {

std::string written(std::initializer_list<std::string> prints) {
    const auto path = std::filesystem::temp_directory_path() / ("povtrace-debug-" + std::to_string(getpid()) + ".txt");
    {
        DebugStream stream(path, false);
        for (const auto& text : prints) stream.print(text);
    }
    std::ifstream in(path, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    std::filesystem::remove(path);
    return text.str();
}

TEST(DebugStream, LinesAsGiven) {
    EXPECT_EQ(written({"x\ty\n", "no newline", "tail\n"}), "x\ty\nno newlinetail\n");
}

TEST(DebugStream, CarriageReturnIsALineBreak) { EXPECT_EQ(written({"tail\n", "\r\n", "after\n"}), "tail\n\n\nafter\n"); }

// Not after a parse error, a #warning or a rendered frame either, nor across animation frames: the
// portfolio scenes' last "\nGenerated the file: ..." is not in POV-Ray's file.
TEST(DebugStream, AnUnfinishedLastLineIsNotWritten) { EXPECT_EQ(written({"whole\n", "end"}), "whole\n"); }

TEST(DebugStream, LongLinesWrapAtEightyColumns) {
    const std::string as(145, 'a');
    EXPECT_EQ(written({as + "\n"}), std::string(80, 'a') + "\n" + std::string(65, 'a') + "\n");
}

TEST(DebugStream, WrapsBeforeABlankInTheLastQuarter) {
    std::string words;
    for (int i = 0; i < 22; ++i) words += i ? " word" : "word";
    std::string first;
    for (int i = 0; i < 16; ++i) first += i ? " word" : "word";
    EXPECT_EQ(written({words + "\n"}), first + "\n" + words.substr(first.size()) + "\n");
}

}  // namespace
}  // namespace povtrace
