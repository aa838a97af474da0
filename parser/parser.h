#pragma once
// The recursive-descent parser for POV-Ray SDL. Like POV-Ray it is an interpreter: directives run
// as they are read (between any two tokens), identifiers are evaluated when used, macros and loops
// re-read their text, and the scene model fills as statements complete. One member function per
// grammar rule; directives live in directives.cpp, expressions in expressions.cpp.

#include "lexer/diagnostic.h"
#include "lexer/source.h"
#include "parser/builtins.h"
#include "parser/declared.h"
#include "parser/symbols.h"
#include "parser/token_stream.h"
#include "parser/value.h"
#include "scene/function.h"
#include "scene/scene.h"

#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <optional>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace povtrace {

// What a scene sees of the animation: clock, clock_on, clock_delta, frame_number, initial_frame,
// final_frame, initial_clock and final_clock. A still has frame 0 and zero for all but the clock.
struct AnimationFrame {
    double clock = 0.0;
    bool clockOn = false;
    double clockDelta = 0.0;
    int frameNumber = 0;
    int initialFrame = 0;
    int finalFrame = 0;
    double initialClock = 0.0;
    double finalClock = 0.0;
};

struct ParseOptions {
    std::vector<std::filesystem::path> libraryPaths;  // searched for #include, after the scene's folder
    // Identifiers declared before the scene is read (POV-Ray's Declare=Name=Value).
    std::vector<std::pair<std::string, Value>> declarations;
    AnimationFrame frame;
    std::string inputFileName;  // input_file_name, as the scene sees it
    int imageWidth = 160;  // image_width and image_height, as the scene sees them
    int imageHeight = 120;
    // Where #debug, #render and #statistics text goes (POV-Ray prints it on the console as it parses).
    std::function<void(const std::string&)> debugOutput;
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
    // ---- Statements (parser.cpp)
    void parseStatement();
    void parseCamera();  // camera.cpp
    void parseMeshCamera(MeshCameraSetup& mesh, const Token& keyword);
    LightSource parseLightSource();  // lights.cpp
    void parseLightPhotons(LightPhotons& photons);
    void parsePhotonSettings(PhotonSettings& photons);  // photon_settings.cpp
    // `rule`, if given, reads the shape whatever its keyword (a mesh_camera reads mesh2 as a mesh).
    SceneObject parseObject(Shape (Parser::*rule)() = nullptr);
    void parseBackground();
    // ---- Atmosphere (atmosphere.cpp): fog, rainbow, sky_sphere, each at its keyword
    void addAtmosphere(Token keyword);  // the statement, into the scene (a copy: the stream moves on)
    Fog parseFog();
    bool parseFogItem(Fog& fog);
    Rainbow parseRainbow();
    SkySphere parseSkySphere();
    bool nextIsColor();  // a colour keyword, or an identifier naming a colour
    void parseGlobalSettings();
    void parseRadiositySettings(const Token& keyword);  // radiosity_settings.cpp
    bool beginsObject(const Token& token) const;
    // Where POV-Ray reads "an object" (a statement, looks_like, clipped_by, a CSG's child), the name of
    // a declared object will do as well as `object { Name }`.
    bool beginsObjectOrName(const Token& token) const;
    SceneObject parseObjectOrName();
    // Puts an object in the scene; a union's children go in one by one, and the light sources in it
    // join the scene's.
    void addToScene(SceneObject object);
    void releaseLights(SceneObject& object, const Transform& outer);
    void placeInScene(SceneObject object);
    Shape parseCsg();
    SceneObject parseLightGroup();
    // `sphere { Name ...`: a copy of the declared object Name, the shape keyword and '{' read.
    std::optional<SceneObject> acceptObjectCopy();
    bool nextIsDeclaredObject();  // the next token names a declared object, or an array of them
    // Colour keywords start a colour only where POV-Ray reads a colour or a #declare's value, never
    // inside an expression: `C + rgb 1` is an error, and `rgb` takes the whole expression after it.
    static bool beginsColor(Keyword keyword);

