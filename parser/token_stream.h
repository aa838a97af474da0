#pragma once
// The tokens of a scene as one stream, across the files it includes and the macros it calls.
//
// The stream is a stack of levels, each a lexer over one file: #include pushes a level that reads a
// new file from its start; a macro call pushes one that reads the macro's body where it was defined.
// A loop re-reads its body by moving the current level back to the loop's start. The end of an
// included file pops its level silently; macro levels are popped by the parser at the macro's #end.
// What is read again (macro bodies, loop bodies) is lexed once and then replayed from a recording.

#include "lexer/lexer.h"
#include "lexer/source.h"
#include "lexer/token_recording.h"

#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <tuple>
#include <vector>

namespace povtrace {

class TokenStream {
public:
    enum class LevelKind { File, Macro };

    // `libraryPaths` are searched, in order, after the scene's folder, for files the scene includes.
    TokenStream(SourceManager& sources, FileId mainFile, std::vector<std::filesystem::path> libraryPaths);

    const Token& peek() {
        // Most tokens come from a level's put-back stack or from a recording already made.
        Level& level = levels_.back();
        if (!level.putBack.empty()) return level.putBack.back();
        if (level.recording)
            if (const Token* token = level.recording->recorded(level.nextRecorded); token && !token->is(TokenKind::EndOfFile))
                return *token;
        return peekSlowly();
    }
    Token take();
    // Passes the next token by, as take() does, without handing it out.
    void skip();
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
    const Token& peekSlowly();

    SourceManager& sources_;
    std::filesystem::path sceneFolder_;
    std::vector<std::filesystem::path> libraryPaths_;
    // Tokens put back belong to the level they are put back on, so tokens read ahead of an #include
    // come after the included file, as they should.
    // A level that reads text again (a macro body, a loop's next iteration) reads it from a recording
    // of the tokens from that place on, shared by every call and iteration; past what may be recorded
    // it lexes on by itself.
    struct Level {
        Lexer lexer;  // when `recording` is null
        LevelKind kind;
        std::vector<Token> putBack;  // a stack: back() comes next
        TokenRecording* recording = nullptr;
        std::size_t nextRecorded = 0;
    };
    // The level's next token from its recording (recording it now if need be), or nullptr when it
    // reads by itself, from now on if the recording may not grow.
    const Token* nextRecorded(Level& level);
    void replayFrom(Level& level, SourceLocation start);
    std::vector<Level> levels_;
    // One recording per place read again, by where it starts. The caps keep a file read on and on
    // after a loop (a mesh that follows one) from being held in memory as tokens.
    std::map<std::tuple<FileId, std::uint32_t, std::uint32_t>, std::unique_ptr<TokenRecording>> recordings_;
    static constexpr std::size_t kMaxRecordingTokens = std::size_t(1) << 17;
    std::size_t recordingBudget_ = std::size_t(1) << 21;  // tokens all recordings together may still add
    std::function<void()> onFileEnd_;
};

}  // namespace povtrace
