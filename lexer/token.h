#pragma once
// Tokens are plain data: a kind, where it starts, and what it spells.

#include "lexer/keyword.h"
#include "lexer/source.h"

#include <string>
#include <string_view>

namespace povtrace {

enum class TokenKind : std::uint8_t {
    EndOfFile,
    Identifier,  // a name that is not a reserved word
    Keyword,     // a reserved word; Token::keyword says which
    Directive,   // '#' followed (possibly after blanks) by a reserved word: #declare, #if, ...
    Number,      // Token::number holds the value
    String,      // Token::text holds the value with escapes decoded

    // Punctuation and operators.
    LeftBrace, RightBrace,        // { }
    LeftParen, RightParen,        // ( )
    LeftBracket, RightBracket,    // [ ]
    LeftAngle, RightAngle,        // < >  (vector brackets and comparison share a token, as in POV-Ray)
    LessEqual, GreaterEqual,      // <= >=
    Equal, NotEqual,              // = !=
    Plus, Minus, Star, Slash,     // + - * /
    Comma, Semicolon, Colon,      // , ; :
    Dot, Question, Bang,          // . ? !
    Ampersand, Bar,               // & |
};

struct Token {
    TokenKind kind = TokenKind::EndOfFile;
    Keyword keyword = Keyword::None;  // for Keyword and Directive tokens
    SourceLocation location;
    std::string text;    // the spelling as written; for String tokens, the decoded value
    double number = 0.0;  // for Number tokens

    bool is(TokenKind k) const { return kind == k; }
    bool is(Keyword k) const { return kind == TokenKind::Keyword && keyword == k; }
    bool isDirective(Keyword k) const { return kind == TokenKind::Directive && keyword == k; }
};

// "'{'", "identifier 'Foo'", "keyword 'sphere'", "end of file": how a token is named in a message.
std::string describe(const Token& token);
std::string_view spelling(TokenKind kind);

}  // namespace povtrace
