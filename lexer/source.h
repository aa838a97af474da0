#pragma once
// Source files and positions. Every token points back into a SourceFile through a SourceLocation,
// and every file remembers where it was included from, so a diagnostic can print the include chain.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace povtrace {

using FileId = std::uint32_t;
inline constexpr FileId kNoFile = 0xffffffffu;

// 1-based line and column; column counts bytes, as POV-Ray's own messages do.
struct SourceLocation {
    FileId file = kNoFile;
    std::uint32_t line = 0;
    std::uint32_t column = 0;

    bool valid() const { return file != kNoFile; }
};

struct SourceFile {
    std::string name;  // as the user or the #include spelled it, resolved to a path
    std::string text;
    SourceLocation includedFrom;  // invalid for the top-level scene and for command-line text
    std::vector<std::uint32_t> lineStarts;  // byte offset of each line's first character

    std::string_view line(std::uint32_t lineNumber) const;
};

// Owns every file read during one parse. Files are never unloaded, so string_views into them stay valid.
class SourceManager {
public:
    // Reads a file from disk; nullopt when it cannot be opened.
    std::optional<FileId> load(const std::filesystem::path& path, SourceLocation includedFrom = {});
    // Registers text that did not come from a file (a test, a Declare= switch).
    FileId add(std::string name, std::string text, SourceLocation includedFrom = {});

    const SourceFile& file(FileId id) const { return *files_.at(id); }
    std::size_t fileCount() const { return files_.size(); }

private:
    std::vector<std::unique_ptr<SourceFile>> files_;
};

}  // namespace povtrace
