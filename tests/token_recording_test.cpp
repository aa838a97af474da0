// Tests for reading text again: TokenRecording (lexer/token_recording.h), the token stream's levels
// that replay it (parser/token_stream.h), and the one-table symbol scopes (parser/symbols.h).

#include "lexer/token_recording.h"
#include "parser/symbols.h"
#include "parser/token_stream.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace povtrace {
namespace {

// "Keyword sphere @1:1", "Number 2 @1:8": what a token is and where, to compare whole sequences.
std::string summary(const Token& token) {
    std::string out = std::to_string(int(token.kind));
    out += ' ';
    out += token.text;
    out += " @";
    out += std::to_string(token.location.line);
    out += ':';
    out += std::to_string(token.location.column);
    return out;
}

std::vector<std::string> lexedFrom(const SourceManager& sources, SourceLocation start) {
    Lexer lexer(sources, start);
    std::vector<std::string> out;
    for (;;) {
        const Token token = lexer.next();
        out.push_back(summary(token));
        if (token.is(TokenKind::EndOfFile)) return out;
    }
}

TEST(TokenRecording, GivesWhatAFreshLexerGives) {
    SourceManager sources;
    const FileId file = sources.add("t.pov", "#declare A = 1;\n// note\n#while (A < 3) sphere { <0, 1.5, 2>, A }\n"
                                             "#declare A = A + 1; #end \"text\"");
    const SourceLocation start{file, 3, 1};  // the #while
    TokenRecording recording(sources, start);
    std::size_t budget = 1000;
    std::vector<std::string> replayed;
    for (std::size_t i = 0;; ++i) {
        const Token* token = recording.at(i, budget);
        ASSERT_NE(token, nullptr);
        replayed.push_back(summary(*token));
        if (token->is(TokenKind::EndOfFile)) break;
    }
    EXPECT_EQ(replayed, lexedFrom(sources, start));
    EXPECT_EQ(budget, 1000 - replayed.size());
    // A second pass reads what was recorded and uses no budget.
    EXPECT_EQ(summary(*recording.at(0, budget)), "3 #while @3:1");
    EXPECT_EQ(budget, 1000 - replayed.size());
}

TEST(TokenRecording, StopsAtItsBudgetAndHandsOnItsLexer) {
    SourceManager sources;
    const FileId file = sources.add("t.pov", "a b c d e");
    TokenRecording recording(sources, {file, 1, 1});
    std::size_t budget = 2;
    ASSERT_NE(recording.at(0, budget), nullptr);
    ASSERT_NE(recording.at(1, budget), nullptr);
    EXPECT_EQ(recording.at(2, budget), nullptr);
    EXPECT_EQ(recording.size(), 2u);
    EXPECT_EQ(recording.recorded(1)->text, "b");
    EXPECT_EQ(recording.recorded(2), nullptr);
    // The frontier goes on right after the last token recorded.
    Lexer rest = recording.frontier();
    EXPECT_EQ(summary(rest.next()), summary(Token{TokenKind::Identifier, Keyword::None, {file, 1, 5}, "c", 0.0}));
}

TEST(TokenRecording, TokensStayPutAsTheRecordingGrows) {
    SourceManager sources;
    std::string text;
    for (int i = 0; i < 2000; ++i) {
        // Appended piece by piece: GCC 12 warns, wrongly, about `"x" + std::to_string(i)` (-Wrestrict).
        text += 'x';
        text += std::to_string(i);
        text += ' ';
    }
    const FileId file = sources.add("t.pov", text);
    TokenRecording recording(sources, {file, 1, 1});
    std::size_t budget = 10000;
    const Token* first = recording.at(0, budget);
    for (std::size_t i = 1; i < 2000; ++i) recording.at(i, budget);
    EXPECT_EQ(first, recording.recorded(0));
    EXPECT_EQ(first->text, "x0");
    EXPECT_EQ(recording.recorded(1999)->text, "x1999");
}

TEST(TokenRecording, StreamReplaysALoopBodyEachTime) {
    SourceManager sources;
    const FileId file = sources.add("/tmp/t.pov", "a b c");
    TokenStream stream(sources, file, {});
    EXPECT_EQ(stream.take().text, "a");
    const SourceLocation b = stream.peek().location;
    for (int pass = 0; pass < 3; ++pass) {
        EXPECT_EQ(stream.take().text, "b");
        EXPECT_EQ(stream.peek().text, "c");
        EXPECT_EQ(stream.take().text, "c");
        EXPECT_TRUE(stream.take().is(TokenKind::EndOfFile));
        EXPECT_TRUE(stream.peek().is(TokenKind::EndOfFile));  // the end repeats
        stream.seek(b);
    }
    // A token put back comes before the recording's next one.
    stream.unget(Token{TokenKind::Identifier, Keyword::None, b, "z", 0.0});
    EXPECT_EQ(stream.take().text, "z");
    EXPECT_EQ(stream.take().text, "b");
}

TEST(TokenRecording, MacroLevelsShareARecording) {
    SourceManager sources;
    const FileId file = sources.add("/tmp/t.pov", "m n #end tail");
    TokenStream stream(sources, file, {});
    const SourceLocation body{file, 1, 1};
    stream.pushMacro(body);
    EXPECT_EQ(stream.take().text, "m");
    stream.pushMacro(body);  // a call from inside the body
    EXPECT_EQ(stream.take().text, "m");
    EXPECT_EQ(stream.take().text, "n");
    stream.popMacro();
    EXPECT_EQ(stream.take().text, "n");
    EXPECT_EQ(stream.take().text, "#end");
    stream.popMacro();
    EXPECT_EQ(stream.take().text, "m");  // the file's own level, from its start
}

TEST(SymbolScopes, InnerScopesHideAndCloseCleanly) {
    SymbolTable table;
    table.declare("A", Symbol{Value(1.0), nullptr});
    table.openScope();
    const SymbolTable::ScopeId inner = table.currentScope();
    table.local("A", Symbol{Value(2.0), nullptr}, inner);
    EXPECT_EQ(table.lookup("A")->value->number(), 2.0);
    table.declare("A", Symbol{Value(3.0), nullptr});  // the visible one, the local
    EXPECT_EQ(table.lookup("A")->value->number(), 3.0);
    table.declare("B", Symbol{Value(4.0), nullptr});  // none visible: a global
    table.closeScope();
    EXPECT_EQ(table.lookup("A")->value->number(), 1.0);
    EXPECT_EQ(table.lookup("B")->value->number(), 4.0);
    // #local into the global scope while an inner one is open; the inner one's name stays apart.
    table.openScope();
    table.local("C", Symbol{Value(5.0), nullptr}, table.currentScope());
    table.local("C", Symbol{Value(6.0), nullptr}, SymbolTable::ScopeId{1, 1});
    EXPECT_EQ(table.lookup("C")->value->number(), 5.0);
    table.closeScope();
    EXPECT_EQ(table.lookup("C")->value->number(), 6.0);
    // A scope that has closed takes no more #locals, even when another opens at its depth.
    table.openScope();
    table.local("D", Symbol{Value(7.0), nullptr}, inner);
    EXPECT_EQ(table.lookup("D"), nullptr);
    table.closeScope();
}

TEST(SymbolScopes, UndefAndBoundParameters) {
    SymbolTable table;
    table.declare("A", Symbol{Value(1.0), nullptr});
    table.openScope();
    table.bind("P", table.find("A"));  // a by-reference parameter
    table.declare("P", Symbol{Value(8.0), nullptr});
    EXPECT_EQ(table.lookup("A")->value->number(), 8.0);
    table.local("A", Symbol{Value(9.0), nullptr}, table.currentScope());
    EXPECT_TRUE(table.undefine("A"));  // the local one
    EXPECT_EQ(table.lookup("A")->value->number(), 8.0);
    table.local("A", Symbol{Value(10.0), nullptr}, table.currentScope());  // bound here again after the #undef
    table.closeScope();
    EXPECT_EQ(table.lookup("A")->value->number(), 8.0);
    EXPECT_EQ(table.lookup("P"), nullptr);
    EXPECT_TRUE(table.undefine("A"));
    EXPECT_FALSE(table.undefine("A"));
    EXPECT_EQ(table.find("A"), nullptr);
    EXPECT_TRUE(table.visibleNames().empty());
}

}  // namespace
}  // namespace povtrace
