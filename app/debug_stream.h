#pragma once
// The #debug stream (#debug, #render and #statistics text): verbatim on the console as the scene
// parses, and, with +GD, into a file the way POV-Ray's text streams write it — in whole lines,
// wrapped at 80 columns (at a blank in the line's last quarter where there is one), '\r' taken as a
// line break. An unfinished last line never reaches the file.

#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

namespace povtrace {

class DebugStream {
public:
    // `file` empty: no file. Throws std::runtime_error when the file cannot be written.
    DebugStream(const std::filesystem::path& file, bool console);
    DebugStream(const DebugStream&) = delete;
    DebugStream& operator=(const DebugStream&) = delete;

    void print(std::string_view text);

private:
    void writeCompleteLines();

    static constexpr std::size_t kWrapColumn = 80;
    std::ofstream file_;
    bool toFile_ = false;
    bool console_ = true;
    std::string pending_;  // text not yet written to the file: the start of a line, perhaps never ended
};

}  // namespace povtrace
