#pragma once
// The recursive-descent parser for POV-Ray SDL: reads tokens, evaluates directives and expressions as
// it goes (as POV-Ray does), and fills a Scene. One member function per grammar rule.

#include "lexer/diagnostic.h"
#include "lexer/source.h"
#include "parser/token_stream.h"
#include "parser/value.h"
#include "scene/scene.h"

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace povtrace {

struct ParseOptions {
    std::vector<std::filesystem::path> libraryPaths;  // searched for #include, after the scene's folder
    // Identifiers declared before the scene is read (POV-Ray's Declare=Name=Value); values are floats.
    std::vector<std::pair<std::string, double>> declarations;
    double clock = 0.0;
    int imageWidth = 160;   // image_width and image_height, as the scene sees them
    int imageHeight = 120;
};

struct ParseResult {
    Scene scene;
    std::vector<Diagnostic> warnings;
};

// Parses the scene in `file`; throws SceneError at the first error.
ParseResult parseScene(SourceManager& sources, FileId file, const ParseOptions& options);

class Parser {
public:
    Parser(SourceManager& sources, FileId file, const ParseOptions& options);
    ParseResult run();

private:
    // Statements
    void parseStatement();
    void parseDirective();
    void parseCamera();
    void parseLightSource();
    void parseObject();
    void parseBackground();
    void parseGlobalSettings();

    // Object pieces
    Shape parseSphere();
    Shape parsePlane();
    void parseObjectModifiers(SceneObject& object);
    void parseTexture(Texture& texture);
    void parsePigment(Pigment& pigment);
    void parseFinish(Finish& finish);

    // Expressions, lowest precedence first
    Value parseExpression();
    Value parseAdditive();
    Value parseMultiplicative();
    Value parseUnary();
    Value parsePrimary();
    Value parseVectorLiteral();
    Color parseColor();
    double parseFloat();
    glm::dvec3 parseVector();

    // Token helpers
    const Token& peek() { return tokens_.peek(); }
    Token take() { return tokens_.take(); }
    bool accept(TokenKind kind);
    bool accept(Keyword keyword);
    Token expect(TokenKind kind, const char* context);
    void acceptComma() { accept(TokenKind::Comma); }
    [[noreturn]] void unexpected(const Token& token, const std::string& expected);
    // A token that the current rule cannot take. A keyword that POV-Ray would take here is reported as
    // not supported yet; anything else (a statement keyword inside a block usually means a missing
    // '}') as unexpected.
    [[noreturn]] void reject(const Token& token, const std::string& expected);
    [[noreturn]] void rejectStatement(const Token& token);
    void warn(SourceLocation where, std::string message);

    TokenStream tokens_;
    Scene scene_;
    std::vector<Diagnostic> warnings_;
    std::map<std::string, Value> symbols_;
    bool versionGiven_ = false;
    int imageWidth_, imageHeight_;
};

}  // namespace povtrace
