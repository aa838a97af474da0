#include "parser/token_stream.h"

#include "lexer/diagnostic.h"

#include <algorithm>

namespace povtrace {

namespace {
// Deeper than any real scene nests files and macros; a file including itself, or a macro calling
// itself without end, gets here quickly and stops with a message instead of exhausting the stack.
constexpr std::size_t kMaxDepth = 400;
}  // namespace

TokenStream::TokenStream(SourceManager& sources, FileId mainFile, std::vector<std::filesystem::path> libraryPaths)
    : sources_(sources),
      sceneFolder_(std::filesystem::path(sources.file(mainFile).name).parent_path()),
      libraryPaths_(std::move(libraryPaths)) {
    levels_.push_back({Lexer(sources_, mainFile), LevelKind::File, {}});
}

const Token* TokenStream::nextRecorded(Level& level) {
    if (!level.recording) return nullptr;
    // Each recording may use up to its own cap of the budget that all of them share.
    const std::size_t recorded = level.recording->size();
    std::size_t allowed = recorded >= kMaxRecordingTokens ? 0 : std::min(recordingBudget_, kMaxRecordingTokens - recorded);
    const std::size_t before = allowed;
    if (const Token* token = level.recording->at(level.nextRecorded, allowed)) {
        recordingBudget_ -= before - allowed;
        return token;
    }
    level.lexer = level.recording->frontier();
    level.recording = nullptr;
    return nullptr;
}

void TokenStream::replayFrom(Level& level, SourceLocation start) {
    auto& recording = recordings_[{start.file, start.line, start.column}];
    if (!recording) recording = std::make_unique<TokenRecording>(sources_, start);
    level.recording = recording.get();
    level.nextRecorded = 0;
}

const Token& TokenStream::peekSlowly() {
    for (;;) {
        Level& level = levels_.back();
        if (!level.putBack.empty()) return level.putBack.back();
        const Token* token = nextRecorded(level);
        if (!token) token = &level.putBack.emplace_back(level.lexer.next());
        // An included file's end pops its level silently. A macro's body that runs into the end of its
        // file has lost its #end: the end of file stays, to be reported there.
        if (token->is(TokenKind::EndOfFile) && levels_.size() > 1 && level.kind == LevelKind::File) {
            levels_.pop_back();
            if (onFileEnd_) onFileEnd_();
            continue;
        }
        return *token;
    }
}

Token TokenStream::take() {
    const Token& next = peek();
    Level& level = levels_.back();
    if (!level.putBack.empty()) {
        Token token = std::move(level.putBack.back());
        level.putBack.pop_back();
        return token;
    }
    // Taken from the recording. The end of the file repeats forever, as a lexer's does.
    if (!next.is(TokenKind::EndOfFile)) ++level.nextRecorded;
    return next;
}

void TokenStream::skip() {
    const Token& next = peek();
    Level& level = levels_.back();
    if (!level.putBack.empty()) {
        level.putBack.pop_back();
        return;
    }
    if (!next.is(TokenKind::EndOfFile)) ++level.nextRecorded;
}

void TokenStream::unget(Token token) { levels_.back().putBack.push_back(std::move(token)); }

std::filesystem::path TokenStream::resolve(const std::string& name) const {
    const std::filesystem::path asWritten(name);
    if (asWritten.is_absolute()) return asWritten;
    // The scene's folder first, then each library path in order, as the user's +L switches list them.
    std::vector<std::filesystem::path> folders{sceneFolder_};
    folders.insert(folders.end(), libraryPaths_.begin(), libraryPaths_.end());
    for (const auto& folder : folders) {
        auto candidate = folder / asWritten;
        std::error_code ignored;
        if (std::filesystem::exists(candidate, ignored)) return candidate;
    }
    return {};
}

void TokenStream::include(const std::string& name, SourceLocation where) {
    if (levels_.size() >= kMaxDepth)
        throw SceneError(where, "too many nested include files and macros (is '" + name + "' including itself?)");
    const auto path = resolve(name);
    if (path.empty()) throw SceneError(where, "cannot find include file '" + name + "'");
    const auto file = sources_.load(path, where);
    if (!file) throw SceneError(where, "cannot read include file '" + path.string() + "'");
    levels_.push_back({Lexer(sources_, *file), LevelKind::File, {}});
}

void TokenStream::pushMacro(SourceLocation start) {
    if (levels_.size() >= kMaxDepth)
        throw SceneError(start, "too many nested macro calls (does a macro call itself without end?)");
    levels_.push_back({Lexer(sources_, start), LevelKind::Macro, {}});
    replayFrom(levels_.back(), start);
}

void TokenStream::popMacro() {
    if (levels_.size() > 1 && levels_.back().kind == LevelKind::Macro) levels_.pop_back();
}

void TokenStream::seek(SourceLocation start) {
    Level& level = levels_.back();
    level.putBack.clear();
    replayFrom(level, start);
}

}  // namespace povtrace
