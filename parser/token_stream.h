#pragma once
// The tokens of a scene as one stream, across the files it includes and the macros it calls.
//
// The stream is a stack of levels, each a lexer over one file: #include pushes a level that reads a
// new file from its start; a macro call pushes one that reads the macro's body where it was defined.
// A loop re-reads its body by moving the current level back to the loop's start. The end of an
// included file pops its level silently; macro levels are popped by the parser at the macro's #end.

#include "lexer/lexer.h"
#include "lexer/source.h"

#include <filesystem>
#include <functional>
#include <vector>

namespace povtrace {

class TokenStream {
public:
    enum class LevelKind { File, Macro };

    // `libraryPaths` are searched, in order, after the scene's folder, for files the scene includes.
    TokenStream(SourceManager& sources, FileId mainFile, std::vector<std::filesystem::path> libraryPaths);

    const Token& peek();
    Token take();
    // Puts `token` back; the next take() returns it.
    void unget(Token token);

    // Opens `name` (as written in an #include at `where`) and makes its tokens come next.
    void include(const std::string& name, SourceLocation where);
    // Reads on from `start` (a macro body) in a new level, until popMacro().
    void pushMacro(SourceLocation start);
    void popMacro();
    // Moves the current level back to `start`, dropping tokens read ahead: the next loop iteration.
    void seek(SourceLocation start);

    std::size_t depth() const { return levels_.size(); }
    LevelKind currentKind() const { return levels_.back().kind; }
    // Called when an included file ends and its level is popped (the parser closes its #local scope).
    void onFileEnd(std::function<void()> callback) { onFileEnd_ = std::move(callback); }

    const SourceManager& sources() const { return sources_; }
    // The file that #include, I/O and error messages take as "here".
    const std::filesystem::path& sceneFolder() const { return sceneFolder_; }
    std::filesystem::path resolve(const std::string& name) const;
    // Loads a data file (#read) into the source manager, so that its tokens have positions too.
    std::optional<FileId> load(const std::filesystem::path& path, SourceLocation where) {
        return sources_.load(path, where);
    }

private:
    void fill();

    SourceManager& sources_;
    std::filesystem::path sceneFolder_;
    std::vector<std::filesystem::path> libraryPaths_;
    // Tokens put back belong to the level they are put back on, so tokens read ahead of an #include
    // come after the included file, as they should.
    struct Level {
        Lexer lexer;
        LevelKind kind;
        std::vector<Token> putBack;  // a stack: back() comes next
    };
    std::vector<Level> levels_;
    std::function<void()> onFileEnd_;
};

}  // namespace povtrace
