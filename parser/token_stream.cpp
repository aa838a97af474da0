#include "parser/token_stream.h"

#include "lexer/diagnostic.h"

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

void TokenStream::fill() {
    while (levels_.back().putBack.empty()) {
        Token token = levels_.back().lexer.next();
        if (token.is(TokenKind::EndOfFile) && levels_.size() > 1) {
            if (levels_.back().kind == LevelKind::Macro) {
                // A macro's body ran into the end of its file: its #end is missing. Report it there.
                levels_.back().putBack.push_back(std::move(token));
                return;
            }
            levels_.pop_back();
            if (onFileEnd_) onFileEnd_();
            continue;
        }
        levels_.back().putBack.push_back(std::move(token));
    }
}

const Token& TokenStream::peek() {
    fill();
    return levels_.back().putBack.back();
}

Token TokenStream::take() {
    fill();
    Token token = std::move(levels_.back().putBack.back());
    levels_.back().putBack.pop_back();
    return token;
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
}

void TokenStream::popMacro() {
    if (levels_.size() > 1 && levels_.back().kind == LevelKind::Macro) levels_.pop_back();
}

void TokenStream::seek(SourceLocation start) {
    Level& level = levels_.back();
    level.putBack.clear();
    level.lexer = Lexer(sources_, start);
}

}  // namespace povtrace
