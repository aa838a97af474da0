// Tests for formatDiagnostic: the header line, the source line with its caret, and the include chain.

#include "lexer/diagnostic.h"
#include "lexer/lexer.h"
#include "lexer/source.h"

#include <gtest/gtest.h>

#include <string>

namespace povtrace {
namespace {

Diagnostic error(SourceLocation location, std::string message) {
    return {Severity::Error, location, std::move(message)};
}

TEST(Diagnostic, ErrorWithCaretUnderTheColumn) {
    SourceManager sources;
    const FileId id = sources.add("scene.pov", "camera {}\nsphere { <0,0,0> 1\n");
    EXPECT_EQ(formatDiagnostic(error({id, 2, 10}, "expected ',' but found number 1"), sources),
              "scene.pov:2:10: error: expected ',' but found number 1\n"
              "sphere { <0,0,0> 1\n"
              "         ^\n");
}

TEST(Diagnostic, Warning) {
    SourceManager sources;
    const FileId id = sources.add("scene.pov", "#version 3.5;");
    EXPECT_EQ(formatDiagnostic({Severity::Warning, {id, 1, 10}, "old version"}, sources),
              "scene.pov:1:10: warning: old version\n"
              "#version 3.5;\n"
              "         ^\n");
}

TEST(Diagnostic, CaretInTheFirstColumn) {
    SourceManager sources;
    const FileId id = sources.add("a.pov", "@");
    EXPECT_EQ(formatDiagnostic(error({id, 1, 1}, "unexpected character '@'"), sources),
              "a.pov:1:1: error: unexpected character '@'\n"
              "@\n"
              "^\n");
}

TEST(Diagnostic, TabsAreCopiedSoTheCaretLinesUp) {
    SourceManager sources;
    const FileId id = sources.add("tabs.pov", "union {\n\tsphere {\t@ }\n}\n");
    EXPECT_EQ(formatDiagnostic(error({id, 2, 11}, "unexpected character '@'"), sources),
              "tabs.pov:2:11: error: unexpected character '@'\n"
              "\tsphere {\t@ }\n"
              "\t        \t^\n");
}

TEST(Diagnostic, MultiByteCharactersTakeOneCell) {
    SourceManager sources;
    const FileId id = sources.add("utf8.pov", "\"caf\xC3\xA9\" @");  // columns count bytes: '@' is column 9
    EXPECT_EQ(formatDiagnostic(error({id, 1, 9}, "unexpected character '@'"), sources),
              "utf8.pov:1:9: error: unexpected character '@'\n"
              "\"caf\xC3\xA9\" @\n"
              "       ^\n");
}

TEST(Diagnostic, CaretPastTheEndOfTheLine) {
    SourceManager sources;
    const FileId id = sources.add("eof.pov", "sphere {");
    EXPECT_EQ(formatDiagnostic(error({id, 1, 9}, "expected '}' but found end of file"), sources),
              "eof.pov:1:9: error: expected '}' but found end of file\n"
              "sphere {\n"
              "        ^\n");
}

TEST(Diagnostic, LineBreaksAreNotPrinted) {
    SourceManager sources;
    const FileId id = sources.add("crlf.pov", "a\r\nb c\r\nd\r\n");
    const std::string expected = "crlf.pov:2:3: error: m\n"
                                 "b c\n"
                                 "  ^\n";
    EXPECT_EQ(formatDiagnostic(error({id, 2, 3}, "m"), sources), expected);
}

TEST(Diagnostic, IncludeChainInnermostFirst) {
    SourceManager sources;
    const FileId main = sources.add("main.pov", "#include \"a.inc\"\n");
    const FileId a = sources.add("a.inc", "\n    #include \"b.inc\"\n", {main, 1, 1});
    const FileId b = sources.add("b.inc", "box { 0 1 @ }\n", {a, 2, 5});
    EXPECT_EQ(formatDiagnostic(error({b, 1, 11}, "unexpected character '@'"), sources),
              "b.inc:1:11: error: unexpected character '@'\n"
              "box { 0 1 @ }\n"
              "          ^\n"
              "  included from a.inc:2:5\n"
              "  included from main.pov:1:1\n");
}

TEST(Diagnostic, InvalidLocationHasNoPosition) {
    SourceManager sources;
    sources.add("main.pov", "sphere {}");
    EXPECT_EQ(formatDiagnostic(error({}, "cannot open scene file"), sources),
              "povtrace: error: cannot open scene file\n");
    EXPECT_EQ(formatDiagnostic({Severity::Warning, {}, "no objects"}, sources),
              "povtrace: warning: no objects\n");
    // A file id the manager never issued is no position either.
    EXPECT_EQ(formatDiagnostic(error({7, 1, 1}, "m"), sources), "povtrace: error: m\n");
}

TEST(Diagnostic, UnknownLineOrColumnIsLeftOut) {
    SourceManager sources;
    const FileId id = sources.add("s.pov", "sphere {}\n");
    EXPECT_EQ(formatDiagnostic(error({id, 0, 0}, "m"), sources), "s.pov: error: m\n");
    EXPECT_EQ(formatDiagnostic(error({id, 1, 0}, "m"), sources), "s.pov:1: error: m\nsphere {}\n");
}

TEST(Diagnostic, FromALexerError) {
    SourceManager sources;
    const FileId main = sources.add("main.pov", "#include \"x.inc\"\n");
    const FileId inc = sources.add("x.inc", "#declare S = \"open\n", {main, 1, 1});
    Lexer lexer(sources, inc);
    EXPECT_TRUE(lexer.next().isDirective(Keyword::Declare));
    lexer.next();
    lexer.next();
    try {
        lexer.next();
        FAIL() << "expected an unterminated string";
    } catch (const SceneError& e) {
        const std::string expected = "x.inc:1:14: error: unterminated string\n"
                                     "#declare S = \"open\n"
                                     "             ^\n"
                                     "  included from main.pov:1:1\n";
        EXPECT_EQ(formatDiagnostic(e.diagnostic(), sources), expected);
    }
}

}  // namespace
}  // namespace povtrace
