// Tests for the lexer module: keywords, source files, tokens and the lexer itself.

#include "lexer/diagnostic.h"
#include "lexer/keyword.h"
#include "lexer/lexer.h"
#include "lexer/source.h"
#include "lexer/token.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

namespace povtrace {
namespace {

// Every token of `text`, up to and including the first EndOfFile.
std::vector<Token> lexAll(std::string text) {
    SourceManager sources;
    const FileId id = sources.add("test.pov", std::move(text));
    Lexer lexer(sources, id);
    std::vector<Token> tokens;
    do {
        tokens.push_back(lexer.next());
    } while (!tokens.back().is(TokenKind::EndOfFile));
    return tokens;
}

// The one token of `text`: fails when there are more.
Token lexOne(std::string text) {
    std::vector<Token> tokens = lexAll(text);
    EXPECT_EQ(tokens.size(), 2u) << "in: " << text;
    return tokens.front();
}

// The error lexing `text` throws; fails when there is none.
SceneError lexError(std::string text) {
    try {
        lexAll(text);
    } catch (const SceneError& error) {
        return error;
    }
    ADD_FAILURE() << "no error lexing: " << text;
    return SceneError({}, "");
}

std::vector<TokenKind> kinds(const std::vector<Token>& tokens) {
    std::vector<TokenKind> out;
    for (const Token& token : tokens) out.push_back(token.kind);
    return out;
}

void expectAt(const SourceLocation& location, std::uint32_t line, std::uint32_t column) {
    EXPECT_TRUE(location.valid());
    EXPECT_EQ(location.line, line);
    EXPECT_EQ(location.column, column);
}

// ---- keyword table ----

std::vector<std::string_view> allSpellings() {
    return {
#define POVTRACE_KEYWORD(enumerator, spelling) spelling,
#include "lexer/keywords.def"
#undef POVTRACE_KEYWORD
    };
}

TEST(KeywordTable, IsSortedAndFreeOfDuplicates) {
    const std::vector<std::string_view> spellings = allSpellings();
    EXPECT_TRUE(std::is_sorted(spellings.begin(), spellings.end()));
    EXPECT_EQ(std::adjacent_find(spellings.begin(), spellings.end()), spellings.end());
    EXPECT_EQ(spellings.size() + 1, static_cast<std::size_t>(Keyword::Count));
    EXPECT_GE(spellings.size(), 500u);
}

TEST(KeywordTable, EveryKeywordRoundTrips) {
    const std::vector<std::string_view> spellings = allSpellings();
    for (std::size_t i = 0; i < spellings.size(); ++i) {
        const auto keyword = static_cast<Keyword>(i + 1);
        EXPECT_EQ(keywordName(keyword), spellings[i]);
        const std::optional<Keyword> found = lookupKeyword(spellings[i]);
        ASSERT_TRUE(found.has_value()) << spellings[i];
        EXPECT_EQ(*found, keyword) << spellings[i];
    }
}

TEST(KeywordTable, SpellingsAreLowerCaseWords) {
    for (std::string_view spelling : allSpellings()) {
        EXPECT_FALSE(spelling.empty());
        EXPECT_TRUE(spelling.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_") == spelling.npos)
            << spelling;
    }
}

TEST(KeywordTable, EveryEnumeratorIsItsSpellingInPascalCase) {
    struct Entry {
        std::string_view enumerator;
        std::string_view spelling;
    };
    const Entry entries[] = {
#define POVTRACE_KEYWORD(enumerator, spelling) {#enumerator, spelling},
#include "lexer/keywords.def"
#undef POVTRACE_KEYWORD
    };
    for (const Entry& entry : entries) {
        std::string expected;
        bool startOfPart = true;
        for (char c : entry.spelling) {
            if (c == '_') {
                startOfPart = true;
                continue;
            }
            if (startOfPart && c >= 'a' && c <= 'z') c = static_cast<char>(c - 'a' + 'A');
            expected += c;
            startOfPart = false;
        }
        if (expected == "Count") expected = "Count_";  // Keyword::Count is the number of enumerators
        EXPECT_EQ(entry.enumerator, expected);
    }
}

TEST(KeywordTable, EnumeratorsMatchSpellings) {
    EXPECT_EQ(keywordName(Keyword::Sphere), "sphere");
    EXPECT_EQ(keywordName(Keyword::LightSource), "light_source");
    EXPECT_EQ(keywordName(Keyword::GlobalSettings), "global_settings");
    EXPECT_EQ(keywordName(Keyword::Rgbft), "rgbft");
    EXPECT_EQ(keywordName(Keyword::Srgb), "srgb");
    EXPECT_EQ(keywordName(Keyword::HfGray16), "hf_gray_16");
    EXPECT_EQ(keywordName(Keyword::Atan2), "atan2");
    EXPECT_EQ(keywordName(Keyword::Mesh2), "mesh2");
    EXPECT_EQ(keywordName(Keyword::Count_), "count");
    EXPECT_EQ(keywordName(Keyword::X), "x");
    EXPECT_EQ(keywordName(Keyword::None), "");
    EXPECT_EQ(keywordName(Keyword::Count), "");
}

TEST(KeywordTable, HasTheWordsOfEveryPartOfTheLanguage) {
    const std::string words =
        // directives
        "declare local macro if ifdef ifndef elseif else end while for switch case range break debug warning "
        "error fopen fclose read write append undef version default render statistics include "
        // constants and built-in values
        "pi tau true false yes no on off clock clock_delta clock_on image_width image_height frame_number "
        "initial_frame final_frame initial_clock final_clock input_file_name now "
        // functions
        "sin cos tan atan2 sqrt pow vlength vnormalize vcross vdot vrotate concat str strlen substr chr asc "
        "val "
        "defined file_exists dimension_size "
        // shapes, modifiers, patterns, colours
        "sphere box cylinder cone plane torus mesh2 isosurface sphere_sweep ovus pigment finish normal "
        "texture "
        "interior media photons radiosity translate rotate scale matrix transform checker agate granite wood "
        "rgb rgbt srgb srgbft color colour color_map colour_map x y z t u v "
        // reserved by povray 3.7.0 though missing from the manual's list
        "anisotropy bmp exr hdr mesh_camera steps xyz";
    std::size_t checked = 0;
    for (std::size_t begin = 0; begin < words.size();) {
        const std::size_t end = std::min(words.find(' ', begin), words.size());
        const std::string word = words.substr(begin, end - begin);
        EXPECT_TRUE(lookupKeyword(word).has_value()) << word;
        ++checked;
        begin = end + 1;
    }
    EXPECT_EQ(checked, 118u);
}

TEST(KeywordTable, LookupIsExact) {
    EXPECT_FALSE(lookupKeyword("").has_value());
    EXPECT_FALSE(lookupKeyword("Sphere").has_value());
    EXPECT_FALSE(lookupKeyword("SPHERE").has_value());
    EXPECT_FALSE(lookupKeyword("spher").has_value());
    EXPECT_FALSE(lookupKeyword("spheres").has_value());
    EXPECT_FALSE(lookupKeyword("sphere ").has_value());
    EXPECT_FALSE(lookupKeyword("aaa").has_value());    // before the first keyword
    EXPECT_FALSE(lookupKeyword("zzz").has_value());    // after the last
    EXPECT_FALSE(lookupKeyword("atand").has_value());  // math.inc declares it
    EXPECT_FALSE(lookupKeyword("sRGB").has_value());
}

// ---- source files ----

TEST(SourceFile, LineStartsAndLinesForEveryLineEnding) {
    SourceManager sources;
    const SourceFile& file = sources.file(sources.add("mixed.pov", "one\ntwo\r\nthree\rfour"));
    EXPECT_EQ(file.lineStarts, (std::vector<std::uint32_t>{0, 4, 9, 15}));
    EXPECT_EQ(file.line(1), "one");
    EXPECT_EQ(file.line(2), "two");
    EXPECT_EQ(file.line(3), "three");
    EXPECT_EQ(file.line(4), "four");
    EXPECT_EQ(file.line(0), "");
    EXPECT_EQ(file.line(5), "");
}

TEST(SourceFile, TrailingLineBreakStartsAnEmptyLine) {
    SourceManager sources;
    const SourceFile& file = sources.file(sources.add("t.pov", "a\r\n\r\nb\r\n"));
    EXPECT_EQ(file.lineStarts, (std::vector<std::uint32_t>{0, 3, 5, 8}));
    EXPECT_EQ(file.line(1), "a");
    EXPECT_EQ(file.line(2), "");
    EXPECT_EQ(file.line(3), "b");
    EXPECT_EQ(file.line(4), "");
}

TEST(SourceFile, EmptyText) {
    SourceManager sources;
    const SourceFile& file = sources.file(sources.add("empty.pov", ""));
    EXPECT_EQ(file.lineStarts, (std::vector<std::uint32_t>{0}));
    EXPECT_EQ(file.line(1), "");
}

TEST(SourceManager, AddKeepsNameTextAndIncluder) {
    SourceManager sources;
    const FileId main = sources.add("main.pov", "#include \"a.inc\"\n");
    const FileId inc = sources.add("a.inc", "sphere", SourceLocation{main, 1, 1});
    EXPECT_NE(main, inc);
    EXPECT_EQ(sources.fileCount(), 2u);
    EXPECT_EQ(sources.file(inc).name, "a.inc");
    EXPECT_EQ(sources.file(inc).text, "sphere");
    EXPECT_EQ(sources.file(inc).includedFrom.file, main);
    EXPECT_FALSE(sources.file(main).includedFrom.valid());
}

class SourceManagerLoad : public ::testing::Test {
protected:
    void SetUp() override {
        directory_ =
            std::filesystem::temp_directory_path() /
            ("povtrace_lexer_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
             "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
        std::filesystem::create_directories(directory_);
    }
    void TearDown() override { std::filesystem::remove_all(directory_); }

    std::filesystem::path write(const std::string& name, const std::string& bytes) {
        const std::filesystem::path path = directory_ / name;
        std::ofstream(path, std::ios::binary) << bytes;
        return path;
    }

    std::filesystem::path directory_;
};

TEST_F(SourceManagerLoad, ReadsTheBytesUnchanged) {
    const std::filesystem::path path = write("scene.pov", "sphere {\r\n  0, 1\r\n}\r\n");
    SourceManager sources;
    const std::optional<FileId> id = sources.load(path, SourceLocation{});
    ASSERT_TRUE(id.has_value());
    const SourceFile& file = sources.file(*id);
    EXPECT_EQ(file.name, path.string());
    EXPECT_EQ(file.text, "sphere {\r\n  0, 1\r\n}\r\n");
    EXPECT_EQ(file.line(2), "  0, 1");
    EXPECT_EQ(file.lineStarts.size(), 4u);
}

TEST_F(SourceManagerLoad, DropsAByteOrderMark) {
    const std::filesystem::path path = write("bom.pov", "\xEF\xBB\xBFsphere");
    SourceManager sources;
    const std::optional<FileId> id = sources.load(path);
    ASSERT_TRUE(id.has_value());
    EXPECT_EQ(sources.file(*id).text, "sphere");
}

TEST_F(SourceManagerLoad, RemembersTheIncluder) {
    SourceManager sources;
    const FileId main = sources.add("main.pov", "#include \"x.inc\"");
    const std::optional<FileId> id = sources.load(write("x.inc", "box"), SourceLocation{main, 1, 1});
    ASSERT_TRUE(id.has_value());
    EXPECT_EQ(sources.file(*id).includedFrom.file, main);
    EXPECT_EQ(sources.file(*id).includedFrom.line, 1u);
}

TEST_F(SourceManagerLoad, MissingFileIsNullopt) {
    SourceManager sources;
    EXPECT_FALSE(sources.load(directory_ / "no_such_file.pov").has_value());
    EXPECT_FALSE(sources.load(directory_).has_value());  // a directory is not a scene
    EXPECT_EQ(sources.fileCount(), 0u);
}

// ---- tokens: describe and spelling ----

// A token made by hand, for describe().
Token makeToken(TokenKind kind, std::string text, Keyword keyword = Keyword::None) {
    Token token;
    token.kind = kind;
    token.text = std::move(text);
    token.keyword = keyword;
    return token;
}

TEST(Token, DescribeNamesEachKindOfToken) {
    EXPECT_EQ(describe(makeToken(TokenKind::LeftBrace, "{")), "'{'");
    EXPECT_EQ(describe(makeToken(TokenKind::LessEqual, "<=")), "'<='");
    EXPECT_EQ(describe(makeToken(TokenKind::Identifier, "Foo")), "identifier 'Foo'");
    EXPECT_EQ(describe(makeToken(TokenKind::Keyword, "sphere", Keyword::Sphere)), "keyword 'sphere'");
    EXPECT_EQ(describe(makeToken(TokenKind::Directive, "#declare", Keyword::Declare)),
              "directive '#declare'");
    EXPECT_EQ(describe(makeToken(TokenKind::Number, "1.5")), "number 1.5");
    EXPECT_EQ(describe(makeToken(TokenKind::String, "abc")), "string \"abc\"");
    EXPECT_EQ(describe(makeToken(TokenKind::EndOfFile, "")), "end of file");
}

TEST(Token, DescribeShowsAStringAsALiteral) {
    EXPECT_EQ(describe(makeToken(TokenKind::String, "a\"b\\c\nd\te\x01")), R"(string "a\"b\\c\nd\te\u0001")");
    EXPECT_EQ(describe(makeToken(TokenKind::String, "")), "string \"\"");
    const std::string longText(100, 'x');
    EXPECT_EQ(describe(makeToken(TokenKind::String, longText)), "string \"" + std::string(40, 'x') + "...\"");
}

TEST(Token, DescribeOfLexedTokens) {
    const std::vector<Token> tokens = lexAll("# declare Foo = <1.50, \"a\">;");
    std::vector<std::string> described;
    for (const Token& token : tokens) described.push_back(describe(token));
    EXPECT_EQ(described,
              (std::vector<std::string>{"directive '#declare'", "identifier 'Foo'", "'='", "'<'",
                                        "number 1.50", "','", "string \"a\"", "'>'", "';'", "end of file"}));
}

TEST(Token, SpellingOfNonPunctuationKinds) {
    EXPECT_EQ(spelling(TokenKind::EndOfFile), "end of file");
    EXPECT_EQ(spelling(TokenKind::Identifier), "identifier");
    EXPECT_EQ(spelling(TokenKind::Keyword), "keyword");
    EXPECT_EQ(spelling(TokenKind::Directive), "directive");
    EXPECT_EQ(spelling(TokenKind::Number), "number");
    EXPECT_EQ(spelling(TokenKind::String), "string");
}

TEST(Token, IsHelpers) {
    const Token sphere = lexOne("sphere");
    EXPECT_TRUE(sphere.is(TokenKind::Keyword));
    EXPECT_TRUE(sphere.is(Keyword::Sphere));
    EXPECT_FALSE(sphere.isDirective(Keyword::Sphere));
    const Token declare = lexOne("#declare");
    EXPECT_TRUE(declare.isDirective(Keyword::Declare));
    EXPECT_FALSE(declare.is(Keyword::Declare));
}

// ---- punctuation ----

struct PunctuationCase {
    const char* text;
    TokenKind kind;
};

TEST(Lexer, EveryPunctuationKind) {
    const PunctuationCase cases[] = {
        {"{", TokenKind::LeftBrace},     {"}", TokenKind::RightBrace},  {"(", TokenKind::LeftParen},
        {")", TokenKind::RightParen},    {"[", TokenKind::LeftBracket}, {"]", TokenKind::RightBracket},
        {"<", TokenKind::LeftAngle},     {">", TokenKind::RightAngle},  {"<=", TokenKind::LessEqual},
        {">=", TokenKind::GreaterEqual}, {"=", TokenKind::Equal},       {"!=", TokenKind::NotEqual},
        {"+", TokenKind::Plus},          {"-", TokenKind::Minus},       {"*", TokenKind::Star},
        {"/", TokenKind::Slash},         {",", TokenKind::Comma},       {";", TokenKind::Semicolon},
        {":", TokenKind::Colon},         {".", TokenKind::Dot},         {"?", TokenKind::Question},
        {"!", TokenKind::Bang},          {"&", TokenKind::Ampersand},   {"|", TokenKind::Bar},
    };
    for (const PunctuationCase& c : cases) {
        SCOPED_TRACE(c.text);
        const Token token = lexOne(c.text);
        EXPECT_EQ(token.kind, c.kind);
        EXPECT_EQ(token.text, c.text);
        EXPECT_EQ(spelling(c.kind), c.text);
        EXPECT_EQ(token.keyword, Keyword::None);
        expectAt(token.location, 1, 1);
    }
}

TEST(Lexer, OperatorsNextToEachOther) {
    EXPECT_EQ(kinds(lexAll("<=>")),
              (std::vector{TokenKind::LessEqual, TokenKind::RightAngle, TokenKind::EndOfFile}));
    EXPECT_EQ(kinds(lexAll("!==")),
              (std::vector{TokenKind::NotEqual, TokenKind::Equal, TokenKind::EndOfFile}));
    EXPECT_EQ(kinds(lexAll("< =")),
              (std::vector{TokenKind::LeftAngle, TokenKind::Equal, TokenKind::EndOfFile}));
    EXPECT_EQ(kinds(lexAll("=<")),
              (std::vector{TokenKind::Equal, TokenKind::LeftAngle, TokenKind::EndOfFile}));
    EXPECT_EQ(kinds(lexAll("a/ /b")), (std::vector{TokenKind::Identifier, TokenKind::Slash, TokenKind::Slash,
                                                   TokenKind::Identifier, TokenKind::EndOfFile}));
    EXPECT_EQ(kinds(lexAll("-1")), (std::vector{TokenKind::Minus, TokenKind::Number, TokenKind::EndOfFile}));
    EXPECT_EQ(kinds(lexAll("!!")), (std::vector{TokenKind::Bang, TokenKind::Bang, TokenKind::EndOfFile}));
    EXPECT_EQ(kinds(lexAll("><")),
              (std::vector{TokenKind::RightAngle, TokenKind::LeftAngle, TokenKind::EndOfFile}));
}

TEST(Lexer, Vector) {
    const std::vector<Token> tokens = lexAll("<1, -2.5, .3>");
    EXPECT_EQ(kinds(tokens), (std::vector{TokenKind::LeftAngle, TokenKind::Number, TokenKind::Comma,
                                          TokenKind::Minus, TokenKind::Number, TokenKind::Comma,
                                          TokenKind::Number, TokenKind::RightAngle, TokenKind::EndOfFile}));
    EXPECT_EQ(tokens[1].number, 1.0);
    EXPECT_EQ(tokens[4].number, 2.5);
    EXPECT_EQ(tokens[6].number, 0.3);
}

// ---- numbers ----

struct NumberCase {
    const char* text;
    double value;
};

TEST(Lexer, NumbersInEveryForm) {
    const NumberCase cases[] = {
        {"1", 1.0},          {"0", 0.0},         {"42", 42.0},
        {"007", 7.0},        {"1.5", 1.5},       {".5", 0.5},
        {"5.", 5.0},         {"0.25", 0.25},     {"1e-3", 1e-3},
        {"1.5E+10", 1.5e10}, {"2e3", 2e3},       {"2E3", 2e3},
        {"1.e2", 100.0},     {".5e1", 5.0},      {"3e+0", 3.0},
        {"1e-400", 0.0},     {"1e-310", 1e-310}, {"123456789012", 123456789012.0},
    };
    for (const NumberCase& c : cases) {
        SCOPED_TRACE(c.text);
        const Token token = lexOne(c.text);
        EXPECT_EQ(token.kind, TokenKind::Number);
        EXPECT_EQ(token.text, c.text);
        EXPECT_DOUBLE_EQ(token.number, c.value);
    }
}

TEST(Lexer, NumberValueIsExactlyRounded) {
    EXPECT_EQ(lexOne("0.1").number, 0.1);
    EXPECT_EQ(lexOne("3.141592653589793").number, 3.141592653589793);
    EXPECT_EQ(lexOne("1.7976931348623157e308").number, std::numeric_limits<double>::max());
}

TEST(Lexer, NumberFollowedByOtherTokens) {
    // "5." is a number even before a letter, as in povray: "5.x" is 5. then x.
    std::vector<Token> tokens = lexAll("5.x");
    ASSERT_EQ(tokens.size(), 3u);
    EXPECT_EQ(tokens[0].text, "5.");
    EXPECT_TRUE(tokens[1].is(Keyword::X));
    expectAt(tokens[1].location, 1, 3);

    tokens = lexAll("2x");
    EXPECT_EQ(kinds(tokens), (std::vector{TokenKind::Number, TokenKind::Keyword, TokenKind::EndOfFile}));

    tokens = lexAll("V.x");
    EXPECT_EQ(kinds(tokens),
              (std::vector{TokenKind::Identifier, TokenKind::Dot, TokenKind::Keyword, TokenKind::EndOfFile}));

    tokens = lexAll(".e5");  // a '.' not followed by a digit is a Dot
    EXPECT_EQ(kinds(tokens), (std::vector{TokenKind::Dot, TokenKind::Identifier, TokenKind::EndOfFile}));
    EXPECT_EQ(tokens[1].text, "e5");

    tokens = lexAll("<1,2,3>.y");
    EXPECT_EQ(tokens[6].kind, TokenKind::RightAngle);
    EXPECT_EQ(tokens[7].kind, TokenKind::Dot);

    tokens = lexAll("1+2");
    EXPECT_EQ(kinds(tokens),
              (std::vector{TokenKind::Number, TokenKind::Plus, TokenKind::Number, TokenKind::EndOfFile}));

    tokens = lexAll("1e5+2");
    EXPECT_EQ(tokens[0].text, "1e5");
    EXPECT_EQ(tokens[1].kind, TokenKind::Plus);

    tokens = lexAll("A[1].x");
    EXPECT_EQ(kinds(tokens), (std::vector{TokenKind::Identifier, TokenKind::LeftBracket, TokenKind::Number,
                                          TokenKind::RightBracket, TokenKind::Dot, TokenKind::Keyword,
                                          TokenKind::EndOfFile}));
}

// ---- identifiers and keywords ----

TEST(Lexer, Identifiers) {
    for (const char* text : {"Foo", "_a1", "foo_bar9", "A", "_", "x1", "Sphere", "SPHERE", "sphere_",
                             "spheres", "Pigment", "declare2", "atand"}) {
        SCOPED_TRACE(text);
        const Token token = lexOne(text);
        EXPECT_EQ(token.kind, TokenKind::Identifier);
        EXPECT_EQ(token.text, text);
        EXPECT_EQ(token.keyword, Keyword::None);
    }
}

TEST(Lexer, LongIdentifiersAreAccepted) {
    const std::string name(300, 'A');
    EXPECT_EQ(lexOne(name).text, name);
}

TEST(Lexer, KeywordsAreCaseSensitive) {
    Token token = lexOne("sphere");
    EXPECT_EQ(token.kind, TokenKind::Keyword);
    EXPECT_EQ(token.keyword, Keyword::Sphere);
    EXPECT_EQ(token.text, "sphere");

    token = lexOne("light_source");
    EXPECT_TRUE(token.is(Keyword::LightSource));
    EXPECT_TRUE(lexOne("count").is(Keyword::Count_));
    EXPECT_TRUE(lexOne("x").is(Keyword::X));
    EXPECT_TRUE(lexOne("srgb").is(Keyword::Srgb));
    EXPECT_TRUE(lexOne("pi").is(Keyword::Pi));
    EXPECT_TRUE(lexOne("declare").is(Keyword::Declare));  // a directive's word without '#' is a keyword

    EXPECT_EQ(lexOne("Sphere").kind, TokenKind::Identifier);
    EXPECT_EQ(lexOne("X").kind, TokenKind::Identifier);
    EXPECT_EQ(lexOne("sRGB").kind, TokenKind::Identifier);
}

TEST(Lexer, EveryKeywordLexesAsItself) {
    for (std::string_view spelling : allSpellings()) {
        const Token token = lexOne(std::string(spelling));
        EXPECT_EQ(token.kind, TokenKind::Keyword) << spelling;
        EXPECT_EQ(keywordName(token.keyword), spelling);
    }
}

TEST(Lexer, WordsEndAtTheFirstOtherCharacter) {
    const std::vector<Token> tokens = lexAll("sphere{Foo}box");
    ASSERT_EQ(tokens.size(), 6u);
    EXPECT_TRUE(tokens[0].is(Keyword::Sphere));
    EXPECT_EQ(tokens[2].text, "Foo");
    EXPECT_TRUE(tokens[4].is(Keyword::Box));
    expectAt(tokens[4].location, 1, 12);
}

// ---- strings ----

TEST(Lexer, PlainStrings) {
    Token token = lexOne("\"abc\"");
    EXPECT_EQ(token.kind, TokenKind::String);
    EXPECT_EQ(token.text, "abc");
    EXPECT_EQ(lexOne("\"\"").text, "");
    EXPECT_EQ(lexOne("\"sphere { } // /* not a comment\"").text, "sphere { } // /* not a comment");
    EXPECT_EQ(lexOne("\"caf\xC3\xA9\"").text, "caf\xC3\xA9");  // bytes outside ASCII are kept
    EXPECT_EQ(lexOne("\"it's\"").text, "it's");
    const std::string longText(1000, 's');
    EXPECT_EQ(lexOne("\"" + longText + "\"").text, longText);
}

struct EscapeCase {
    const char* literal;
    const char* value;
};

TEST(Lexer, StringEscapes) {
    const EscapeCase cases[] = {
        {R"("\a")", "\a"},           {R"("\b")", "\b"},
        {R"("\f")", "\f"},           {R"("\n")", "\n"},
        {R"("\r")", "\r"},           {R"("\t")", "\t"},
        {R"("\v")", "\v"},           {R"("\\")", "\\"},
        {R"("\"")", "\""},           {R"("\'")", "'"},
        {R"("\u0041")", "A"},        {R"("\u00e9")", "\xC3\xA9"},
        {R"("\u00E9")", "\xC3\xA9"}, {R"("\u20AC")", "\xE2\x82\xAC"},
        {R"("a\tb\nc")", "a\tb\nc"}, {R"("say \"hi\"")", "say \"hi\""},
        {R"("\\\\")", "\\\\"},       {R"("ends in \\")", "ends in \\"},
    };
    for (const EscapeCase& c : cases) {
        SCOPED_TRACE(c.literal);
        EXPECT_EQ(lexOne(c.literal).text, c.value);
    }
}

TEST(Lexer, UnknownEscapesAreKeptAsWritten) {
    // povray keeps every backslash in a file name, so "C:\dir\x.inc" must survive the lexer.
    EXPECT_EQ(lexOne(R"("\q")").text, R"(\q)");
    EXPECT_EQ(lexOne(R"("\0")").text, R"(\0)");
    EXPECT_EQ(lexOne(R"("C:\users\me\scene.inc")").text, R"(C:\users\me\scene.inc)");
    EXPECT_EQ(lexOne(R"("\u12")").text, R"(\u12)");
    EXPECT_EQ(lexOne(R"("\u12345")").text, std::string("\xE1\x88\xB4") + "5");  // four digits at most
    EXPECT_EQ(lexOne(R"("\uzzzz")").text, R"(\uzzzz)");
}

TEST(Lexer, StringsMaySpanLines) {
    const std::vector<Token> tokens = lexAll("\"one\ntwo\r\nthree\" x");
    ASSERT_EQ(tokens.size(), 3u);
    EXPECT_EQ(tokens[0].text, "one\ntwo\r\nthree");
    expectAt(tokens[0].location, 1, 1);
    expectAt(tokens[1].location, 3, 8);
}

TEST(Lexer, StringLocationIsTheOpeningQuote) {
    const std::vector<Token> tokens = lexAll("text { ttf \"crystal.ttf\" \"Hi\" }");
    ASSERT_EQ(tokens.size(), 7u);
    expectAt(tokens[3].location, 1, 12);
    expectAt(tokens[4].location, 1, 26);
    expectAt(tokens[5].location, 1, 31);
}

// ---- directives ----

TEST(Lexer, Directives) {
    for (const char* word : {"declare", "local", "macro",   "if",      "ifdef",  "ifndef",     "elseif",
                             "else",    "end",   "while",   "for",     "switch", "case",       "range",
                             "break",   "debug", "warning", "error",   "fopen",  "fclose",     "read",
                             "write",   "undef", "version", "default", "render", "statistics", "include"}) {
        SCOPED_TRACE(word);
        const Token token = lexOne(std::string("#") + word);
        EXPECT_EQ(token.kind, TokenKind::Directive);
        EXPECT_EQ(keywordName(token.keyword), word);
        EXPECT_EQ(token.text, std::string("#") + word);
        expectAt(token.location, 1, 1);
    }
}

TEST(Lexer, DirectiveWithSpaceAfterTheHash) {
    for (const char* text : {"# declare", "#\tdeclare", "#  \t declare", "#\n\ndeclare", "#/* note */declare",
                             "# // note\n declare"}) {
        SCOPED_TRACE(text);
        const Token token = lexOne(text);
        EXPECT_TRUE(token.isDirective(Keyword::Declare));
        EXPECT_EQ(token.text, "#declare");
        expectAt(token.location, 1, 1);
    }
}

TEST(Lexer, DirectiveInContext) {
    const std::vector<Token> tokens = lexAll("  #declare R=1;\n#if(R)#end");
    ASSERT_EQ(tokens.size(), 11u);
    EXPECT_TRUE(tokens[0].isDirective(Keyword::Declare));
    expectAt(tokens[0].location, 1, 3);
    EXPECT_TRUE(tokens[5].isDirective(Keyword::If));
    expectAt(tokens[5].location, 2, 1);
    EXPECT_TRUE(tokens[9].isDirective(Keyword::End));
    expectAt(tokens[9].location, 2, 7);
}

TEST(Lexer, HashBeforeAnyReservedWordIsADirective) {
    // Which words may follow '#' is the parser's business; the lexer knows only reserved words.
    const Token token = lexOne("#sphere");
    EXPECT_TRUE(token.isDirective(Keyword::Sphere));
    EXPECT_EQ(token.text, "#sphere");
}

TEST(Lexer, HashBeforeNoNameIsDropped) {
    // As in povray, whose sample scene language/image_size.pov ends a line with "look_at <0,2,0>#".
    EXPECT_EQ(kinds(lexAll("look_at <0,2,0>#\n}")),
              (std::vector{TokenKind::Keyword, TokenKind::LeftAngle, TokenKind::Number, TokenKind::Comma,
                           TokenKind::Number, TokenKind::Comma, TokenKind::Number, TokenKind::RightAngle,
                           TokenKind::RightBrace, TokenKind::EndOfFile}));
    EXPECT_EQ(kinds(lexAll("#")), (std::vector{TokenKind::EndOfFile}));
    EXPECT_EQ(kinds(lexAll("#  \n")), (std::vector{TokenKind::EndOfFile}));
    EXPECT_EQ(lexOne("# 5").number, 5.0);
    EXPECT_EQ(lexOne("#\"include\"").text, "include");

    const Token token = lexOne("# #declare");
    EXPECT_TRUE(token.isDirective(Keyword::Declare));
    expectAt(token.location, 1, 3);
    EXPECT_TRUE(lexOne(std::string(100000, '#') + "declare").isDirective(Keyword::Declare));
}

// ---- comments and white space ----

TEST(Lexer, LineComments) {
    std::vector<Token> tokens = lexAll("a // comment } \" /*\nb");
    ASSERT_EQ(tokens.size(), 3u);
    EXPECT_EQ(tokens[1].text, "b");
    expectAt(tokens[1].location, 2, 1);

    tokens = lexAll("a // comment at the end");
    EXPECT_EQ(kinds(tokens), (std::vector{TokenKind::Identifier, TokenKind::EndOfFile}));

    tokens = lexAll("//\r\nb");
    expectAt(tokens[0].location, 2, 1);

    tokens = lexAll("// comment ended by a lone CR\rb");
    expectAt(tokens[0].location, 2, 1);
}

TEST(Lexer, BlockComments) {
    std::vector<Token> tokens = lexAll("a /* comment */ b");
    ASSERT_EQ(tokens.size(), 3u);
    expectAt(tokens[1].location, 1, 17);

    EXPECT_EQ(lexOne("/**/b").text, "b");
    EXPECT_EQ(lexOne("/***/b").text, "b");
    EXPECT_EQ(lexOne("/* // */b").text, "b");
    EXPECT_EQ(lexOne("/* \" */b").text, "b");  // quotes mean nothing in a comment
    EXPECT_EQ(lexOne("/*/ */b").text, "b");    // "/*/" opens one comment, not two
    EXPECT_EQ(kinds(lexAll("/* a */*")), (std::vector{TokenKind::Star, TokenKind::EndOfFile}));
    EXPECT_EQ(kinds(lexAll("a/**/b")),
              (std::vector{TokenKind::Identifier, TokenKind::Identifier, TokenKind::EndOfFile}));
}

TEST(Lexer, BlockCommentsNest) {
    // Checked with povray 3.7: the text after the inner "*/" is still comment.
    EXPECT_EQ(lexOne("/* a /* b */ c */ d").text, "d");
    EXPECT_EQ(lexOne("/* 1 /* 2 /* 3 */ 2 */ 1 */ d").text, "d");
    EXPECT_EQ(lexOne("/*/**/*/d").text, "d");
    EXPECT_EQ(lexOne("/* /* */ // */\nd").text, "d");
}

TEST(Lexer, LocationsAfterMultiLineComment) {
    const std::vector<Token> tokens = lexAll("a /* one\ntwo\n  three */ b\n\tc");
    ASSERT_EQ(tokens.size(), 4u);
    expectAt(tokens[0].location, 1, 1);
    expectAt(tokens[1].location, 3, 12);
    expectAt(tokens[2].location, 4, 2);  // a tab is one column: columns count bytes
}

TEST(Lexer, LocationsWithEveryLineEnding) {
    const std::vector<Token> tokens = lexAll("a\r\n  b\rc\n\r\nd /*\r\n*/ e");
    ASSERT_EQ(tokens.size(), 6u);
    expectAt(tokens[0].location, 1, 1);
    expectAt(tokens[1].location, 2, 3);
    expectAt(tokens[2].location, 3, 1);
    expectAt(tokens[3].location, 5, 1);
    expectAt(tokens[4].location, 6, 4);
    for (const Token& token : tokens) EXPECT_EQ(token.location.file, tokens[0].location.file);
}

TEST(Lexer, LocationsAgreeWithSourceLines) {
    SourceManager sources;
    const FileId id = sources.add("t.pov", "sphere {\r\n\t<0, 1,\r2>, 1 /* r\n */ pigment { rgb 1 }\n}\n");
    Lexer lexer(sources, id);
    const SourceFile& file = sources.file(id);
    for (Token token = lexer.next(); !token.is(TokenKind::EndOfFile); token = lexer.next()) {
        const std::string_view line = file.line(token.location.line);
        ASSERT_LE(token.location.column + token.text.size() - 1, line.size()) << token.text;
        EXPECT_EQ(line.substr(token.location.column - 1, token.text.size()), token.text);
    }
}

TEST(Lexer, OtherWhiteSpace) {
    // povray skips form feeds, vertical tabs, NULs and Ctrl-Z as well.
    const std::vector<Token> tokens = lexAll(std::string("a\f\vb\0c\x1a", 7) + "d");
    EXPECT_EQ(kinds(tokens), (std::vector{TokenKind::Identifier, TokenKind::Identifier, TokenKind::Identifier,
                                          TokenKind::Identifier, TokenKind::EndOfFile}));
    expectAt(tokens[3].location, 1, 8);
}

TEST(Lexer, ByteOrderMarkIsSkipped) {
    const Token token = lexOne("\xEF\xBB\xBFsphere");
    EXPECT_TRUE(token.is(Keyword::Sphere));
    expectAt(token.location, 1, 4);
}

// ---- end of file ----

TEST(Lexer, EmptyInput) {
    for (const char* text : {"", "   ", "\n\n", "// only a comment", "/* only a comment */"}) {
        SCOPED_TRACE(text);
        EXPECT_EQ(kinds(lexAll(text)), (std::vector{TokenKind::EndOfFile}));
    }
}

TEST(Lexer, EndOfFileRepeatsAtTheEndPosition) {
    SourceManager sources;
    const FileId id = sources.add("t.pov", "box\n  ");
    Lexer lexer(sources, id);
    EXPECT_TRUE(lexer.next().is(Keyword::Box));
    for (int i = 0; i < 3; ++i) {
        const Token token = lexer.next();
        EXPECT_EQ(token.kind, TokenKind::EndOfFile);
        EXPECT_EQ(token.location.file, id);
        expectAt(token.location, 2, 3);
        EXPECT_TRUE(token.text.empty());
    }
}

TEST(Lexer, TokensCarryTheirFile) {
    SourceManager sources;
    sources.add("first.pov", "a");
    const FileId second = sources.add("second.pov", "b");
    Lexer lexer(sources, second);
    EXPECT_EQ(lexer.next().location.file, second);
}

TEST(Lexer, SmallScene) {
    const std::vector<Token> tokens =
        lexAll("#version 3.7;\n"
               "camera { location <0, 1, -3> look_at 0 }\n"
               "sphere { 0, 1 pigment { color rgb <1, 0.5, 0> } }  // orange\n");
    std::vector<std::string> texts;
    for (const Token& token : tokens) texts.push_back(token.text);
    EXPECT_EQ(texts, (std::vector<std::string>{
                         "#version", "3.7", ";",   "camera", "{",       "location", "<",     "0",   ",",
                         "1",        ",",   "-",   "3",      ">",       "look_at",  "0",     "}",   "sphere",
                         "{",        "0",   ",",   "1",      "pigment", "{",        "color", "rgb", "<",
                         "1",        ",",   "0.5", ",",      "0",       ">",        "}",     "}",   ""}));
    expectAt(tokens[3].location, 2, 1);
    expectAt(tokens[17].location, 3, 1);
}

// ---- errors ----

TEST(LexerError, UnterminatedStringAtEndOfFile) {
    SceneError error = lexError("a = \"abc");
    EXPECT_STREQ(error.what(), "unterminated string");
    expectAt(error.location(), 1, 5);

    error = lexError("x\n  \"line one\nline two");
    EXPECT_STREQ(error.what(), "unterminated string");
    expectAt(error.location(), 2, 3);

    error = lexError("\"ends in an escaped quote\\\"");
    EXPECT_STREQ(error.what(), "unterminated string");
    expectAt(error.location(), 1, 1);

    error = lexError("\"ends in a backslash\\");
    EXPECT_STREQ(error.what(), "unterminated string");
}

TEST(LexerError, BackslashAtEndOfLineInString) {
    for (const char* text : {"  \"C:\\dir\\\nx\"", "  \"C:\\dir\\\r\nx\"", "  \"C:\\dir\\\rx\""}) {
        SCOPED_TRACE(text);
        const SceneError error = lexError(text);
        EXPECT_STREQ(error.what(), "unterminated string: a backslash may not end a line inside a string");
        expectAt(error.location(), 1, 3);
    }
}

TEST(LexerError, UnterminatedComment) {
    SceneError error = lexError("a\n  /* never closed\n\n");
    EXPECT_STREQ(error.what(), "unterminated comment");
    expectAt(error.location(), 2, 3);

    // A nested comment left open is reported where the outermost one opened.
    error = lexError("x /* outer /* inner */ still in the outer one");
    EXPECT_STREQ(error.what(), "unterminated comment");
    expectAt(error.location(), 1, 3);

    error = lexError("/*");
    expectAt(error.location(), 1, 1);

    error = lexError("#/* comment after the hash");
    EXPECT_STREQ(error.what(), "unterminated comment");
    expectAt(error.location(), 1, 2);
}

TEST(LexerError, StrayCharacters) {
    for (const char* c : {"@", "$", "`", "~", "\\", "^", "%", "'"}) {
        SCOPED_TRACE(c);
        const SceneError error = lexError(std::string("sphere {\n  ") + c + " }");
        EXPECT_EQ(std::string(error.what()), std::string("unexpected character '") + c + "'");
        expectAt(error.location(), 2, 3);
    }
}

TEST(LexerError, NonPrintableCharactersAreShownInHex) {
    SceneError error = lexError("a \x01");
    EXPECT_STREQ(error.what(), "unexpected character '\\x01'");
    expectAt(error.location(), 1, 3);

    error = lexError("caf\xC3\xA9");  // not in a string
    EXPECT_STREQ(error.what(), "unexpected character '\\xc3'");
    expectAt(error.location(), 1, 4);

    error = lexError("\x7f");
    EXPECT_STREQ(error.what(), "unexpected character '\\x7f'");

    error = lexError("\x1b");
    EXPECT_STREQ(error.what(), "unexpected character '\\x1b'");
}

TEST(LexerError, UnknownDirective) {
    SceneError error = lexError("sphere {}\n  #foo");
    EXPECT_STREQ(error.what(), "unknown directive '#foo'");
    expectAt(error.location(), 2, 3);

    error = lexError("#Declare A = 1;");  // directives are case-sensitive too
    EXPECT_STREQ(error.what(), "unknown directive '#Declare'");
    expectAt(error.location(), 1, 1);

    error = lexError("#  \n  atand");
    EXPECT_STREQ(error.what(), "unknown directive '#atand'");
    expectAt(error.location(), 1, 1);
}

TEST(LexerError, MalformedExponent) {
    for (const char* number : {"1e", "1E", "1e+", "1e-", "1.5e", ".5E-", "5.e"}) {
        SCOPED_TRACE(number);
        const SceneError error = lexError(std::string("x = ") + number + " ;");
        EXPECT_EQ(std::string(error.what()),
                  std::string("malformed number '") + number + "': the exponent has no digits");
        expectAt(error.location(), 1, 5);
    }
    const SceneError error = lexError("1ex");
    EXPECT_STREQ(error.what(), "malformed number '1e': the exponent has no digits");
}

TEST(LexerError, SecondDecimalPoint) {
    SceneError error = lexError("  1.2.3");
    EXPECT_STREQ(error.what(), "malformed number '1.2.': unexpected '.'");
    expectAt(error.location(), 1, 3);

    error = lexError("1..2");
    EXPECT_STREQ(error.what(), "malformed number '1..': unexpected '.'");

    error = lexError("\n1e5.x");
    EXPECT_STREQ(error.what(), "malformed number '1e5.': unexpected '.'");
    expectAt(error.location(), 2, 1);

    error = lexError(".5.");
    EXPECT_STREQ(error.what(), "malformed number '.5.': unexpected '.'");
}

TEST(LexerError, NumberTooLarge) {
    const SceneError error = lexError("a 1e999");
    EXPECT_STREQ(error.what(), "number 1e999 is too large");
    expectAt(error.location(), 1, 3);
}

TEST(LexerError, TokensBeforeTheErrorAreReturned) {
    SourceManager sources;
    const FileId id = sources.add("t.pov", "sphere { @");
    Lexer lexer(sources, id);
    EXPECT_TRUE(lexer.next().is(Keyword::Sphere));
    EXPECT_TRUE(lexer.next().is(TokenKind::LeftBrace));
    EXPECT_THROW(lexer.next(), SceneError);
}

TEST(LexerError, DiagnosticCarriesTheLocation) {
    const SceneError error = lexError("\n\n   @");
    const Diagnostic diagnostic = error.diagnostic();
    EXPECT_EQ(diagnostic.severity, Severity::Error);
    EXPECT_EQ(diagnostic.message, "unexpected character '@'");
    expectAt(diagnostic.location, 3, 4);
}

}  // namespace
}  // namespace povtrace
