#include "lexer/lexer.h"

#include "lexer/decimal_fast_path.h"
#include "lexer/diagnostic.h"

#include <cfloat>
#include <charconv>
#include <cstdio>
#include <initializer_list>
#include <system_error>

// The rules follow povray 3.7.0's tokenizer, checked by experiment where its manual is vague:
//   - block comments nest; inside one only "/*" and "*/" mean anything;
//   - a string may run over several lines, but a backslash right before a line break is an error;
//   - white space is " \t\n\v\f\r" plus NUL and Ctrl-Z, which povray skips too;
//   - white space and comments may come between a '#' and the directive's name, and a '#' before no name
//     at all is dropped;
//   - a number is digits, an optional '.' and digits, an optional exponent. "5." is a number, and so it
//     stays in "5.x"; a second '.' is an error ("1.2.3", "1e5.").
// Where we part from it:
//   - "1e" and "1e+" are errors; povray reads them as 1;
//   - a '#' before a name that is not a reserved word is an error; povray drops the '#' and reads the name;
//   - '@', '$', '`', '~', '\', '^', '%' and "'" are errors, where povray makes tokens that no rule accepts;
//   - an unknown escape such as "\q" is kept as written, where povray rejects it (see lexString);
//   - there is no length limit; povray stops at 255 characters in an identifier or a string.