    void parseObjectModifiers(SceneObject& object);
    // clipped_by, bounded_by, inverse, sturm, hierarchy, split_union, cutaway_textures, photons,
    // radiosity, interior_texture (object_modifiers.cpp); false if the next token is none of them.
    bool parseGeometryModifier(SceneObject& object);
    void parseObjectPhotons(ObjectPhotons& photons);
    // translate, rotate, scale, matrix or transform, applied after `transform`; false if the next
    // token is none of them.
    bool parseTransformItem(Transform& transform);
    Transform parseTransformBlock();
    bool beginsFloat(const Token& token) const;
    // Reads a { } block that the scene model does not hold yet, running its directives.
    void skipBlock(const Token& keyword);
    // Reads up to the '}' that closes the block `opener` began (its '{' already read).
    void skipToBlockEnd(const Token& opener);
    // Says once per feature that the renderer does not draw it yet.
    void notRendered(SourceLocation where, const std::string& feature);

    // ---- Shapes (shapes.cpp): one rule per shape, from its keyword through the items that come before
    // the object modifiers.
    using ShapeRule = Shape (Parser::*)();
    static ShapeRule shapeRule(Keyword keyword);  // nullptr for CSG, object and non-shapes
    Token beginShape();  // the keyword and its '{'
    Shape parseSphere();
    Shape parsePlane();
    Shape parseBox();
    Shape parseCylinder();
    Shape parseCone();
    Shape parseDisc();
    Shape parseTorus();
    Shape parseTriangle();
    Shape parseSmoothTriangle();
    Shape parsePolygon();
    Shape parsePrism();
    Shape parseLathe();
    Shape parseSor();
    Shape parseSuperellipsoid();
    Shape parseBlob();
    BlobComponent parseBlobComponent(bool sphere);
    Shape parseQuadric();
    Shape parsePolynomial();       // poly, cubic, quartic
    Shape parsePolynomialTerms();  // polynomial { N, xyz(i,j,k): c ... }
    Shape parseBicubicPatch();
    Shape parseOvus();
    Shape parseHeightField();
    std::filesystem::path findImageFile(const std::string& name, const std::string& format, SourceLocation where);
    std::shared_ptr<const HeightGrid> loadHeightGrid(const std::string& file, const std::string& format,
                                                     SourceLocation where);
    // `function W, H { ... }` after the keyword: the function sampled into a grid of W x H points, as
    // POV-Ray does; null (and reported) where the function cannot be evaluated yet.
    std::shared_ptr<const HeightGrid> sampleHeightGrid(const Token& keyword, int& columns, int& rows);
    Shape parseText();
    Shape parseMesh();
    void parseMeshTriangle(MeshData& data, bool smooth);
    Shape parseMesh2();
    Shape parseSphereSweep();
    Shape parseIsosurface();
    Shape parseParametric();
    Shape parseJuliaFractal();
    Container parseContainer();
    glm::dvec2 parseUvVector();
    int parseCount(const char* what);
    bool parseOptionalSwitch();

