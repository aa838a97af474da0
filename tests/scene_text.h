#pragma once
// A scene written into a test as a string, parsed: what many unit tests start from.

#include "lexer/source.h"
#include "parser/parser.h"

#include <string>

namespace povtrace {

// `text` parsed with the default options as a 3.7 scene: a `#version 3.7;` line goes first, so the
// text's own lines count from 2.
inline ParseResult parseSceneText(const std::string& text) {
    SourceManager sources;
    const FileId file = sources.add("scene_text.pov", "#version 3.7;\n" + text);
    return parseScene(sources, file, ParseOptions{});
}

}  // namespace povtrace
