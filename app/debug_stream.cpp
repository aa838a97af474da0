#include "app/debug_stream.h"

#include <algorithm>
#include <cctype>
#include <iostream>
#include <stdexcept>

namespace povtrace {

DebugStream::DebugStream(const std::filesystem::path& file, bool console) : console_(console) {
    if (file.empty()) return;
    file_.open(file, std::ios::binary | std::ios::trunc);
    if (!file_) throw std::runtime_error("cannot write the debug file '" + file.string() + "'");
    toFile_ = true;
}

void DebugStream::print(std::string_view text) {
    if (console_) std::cerr << text << std::flush;
    if (!toFile_) return;
    pending_ += text;
    writeCompleteLines();
}

void DebugStream::writeCompleteLines() {
    std::size_t lineStart = 0;
    std::size_t i = 0;
    while (i < pending_.size()) {
        if (pending_[i] == '\n' || pending_[i] == '\r') {
            file_ << std::string_view(pending_).substr(lineStart, i - lineStart) << '\n';
            lineStart = ++i;
            continue;
        }
        if (i - lineStart >= kWrapColumn) {
            // Break before the last blank within the line's last quarter, or else right here.
            const std::size_t reach = std::min(kWrapColumn / 4, i);
            std::size_t back = 0;
            while (back < reach && !std::isspace(static_cast<unsigned char>(pending_[i - back]))) ++back;
            if (back == reach) back = 0;
            i -= back;
            file_ << std::string_view(pending_).substr(lineStart, i - lineStart) << '\n';
            lineStart = i;
            continue;
        }
        ++i;
    }
    pending_.erase(0, lineStart);
    file_.flush();
}

}  // namespace povtrace