    // ---- Appearance (textures.cpp): pigment, normal, finish, texture, interior, media, material, maps
    // Where a pattern stands decides which keywords it takes.
    enum class PatternContext { Pigment, Normal, Texture, Density };
    void parsePigment(Pigment& pigment);  // pigment { ... }, changing `pigment`
    void parsePigmentBody(Pigment& pigment, PatternContext context);
    void parsePigmentList(Pigment& pigment, int count, PatternContext context);
    void parseDensity(Pigment& density);  // density { ... }
    void parseNormal(Normal& normal);
    void parseNormalBody(Normal& normal);
    void parseFinish(Finish& finish);
    void parseReflection(Reflection& reflection);
    void parseIridescence(Finish& finish);
    void parseSubsurface(Finish& finish);
    void parseTexture(Texture& texture);  // texture { ... }, replacing `texture`
    Texture parseTextureBody();
    Texture parseLayeredTextures();       // texture { } texture { } ...: one texture of layers
    void parseTextureTransforms(Texture& texture);
    Texture parseTiles();
    Texture parseMaterialMap();
    void parseInterior(Interior& interior);
    void parseMedia(Media& media);
    void parseMaterial(Material& material);
    // PATTERN_TYPE: -1 if the next token starts no pattern, -2 if it starts a colour, otherwise how many
    // list entries may follow (0 for patterns that take no list).
    int parsePatternKind(Pattern& pattern, PatternContext context, Normal* normal = nullptr);
    void parseSlopePattern(Pattern& pattern);
    // Normals alone take accuracy and bump_size: `normal` is the one being read, if any.
    bool parsePatternModifier(Pattern& pattern, Normal* normal = nullptr);
    void checkPattern(const Pattern& pattern, SourceLocation where, bool hasMap);
    void checkMapKeyword(const Token& token, const Pattern& pattern, PatternContext context);
    void parseWarp(WarpChain& chain);
    void parseImageFile(ImageMap& image);
    void parseImageMapBlock(ImageMap& image, const Token& keyword, double* bumpSize);
    void attachPaletteIndices(ImageMap& image);
    ColorMap parseColorMap();
    SlopeMap parseSlopeMap();
    PigmentMap parsePigmentMap(PatternKind owner = PatternKind::None);
    DensityMap parseDensityMap(PatternKind owner = PatternKind::None);
    NormalMap parseNormalMap(PatternKind owner = PatternKind::None);
    TextureMap parseTextureMap(PatternKind owner = PatternKind::None);
    template <typename Map, typename Item, typename ReadItem>
    Map parseBlendMap(const char* what, PatternKind owner, ReadItem readItem);
    // Texture, pigment, normal, finish, interior, interior_texture or material on an object.
    bool parseAppearanceModifier(SceneObject& object);
    // A transformation of an object, which moves the appearance given so far along with it.
    // `kind`: the keyword that gave the step (translate, rotate, scale; anything else for matrix or
    // transform), since POV-Ray folds some of them into the shape (object_modifiers.cpp).
    void moveObject(SceneObject& object, const Transform& step, Keyword kind);
    void placeShape(SceneObject& object, const Transform& step, Keyword kind);
    std::optional<Value> parseDeclaredAppearance();  // #declare X = pigment { } and the like
    // The identifier at the next token if it names a T (an array element is checked once subscripted).
    template <typename T>
    std::optional<T> acceptDeclared(const char* what);
    bool nextIsFloat();       // a float expression starts here (an identifier only if it names a float)
    bool nextIsExpression();  // a float, vector or colour expression starts here
    void addLayer(Texture& base, Texture layer, SourceLocation where);

    // ---- Directives (directives.cpp)
    void executeDirective();
    void directiveDeclare(const Token& directive, bool isLocal);
    void endDeclaration(const Value& value);  // the ';' after a #declare's value
    void directiveIf(const Token& directive, bool negate, bool byDefinition);
    void directiveElse(const Token& directive);
    void directiveSwitch(const Token& directive);
    void directiveCase(const Token& directive);
    void directiveBreak(const Token& directive);
    void directiveWhile(const Token& directive);
    void directiveFor(const Token& directive);
    void directiveEnd(const Token& directive);
    void directiveMacro(const Token& directive);
    void directiveMessage(const Token& directive);
    void directiveUndef(const Token& directive);
    void directiveVersion(const Token& directive);
    void directiveDefault(const Token& directive);
    void directiveFopen(const Token& directive);
    void directiveFclose(const Token& directive);
    void directiveWrite(const Token& directive);
    void directiveRead(const Token& directive);
    void invokeMacro(const Token& name, std::shared_ptr<const MacroDefinition> macro);
    // Skips raw tokens up to the directive that ends the current branch at this nesting level:
    // one of `stops` (#else, #elseif, #end, #case...), which is left to be read next.
    Token skipToBranchEnd(const Token& from, std::initializer_list<Keyword> stops);
    bool isDefined(const Token& directive);
    // The right-hand side of #declare, a macro argument or an array element: any value, colour or
    // scene thing. A numeric value is read strictly at its top level (see peekOperator).
    Value parseRValue();

