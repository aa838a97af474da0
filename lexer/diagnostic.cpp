#include "lexer/diagnostic.h"

namespace povtrace {

namespace {

std::string_view severityName(Severity severity) {
    return severity == Severity::Warning ? "warning" : "error";
}

// "FILE:LINE:COL", leaving out the parts that are not known.
std::string position(const SourceFile& file, SourceLocation location) {
    std::string out = file.name;
    if (location.line != 0) {
        out += ':';
        out += std::to_string(location.line);
        if (location.column != 0) {
            out += ':';
            out += std::to_string(location.column);
        }
    }
    return out;
}

// White space that lines the caret up under `column` of `line`. Tabs are copied so that the terminal expands
// them the same way in both lines, and a UTF-8 character takes one cell however many bytes it has.
std::string caretLine(std::string_view line, std::uint32_t column) {
    std::string out;
    for (std::size_t i = 0; i + 1 < column; ++i) {
        if (i >= line.size()) {
            out += ' ';
            continue;
        }
        const unsigned char c = static_cast<unsigned char>(line[i]);
        if (c == '\t') {
            out += '\t';
        } else if ((c & 0xC0) != 0x80) {  // continuation bytes share the cell of their lead byte
            out += ' ';
        }
    }
    out += '^';
    return out;
}

}  // namespace

std::string formatDiagnostic(const Diagnostic& diagnostic, const SourceManager& sources) {
    const SourceLocation location = diagnostic.location;
    std::string out;
    if (!location.valid() || location.file >= sources.fileCount()) {
        out += "povtrace: ";
        out += severityName(diagnostic.severity);
        out += ": " + diagnostic.message + '\n';
        return out;
    }

    const SourceFile& file = sources.file(location.file);
    out += position(file, location);
    out += ": ";
    out += severityName(diagnostic.severity);
    out += ": " + diagnostic.message + '\n';

    if (location.line != 0 && location.line <= file.lineStarts.size()) {
        out += file.line(location.line);
        out += '\n';
        if (location.column != 0) {
            out += caretLine(file.line(location.line), location.column);
            out += '\n';
        }
    }

    // The include chain, innermost first. The bound on its length only guards against a chain that loops,
    // which SourceManager never builds.
    SourceLocation from = file.includedFrom;
    for (std::size_t depth = 0;
         from.valid() && from.file < sources.fileCount() && depth < sources.fileCount(); ++depth) {
        const SourceFile& includer = sources.file(from.file);
        out += "  included from " + position(includer, from) + '\n';
        from = includer.includedFrom;
    }
    return out;
}

}  // namespace povtrace
