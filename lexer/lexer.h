#pragma once
// The POV-Ray SDL lexer: a tight loop over the characters of one SourceFile, producing Tokens.
// Comments (// and nested /* */) and white space are skipped. Errors throw SceneError at the
// offending character.

#include "lexer/source.h"
#include "lexer/token.h"

#include <optional>

namespace povtrace {

class Lexer {
public:
    Lexer(const SourceManager& sources, FileId file);
    // Starts at `start`, the location of a token read before: how loops and macros read text again.
    Lexer(const SourceManager& sources, SourceLocation start);

    // The next token; EndOfFile forever once the text is used up.
    Token next();

private:
    bool atEnd() const { return pos_ >= file_->text.size(); }
    // The character `ahead` places on, or '\0' past the end; no caller looks for a NUL, so none is mistaken.
    char peek(std::size_t ahead = 0) const;
    SourceLocation here() const { return {fileId_, line_, column_}; }
    void advance(std::size_t count = 1);  // over characters that are not line breaks
    void advanceLineBreak();              // over "\n", "\r\n" or a lone "\r"

    void skipTrivia();  // white space and comments
    void skipBlockComment();
    Token punctuation(TokenKind kind, SourceLocation start, std::size_t length);
    Token lexNumber(SourceLocation start);
    Token lexWord(SourceLocation start);
    Token lexString(SourceLocation start);
    std::optional<Token> lexDirective(SourceLocation start);  // nullopt for a lone '#', which is ignored

    const SourceFile* file_;  // a pointer, so that a lexer can be assigned a new position
    FileId fileId_;
    std::size_t pos_ = 0;
    std::uint32_t line_ = 1;
    std::uint32_t column_ = 1;
};

}  // namespace povtrace