    // ---- User functions (functions.cpp; the compiler is FunctionCompiler there)
    friend class FunctionCompiler;
    // `function [(params)] { ... }`, at the keyword: a float function or a vector function.
    Value parseFunctionDeclaration();
    // The same where only a float function will do (isosurface, parametric, function patterns).
    std::shared_ptr<const Function> parseFloatFunction();
    std::shared_ptr<const VectorFunction> parseSplineFunction();  // `spline { ... }` inside function { }
    static bool isFunction(const Value& value);
    // What functions evaluated at parse time read of the scene so far.
    FunctionContext functionContext() const;
    // `F(1, 2, 3)` in an ordinary expression, `value` a declared function: a float, or a vector or
    // colour for a vector function.
    Value callFunction(const Token& name, const Value& value);

    // ---- Splines (splines.cpp)
    std::shared_ptr<const Spline> parseSpline();  // `spline { ... }`, at the keyword
    static bool isSpline(const Value& value);
    Value callSpline(const Token& name, const Value& value);  // S(t) or S(t, KIND)

    // ---- Expressions (expressions.cpp), lowest precedence first
    Value parseExpression();
    Value parseConditional();
    Value parseLogical();
    Value parseComparison();
    Value parseAdditive();
    Value parseMultiplicative();
    Value parseUnary();
    Value parsePostfix();
    // The same rules going on from a first operand already read: `first` is what the rule below
    // them gave (parsePostfixFrom takes a primary).
    Value parseAdditiveFrom(Value first);
    Value parseMultiplicativeFrom(Value first);
    Value parsePostfixFrom(Value first);
    Value parsePrimary();
    Value parseVectorLiteral();
    // `copyArrays` false gives a whole array without copying it, for dimensions() and the like.
    Value parseIdentifierValue(const Token& name, bool copyArrays = true);
    // Stores `value` as element `index`, checking that it is of the array's kind.
    void setArrayElement(ArrayValue& array, std::size_t index, Value value, SourceLocation where);
    Value parseArrayDeclaration();
    Value parseObjectQuery();  // min_extent, max_extent, trace, inside: they need the geometry module
    ColorValue parseColorBody();
    Color parseColor();
    double parseFloat();
    glm::dvec3 parseVector();
    std::string parseString();
    bool parseCondition();  // a float expression taken as true when not zero

    // ---- Token access. peek() and take() run directives and expand macros on the way, as POV-Ray's
    // tokenizer does, so grammar rules never see them; raw...() do not (for directives' own operands).
    const Token& peek();
    Token take();
    // take() where the token itself is not wanted.
    void skip() {
        peek();
        tokens_.skip();
    }
    const Token& peekRaw() { return tokens_.peek(); }
    // The identifier peek() found last to name no macro, and the symbol table's generation then: rules
    // peek at a token several times before taking it, and each look would hash its name again. The
    // place stands for the token, since the text at a place is always the same identifier.
    struct NotMacro {
        SourceLocation location;
        unsigned long generation = 0;
    };
    NotMacro notMacro_;
    bool knownNotMacro(const Token& token) const {
        return token.location.valid() && token.location.file == notMacro_.location.file &&
               token.location.line == notMacro_.location.line && token.location.column == notMacro_.location.column &&
               symbols_.generation() == notMacro_.generation;
    }
    // Where an expression could go on with an operator, the next token is looked at raw: a directive
    // or macro there cannot be an operator, so the expression ends before it and it runs afterwards.
    // That keeps `#declare N = N + 1;` assigning before what follows, and `#while (C)` opening its
    // loop before a macro call that follows the condition. The exceptions only close something: the
    // #end of a macro being expanded, which POV-Ray passes through anywhere (`Sum(1, 2) * 10` goes on
    // after it), and the #else, #elseif or #end that closes an #if (or #switch) inside it.
    const Token& peekOperator();
    Token takeRaw() { return tokens_.take(); }
    bool accept(TokenKind kind);
    bool accept(Keyword keyword);
    Token expect(TokenKind kind, const char* context);
    void acceptComma() { accept(TokenKind::Comma); }
    // The ';' that ends a directive, read raw: whatever follows runs only after the directive is done.
    void acceptSemicolon() {
        if (peekOperator().is(TokenKind::Semicolon)) takeRaw();
    }
    [[noreturn]] void unexpected(const Token& token, const std::string& expected);
    // A token that the current rule cannot take. A keyword that POV-Ray would take here is reported as
    // not supported yet; anything else (a statement keyword inside a block usually means a missing
    // '}') as unexpected.
    [[noreturn]] void reject(const Token& token, const std::string& expected);
    [[noreturn]] void rejectStatement(const Token& token);
    [[noreturn]] void undeclared(const Token& token);
    void warn(SourceLocation where, std::string message);

