#include "lexer/token.h"

#include <cstdio>
#include <initializer_list>

namespace povtrace {

namespace {

// Messages are built by appending: GCC 12 warns, wrongly, about `"literal" + std::string(...)` (-Wrestrict).
std::string concat(std::initializer_list<std::string_view> parts) {
    std::string out;
    for (std::string_view part : parts) out += part;
    return out;
}

// Long strings are cut short: a message needs to say which string, not to repeat it.
constexpr std::size_t kMaxQuotedLength = 40;

// The string as a POV-Ray literal would spell it, so that control characters stay visible in a message.
std::string asLiteral(std::string_view value) {
    std::string out = "\"";
    for (std::size_t i = 0; i < value.size(); ++i) {
        if (i == kMaxQuotedLength) {
            out += "...";
            break;
        }
        const unsigned char c = static_cast<unsigned char>(value[i]);
        switch (c) {
        case '"': out += "\\\""; break;
        case '\\': out += "\\\\"; break;
        case '\n': out += "\\n"; break;
        case '\r': out += "\\r"; break;
        case '\t': out += "\\t"; break;
        default:
            if (c < 0x20 || c == 0x7f) {
                char escape[8];
                std::snprintf(escape, sizeof escape, "\\u%04x", c);
                out += escape;
            } else {
                out += static_cast<char>(c);
            }
        }
    }
    out += '"';
    return out;
}

}  // namespace

std::string describe(const Token& token) {
    switch (token.kind) {
    case TokenKind::EndOfFile: return "end of file";
    case TokenKind::Identifier: return concat({"identifier '", token.text, "'"});
    case TokenKind::Keyword: return concat({"keyword '", keywordName(token.keyword), "'"});
    case TokenKind::Directive: return concat({"directive '#", keywordName(token.keyword), "'"});
    case TokenKind::Number: return concat({"number ", token.text});
    case TokenKind::String: return concat({"string ", asLiteral(token.text)});
    default: return concat({"'", spelling(token.kind), "'"});
    }
}

std::string_view spelling(TokenKind kind) {
    switch (kind) {
    case TokenKind::EndOfFile: return "end of file";
    case TokenKind::Identifier: return "identifier";
    case TokenKind::Keyword: return "keyword";
    case TokenKind::Directive: return "directive";
    case TokenKind::Number: return "number";
    case TokenKind::String: return "string";
    case TokenKind::LeftBrace: return "{";
    case TokenKind::RightBrace: return "}";
    case TokenKind::LeftParen: return "(";
    case TokenKind::RightParen: return ")";
    case TokenKind::LeftBracket: return "[";
    case TokenKind::RightBracket: return "]";
    case TokenKind::LeftAngle: return "<";
    case TokenKind::RightAngle: return ">";
    case TokenKind::LessEqual: return "<=";
    case TokenKind::GreaterEqual: return ">=";
    case TokenKind::Equal: return "=";
    case TokenKind::NotEqual: return "!=";
    case TokenKind::Plus: return "+";
    case TokenKind::Minus: return "-";
    case TokenKind::Star: return "*";
    case TokenKind::Slash: return "/";
    case TokenKind::Comma: return ",";
    case TokenKind::Semicolon: return ";";
    case TokenKind::Colon: return ":";
    case TokenKind::Dot: return ".";
    case TokenKind::Question: return "?";
    case TokenKind::Bang: return "!";
    case TokenKind::Ampersand: return "&";
    case TokenKind::Bar: return "|";
    }
    return "";
}

}  // namespace povtrace
