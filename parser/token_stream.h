#pragma once
// The tokens of a scene and the files it includes, as one stream. #include pushes a new lexer;
// the end of an included file pops it, so the parser never sees a file boundary.

#include "lexer/lexer.h"
#include "lexer/source.h"

#include <filesystem>
#include <vector>

namespace povtrace {

class TokenStream {
public:
    // `libraryPaths` are searched, in order, for files the scene includes.
    TokenStream(SourceManager& sources, FileId mainFile, std::vector<std::filesystem::path> libraryPaths);

    const Token& peek();
    Token take();
    // Puts `token` back; the next take() returns it.
    void unget(Token token);

    // Opens `name` (as written in an #include at `where`) and makes its tokens come next.
    void include(const std::string& name, SourceLocation where);

    const SourceManager& sources() const { return sources_; }

private:
    std::filesystem::path resolve(const std::string& name) const;
    void fill();

    SourceManager& sources_;
    std::filesystem::path sceneFolder_;
    std::vector<std::filesystem::path> libraryPaths_;
    // One level per open file. Tokens put back belong to the level they are put back on, so tokens read
    // ahead of an #include come after the included file, as they should.
    struct Level {
        Lexer lexer;
        std::vector<Token> putBack;  // a stack: back() comes next
    };
    std::vector<Level> levels_;
};

}  // namespace povtrace