    // Open #if, #switch, #while, #for and macro calls, innermost last: #end closes the last one.
    struct Control {
        enum class Kind { If, Switch, While, For, Macro };
        Control(Kind k, SourceLocation at, std::size_t depth) : kind(k), opened(at), streamDepth(depth) {}

        Kind kind;
        SourceLocation opened;
        std::size_t streamDepth = 0;  // the token stream's depth when it opened
        SourceLocation loopStart;     // While: the condition; For: the body
        std::string loopVariable;     // For
        double loopEnd = 0, loopStep = 1;
        long iterations = 0;
        bool caseMatched = false;     // Switch: a case has run, later ones fall through until #break
        Value switchValue;            // Switch
        std::size_t scopeDepth = 0;   // Macro: the symbol scope to close
    };

    TokenStream tokens_;
    SymbolTable symbols_;
    std::vector<Control> controls_;
    Scene scene_;
    std::vector<Diagnostic> warnings_;
    ParseOptions options_;
    BuiltinContext builtinContext_;
    CopyOnWrite<Texture> defaultTexture_;  // what #default sets: the texture of objects that give none
    std::set<std::string> reportedFeatures_;  // what notRendered() has said already
    bool utf8Charset_ = false;  // global_settings { charset utf8 }: text looks up Unicode cmaps first
    // > 0 while reading what is reported where it is used, not where it is declared (a pattern
    // function's pattern: functions.inc declares dozens that scenes never call).
    int deferredReports_ = 0;
    // What isosurface functions read of the scene while rendering; run() sets it from the final
    // global_settings.
    std::shared_ptr<FunctionContext> shapeFunctionContext_ = std::make_shared<FunctionContext>();
    // Files opened by #fopen, by handle name. A file being read is lexed like scene text.
    struct OpenFile {
        std::filesystem::path path;
        std::unique_ptr<std::ofstream> output;  // write or append
        std::unique_ptr<Lexer> input;           // read
        std::optional<Token> pendingRead;       // the token #read looked ahead at
    };
    std::map<std::string, OpenFile> files_;
    int insideVector_ = 0;    // > 0 while parsing the components of < ... >, where '>' closes
    // How deep parseExpression() calls and parentheses are nested, and the depth down to which
    // peekOperator() passes no conditional's #else or #end (0: none): the top level of a #declare's
    // value, a macro argument or an array element, and a declaration's ';'.
    int expressionDepth_ = 0;
    int strictDepth_ = 0;
    // One more level of parseExpression(), or of a parenthesis.
    class ExpressionLevel {
    public:
        explicit ExpressionLevel(Parser& parser) : parser_(parser) { ++parser.expressionDepth_; }
        ~ExpressionLevel() { --parser_.expressionDepth_; }
        ExpressionLevel(const ExpressionLevel&) = delete;
        ExpressionLevel& operator=(const ExpressionLevel&) = delete;
    private:
        Parser& parser_;
    };
    class StrictOperators {
    public:
        StrictOperators(Parser& parser, bool on) : parser_(parser), saved_(parser.strictDepth_) {
            if (on) parser.strictDepth_ = parser.expressionDepth_ + 1;
        }
        ~StrictOperators() { parser_.strictDepth_ = saved_; }
        StrictOperators(const StrictOperators&) = delete;
        StrictOperators& operator=(const StrictOperators&) = delete;
    private:
        Parser& parser_;
        int saved_;
    };
    bool versionGiven_ = false;
};

}  // namespace povtrace
