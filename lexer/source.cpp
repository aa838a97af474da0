#include "lexer/source.h"

#include <fstream>
#include <system_error>

namespace povtrace {

namespace {

// A line ends at "\n", "\r\n" or a lone "\r" (old Mac files); the lexer counts lines the same way.
std::vector<std::uint32_t> findLineStarts(std::string_view text) {
    std::vector<std::uint32_t> starts{0};
    // Most files break lines with "\n" alone: then a search for each one does, a byte at a time
    // only where there is a "\r" too.
    if (text.find('\r') == text.npos) {
        for (std::size_t at = text.find('\n'); at != text.npos; at = text.find('\n', at + 1))
            starts.push_back(static_cast<std::uint32_t>(at + 1));
        return starts;
    }
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (text[i] == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
        if (text[i] == '\n' || text[i] == '\r') starts.push_back(static_cast<std::uint32_t>(i + 1));
    }
    return starts;
}

}  // namespace

std::string_view SourceFile::line(std::uint32_t lineNumber) const {
    if (lineNumber == 0 || lineNumber > lineStarts.size()) return {};
    const std::size_t begin = lineStarts[lineNumber - 1];
    std::size_t end = lineNumber < lineStarts.size() ? lineStarts[lineNumber] : text.size();
    while (end > begin && (text[end - 1] == '\n' || text[end - 1] == '\r')) --end;
    return std::string_view(text).substr(begin, end - begin);
}

std::optional<FileId> SourceManager::load(const std::filesystem::path& path, SourceLocation includedFrom) {
    // A directory opens like a file on POSIX systems and only fails when read.
    std::error_code error;
    if (std::filesystem::is_directory(path, error)) return std::nullopt;
    std::ifstream in(path, std::ios::binary);
    if (!in) return std::nullopt;
    std::string text;
    try {
        // In blocks: a character at a time through a stream buffer iterator cost as much as lexing.
        char block[1 << 16];
        while (in.read(block, sizeof block) || in.gcount() > 0) text.append(block, static_cast<std::size_t>(in.gcount()));
    } catch (const std::ios_base::failure&) {
        return std::nullopt;
    }
    if (in.bad()) return std::nullopt;

    // A UTF-8 byte order mark says how the file is encoded; it is not part of the scene, and leaving it
    // in would put every column of the first line off by three.
    if (text.starts_with("\xEF\xBB\xBF")) text.erase(0, 3);
    return add(path.string(), std::move(text), includedFrom);
}

FileId SourceManager::add(std::string name, std::string text, SourceLocation includedFrom) {
    auto file = std::make_unique<SourceFile>();
    file->name = std::move(name);
    file->text = std::move(text);
    file->includedFrom = includedFrom;
    file->lineStarts = findLineStarts(file->text);
    files_.push_back(std::move(file));
    return static_cast<FileId>(files_.size() - 1);
}

}  // namespace povtrace