namespace povtrace {

namespace {

constexpr bool isDigit(char c) {
    return c >= '0' && c <= '9';
}
constexpr bool isIdentifierStart(char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
}
constexpr bool isIdentifierChar(char c) {
    return isIdentifierStart(c) || isDigit(c);
}

int hexDigitValue(char c) {
    if (isDigit(c)) return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

// The first of the characters in `stops` at or after `from`, or npos. A plain loop: the library's
// find_first_of calls memchr once for every character it passes, which made comments cost more than code.
template <std::size_t N>
std::size_t findFirstOf(const std::string& text, std::size_t from, const char (&stops)[N]) {
    for (std::size_t at = from; at < text.size(); ++at)
        for (std::size_t k = 0; k + 1 < N; ++k)
            if (text[at] == stops[k]) return at;
    return std::string::npos;
}

// Designated initializers would read better, but GCC's -Wextra flags every member they leave out.
Token makeToken(TokenKind kind, SourceLocation location, std::string text = {},
                Keyword keyword = Keyword::None) {
    Token token;
    token.kind = kind;
    token.keyword = keyword;
    token.location = location;
    token.text = std::move(text);
    return token;
}

// Messages are built by appending: GCC 12 warns, wrongly, about `"literal" + std::string(...)` (-Wrestrict).
std::string concat(std::initializer_list<std::string_view> parts) {
    std::string out;
    for (std::string_view part : parts) out += part;
    return out;
}

// A character as a message shows it: '@', or '\x01' for one that would not print.
std::string quoteCharacter(char c) {
    const unsigned char u = static_cast<unsigned char>(c);
    if (u >= 0x20 && u < 0x7f) return std::string("'") + c + "'";
    char buffer[8];
    std::snprintf(buffer, sizeof buffer, "'\\x%02x'", u);
    return buffer;
}

// \uXXXX names a UCS-2 character; strings hold UTF-8.
void appendUtf8(std::string& out, unsigned codePoint) {
    if (codePoint < 0x80) {
        out += static_cast<char>(codePoint);
    } else if (codePoint < 0x800) {
        out += static_cast<char>(0xC0 | (codePoint >> 6));
        out += static_cast<char>(0x80 | (codePoint & 0x3F));
    } else {
        out += static_cast<char>(0xE0 | (codePoint >> 12));
        out += static_cast<char>(0x80 | ((codePoint >> 6) & 0x3F));
        out += static_cast<char>(0x80 | (codePoint & 0x3F));
    }
}

// The character a one-letter escape such as \n stands for, or 0 when the letter starts no such escape.
char simpleEscape(char letter) {
    switch (letter) {
    case 'a': return '\a';
    case 'b': return '\b';
    case 'f': return '\f';
    case 'n': return '\n';
    case 'r': return '\r';
    case 't': return '\t';
    case 'v': return '\v';
    case '\\': return '\\';
    case '"': return '"';
    case '\'': return '\'';
    default: return 0;
    }
}

// The value of a well-formed number spelling. A value too small for a double becomes zero (or a
// denormal), as with strtod; one too large is an error, where povray would carry on with infinity.
double numberValue(std::string_view spelling, SourceLocation start) {
    if (const std::optional<double> exact = exactDecimalValue(spelling)) return *exact;
    const char* first = spelling.data();
    const char* last = first + spelling.size();
    double value = 0.0;
    if (std::from_chars(first, last, value).ec == std::errc()) return value;

    // Out of range. The wider type tells which way; past even its range, the exponent's sign does.
    long double wide = 0.0L;
    if (std::from_chars(first, last, wide).ec == std::errc()) {
        if (wide <= DBL_MAX) return static_cast<double>(wide);
    } else if (spelling.find("e-") != spelling.npos || spelling.find("E-") != spelling.npos) {
        return 0.0;
    }
    throw SceneError(start, concat({"number ", spelling, " is too large"}));
}

}  // namespace

Lexer::Lexer(const SourceManager& sources, FileId file) : file_(&sources.file(file)), fileId_(file) {
    // SourceManager::load drops a byte order mark; text added directly may still have one. Columns count
    // bytes, so the first token is in column 4.
    if (file_->text.starts_with("\xEF\xBB\xBF")) advance(3);
}

Lexer::Lexer(const SourceManager& sources, SourceLocation start)
    : file_(&sources.file(start.file)), fileId_(start.file) {
    pos_ = file_->lineStarts.at(start.line - 1) + (start.column - 1);
    line_ = start.line;
    column_ = start.column;
}

char Lexer::peek(std::size_t ahead) const {
    const std::size_t at = pos_ + ahead;
    return at < file_->text.size() ? file_->text[at] : '\0';
}

void Lexer::advance(std::size_t count) {
    pos_ += count;
    column_ += static_cast<std::uint32_t>(count);
}

void Lexer::advanceLineBreak() {
    if (peek() == '\r' && peek(1) == '\n') ++pos_;
    ++pos_;
    ++line_;
    column_ = 1;
}

Token Lexer::next() {
    for (;;) {
        skipTrivia();
        const SourceLocation start = here();
        if (atEnd()) return makeToken(TokenKind::EndOfFile, start);

        const char c = file_->text[pos_];
        switch (c) {
        case '{': return punctuation(TokenKind::LeftBrace, start, 1);
        case '}': return punctuation(TokenKind::RightBrace, start, 1);
        case '(': return punctuation(TokenKind::LeftParen, start, 1);
        case ')': return punctuation(TokenKind::RightParen, start, 1);
        case '[': return punctuation(TokenKind::LeftBracket, start, 1);
        case ']': return punctuation(TokenKind::RightBracket, start, 1);
        case '<':
            if (peek(1) == '=') return punctuation(TokenKind::LessEqual, start, 2);
            return punctuation(TokenKind::LeftAngle, start, 1);
        case '>':
            if (peek(1) == '=') return punctuation(TokenKind::GreaterEqual, start, 2);
            return punctuation(TokenKind::RightAngle, start, 1);
        case '=': return punctuation(TokenKind::Equal, start, 1);
        case '!':
            if (peek(1) == '=') return punctuation(TokenKind::NotEqual, start, 2);
            return punctuation(TokenKind::Bang, start, 1);
        case '+': return punctuation(TokenKind::Plus, start, 1);
        case '-': return punctuation(TokenKind::Minus, start, 1);
        case '*': return punctuation(TokenKind::Star, start, 1);
        case '/': return punctuation(TokenKind::Slash, start, 1);  // comments were skipped above
        case ',': return punctuation(TokenKind::Comma, start, 1);
        case ';': return punctuation(TokenKind::Semicolon, start, 1);
        case ':': return punctuation(TokenKind::Colon, start, 1);
        case '?': return punctuation(TokenKind::Question, start, 1);
        case '&': return punctuation(TokenKind::Ampersand, start, 1);
        case '|': return punctuation(TokenKind::Bar, start, 1);
        case '.':
            // ".5" is a number; a '.' before anything else selects a component, as in "V.x".
            if (isDigit(peek(1))) return lexNumber(start);
            return punctuation(TokenKind::Dot, start, 1);
        case '"': return lexString(start);
        case '#':
            if (std::optional<Token> directive = lexDirective(start)) return *directive;
            continue;  // a '#' before no name is dropped
        default:
            if (isDigit(c)) return lexNumber(start);
            if (isIdentifierStart(c)) return lexWord(start);
            throw SceneError(start, concat({"unexpected character ", quoteCharacter(c)}));
        }
    }
}

void Lexer::skipTrivia() {
    const std::string& text = file_->text;
    while (pos_ < text.size()) {
        switch (text[pos_]) {
        case ' ':
        case '\t':
        case '\v':
        case '\f':
        case '\0':
        case '\x1a':  // Ctrl-Z, which DOS editors put at the end of a file
            advance();
            break;
        case '\n':
        case '\r': advanceLineBreak(); break;
        case '/':
            if (peek(1) == '*') {
                skipBlockComment();
            } else if (peek(1) == '/') {
                const std::size_t end = findFirstOf(text, pos_, "\n\r");
                advance((end == text.npos ? text.size() : end) - pos_);
            } else {
                return;
            }
            break;
        default: return;
        }
    }
}

void Lexer::skipBlockComment() {
    // An unclosed comment is reported at the outermost "/*": since comments nest, an inner one left open
    // leaves every enclosing one open too.
    const SourceLocation start = here();
    const std::string& text = file_->text;
    advance(2);
    int depth = 1;
    while (depth > 0) {
        const std::size_t stop = findFirstOf(text, pos_, "*/\n\r");
        if (stop == text.npos) throw SceneError(start, "unterminated comment");
        advance(stop - pos_);
        const char c = text[pos_];
        if (c == '\n' || c == '\r') {
            advanceLineBreak();
        } else if (c == '*' && peek(1) == '/') {
            --depth;
            advance(2);
        } else if (c == '/' && peek(1) == '*') {
            ++depth;
            advance(2);
        } else {
            advance();
        }
    }
}

Token Lexer::punctuation(TokenKind kind, SourceLocation start, std::size_t length) {
    Token token = makeToken(kind, start, std::string(file_->text.data() + pos_, length));
    advance(length);
    return token;
}

Token Lexer::lexNumber(SourceLocation start) {
    const std::size_t begin = pos_;
    auto spellingSoFar = [&] { return std::string_view(file_->text).substr(begin, pos_ - begin); };

    while (isDigit(peek())) advance();
    if (peek() == '.') {
        advance();
        while (isDigit(peek())) advance();
    }
    if (peek() == 'e' || peek() == 'E') {
        advance();
        if (peek() == '+' || peek() == '-') advance();
        if (!isDigit(peek())) {
            throw SceneError(
                start, concat({"malformed number '", spellingSoFar(), "': the exponent has no digits"}));
        }
        while (isDigit(peek())) advance();
    }
    // Any '.' still here follows a fraction or an exponent: povray rejects "1.2.3", and so do we.
    if (peek() == '.') {
        advance();
        throw SceneError(start, concat({"malformed number '", spellingSoFar(), "': unexpected '.'"}));
    }

    Token token = makeToken(TokenKind::Number, start, std::string(spellingSoFar()));
    token.number = numberValue(token.text, start);
    return token;
}

Token Lexer::lexWord(SourceLocation start) {
    const std::size_t begin = pos_;
    while (isIdentifierChar(peek())) advance();
    std::string word = file_->text.substr(begin, pos_ - begin);
    if (const std::optional<Keyword> keyword = lookupKeyword(word)) {
        return makeToken(TokenKind::Keyword, start, std::move(word), *keyword);
    }
    return makeToken(TokenKind::Identifier, start, std::move(word));
}

Token Lexer::lexString(SourceLocation start) {
    const std::string& text = file_->text;
    advance();  // the opening quote
    std::string value;
    for (;;) {
        // Copy the plain run up to the next character that needs a decision in one go.
        const std::size_t stop = findFirstOf(text, pos_, "\"\\\n\r");
        if (stop == text.npos) throw SceneError(start, "unterminated string");
        value.append(text, pos_, stop - pos_);
        advance(stop - pos_);

        const char c = text[pos_];
        if (c == '"') {
            advance();
            break;
        }
        if (c == '\n' || c == '\r') {
            const std::size_t lineBreak = pos_;
            advanceLineBreak();
            value.append(text, lineBreak, pos_ - lineBreak);
            continue;
        }

        // A backslash. Where a string is text, povray decodes the escapes below and rejects any other; where
        // it names a file (#include "dir\file.inc") it decodes none. The lexer cannot tell the two apart, so
        // it decodes the escapes it knows and keeps any other backslash, with the character after it, as is.
        if (pos_ + 1 >= text.size()) throw SceneError(start, "unterminated string");
        const char escaped = text[pos_ + 1];
        if (escaped == '\n' || escaped == '\r') {
            throw SceneError(start, "unterminated string: a backslash may not end a line inside a string");
        }
        if (const char decoded = simpleEscape(escaped)) {
            value += decoded;
            advance(2);
            continue;
        }
        if (escaped == 'u') {
            unsigned codePoint = 0;
            std::size_t digits = 0;
            while (digits < 4) {
                const int digit = hexDigitValue(peek(2 + digits));
                if (digit < 0) break;
                codePoint = codePoint * 16 + static_cast<unsigned>(digit);
                ++digits;
            }
            if (digits == 4) {
                appendUtf8(value, codePoint);
                advance(6);
                continue;
            }
        }
        // Not an escape, as in "C:\users": kept as written.
        value += '\\';
        value += escaped;
        advance(2);
    }
    return makeToken(TokenKind::String, start, std::move(value));
}

std::optional<Token> Lexer::lexDirective(SourceLocation start) {
    advance();  // the '#'
    skipTrivia();
    // povray drops a '#' that no name follows, and one of its own sample scenes (language/image_size.pov)
    // has "look_at <0,2,0>#" at the end of a line.
    if (!isIdentifierStart(peek())) return std::nullopt;
    const std::size_t begin = pos_;
    while (isIdentifierChar(peek())) advance();
    const std::string word = file_->text.substr(begin, pos_ - begin);
    const std::optional<Keyword> keyword = lookupKeyword(word);
    if (!keyword) throw SceneError(start, concat({"unknown directive '#", word, "'"}));
    return makeToken(TokenKind::Directive, start, "#" + word, *keyword);
}

}  // namespace povtrace
