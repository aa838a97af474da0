// Language directives: #declare, #if, #switch, #while, #for, #macro and the rest. They run as the
// parser reads them, between any two tokens; see Parser::peek().

#include "parser/array.h"
#include "parser/parser.h"

#include <cmath>
#include <cstdio>

namespace povtrace {

namespace {

// A loop that runs this often is taken to be one that never ends.
constexpr long kMaxLoopIterations = 20'000'000;
// POV-Ray compares #case values with this tolerance.
constexpr double kCaseEpsilon = 1e-10;

bool opensBlock(Keyword keyword) {
    switch (keyword) {
    case Keyword::If: case Keyword::Ifdef: case Keyword::Ifndef: case Keyword::Switch:
    case Keyword::While: case Keyword::For: case Keyword::Macro:
        return true;
    default: return false;
    }
}

}  // namespace

void Parser::executeDirective() {
    const Token directive = takeRaw();
    switch (directive.keyword) {
    case Keyword::Declare: return directiveDeclare(directive, false);
    case Keyword::Local: return directiveDeclare(directive, true);
    case Keyword::Undef: return directiveUndef(directive);
    case Keyword::If: return directiveIf(directive, false, false);
    case Keyword::Ifdef: return directiveIf(directive, false, true);
    case Keyword::Ifndef: return directiveIf(directive, true, true);
    case Keyword::Elseif:
    case Keyword::Else: return directiveElse(directive);
    case Keyword::Switch: return directiveSwitch(directive);
    case Keyword::Case:
    case Keyword::Range: return directiveCase(directive);
    case Keyword::Break: return directiveBreak(directive);
    case Keyword::While: return directiveWhile(directive);
    case Keyword::For: return directiveFor(directive);
    case Keyword::End: return directiveEnd(directive);
    case Keyword::Macro: return directiveMacro(directive);
    case Keyword::Debug:
    case Keyword::Warning:
    case Keyword::Error:
    case Keyword::Render:
    case Keyword::Statistics: return directiveMessage(directive);
    case Keyword::Version: return directiveVersion(directive);
    case Keyword::Default: return directiveDefault(directive);
    case Keyword::Fopen: return directiveFopen(directive);
    case Keyword::Fclose: return directiveFclose(directive);
    case Keyword::Write:
    case Keyword::Append: return directiveWrite(directive);
    case Keyword::Read: return directiveRead(directive);
    case Keyword::Include: {
        const SourceLocation where = peek().location;
        const std::string name = parseString();
        tokens_.include(name, where);
        symbols_.openScope();
        return;
    }
    default: throw SceneError(directive.location, "'" + directive.text + "' is not supported yet");
    }
}

// ---------------------------------------------------------------------------------------------------
// Identifiers

// POV-Ray reads a float, vector or colour's ';' (required from 3.5 on), then for any value one more
// optional ';': `#declare A = 1;;` is fine, `#declare S = "s";;` is not. The second one is what ends
// `#local V = Macro();` when the macro's body is `Value;`.
void Parser::endDeclaration(const Value& value) {
    const StrictOperators strict(*this, true);
    if (value.isNumeric()) {
        if (peekOperator().is(TokenKind::Semicolon)) takeRaw();
        else if (scene_.languageVersion >= 3.5)
            throw SceneError(peekOperator().location, "a #declare of a float, vector or colour needs ';' at its end "
                                                      "(since #version 3.5), found " + describe(peekOperator()));
    }
    if (peekOperator().is(TokenKind::Semicolon)) takeRaw();
}

void Parser::directiveDeclare(const Token& directive, bool isLocal) {
    const SymbolTable::ScopeId scope = symbols_.currentScope();
    // #declare deprecated [once] ["message"] Name = ...: the warning for later uses is not given yet.
    if (peekRaw().is(Keyword::Deprecated)) {
        takeRaw();
        if (peekRaw().is(Keyword::Once)) takeRaw();
        if (peekRaw().is(TokenKind::String)) takeRaw();
    }
    const Token name = takeRaw();
    if (name.is(TokenKind::Keyword))
        throw SceneError(name.location, "'" + name.text + "' is a reserved word and cannot be declared");
    if (!name.is(TokenKind::Identifier)) unexpected(name, "an identifier after " + directive.text);
    // POV-Ray will not redeclare a visible function, not even as a macro's #local: #undef it first.
    if (const Symbol* old = symbols_.lookup(name.text); old && old->value && isFunction(*old->value))
        throw SceneError(name.location, "redeclaring a function is not allowed; #undef '" + name.text + "' first");

    if (peekRaw().is(TokenKind::LeftBracket)) {
        // An array element: #declare A[i][j] = value
        const SymbolSlot slot = symbols_.find(name.text);
        if (!slot || !slot->value || slot->value->kind() != Value::Kind::Array) undeclared(name);
        ArrayValue& array = *slot->value->array();
        std::size_t index = 0;
        for (std::size_t d = 0; d < array.dimensions.size(); ++d) {
            expect(TokenKind::LeftBracket, "for the next array index");
            const SourceLocation subscript = peek().location;
            const double i = parseFloat();
            expect(TokenKind::RightBracket, "to close the array index");
            if (i < 0 || int(i) >= array.dimensions[d])
                throw SceneError(subscript, "array index " + std::to_string(int(i)) + " is out of range 0 to " +
                                                    std::to_string(array.dimensions[d] - 1));
            index = index * array.dimensions[d] + std::size_t(i);
        }
        expect(TokenKind::Equal, "after the array element");
        const SourceLocation where = peek().location;
        Value value = parseRValue();
        endDeclaration(value);
        setArrayElement(array, index, std::move(value), where);
        return;
    }
    expect(TokenKind::Equal, "after the identifier");
    // #declare's target is the identifier visible now, as in POV-Ray: reading the value and its ';'
    // may pass the #end of the macro whose parameter it is (`#declare P = P + 1;` as a macro's last
    // line), and that binding must still be the one assigned.
    const SymbolSlot visible = isLocal ? nullptr : symbols_.find(name.text);
    Symbol symbol;
    symbol.value = parseRValue();
    endDeclaration(*symbol.value);
    if (isLocal) symbols_.local(name.text, std::move(symbol), scope);
    else if (visible) *visible = std::move(symbol);
    else symbols_.declare(name.text, std::move(symbol));
}

void Parser::directiveUndef(const Token& directive) {
    const Token name = takeRaw();
    if (!name.is(TokenKind::Identifier)) unexpected(name, "an identifier after " + directive.text);
    if (!symbols_.undefine(name.text)) warn(name.location, "#undef of '" + name.text + "', which is not declared");
}

bool Parser::isDefined(const Token& directive) {
    expect(TokenKind::LeftParen, ("after " + directive.text).c_str());
    const Token name = takeRaw();
    bool defined = false;
    if (name.is(TokenKind::Identifier)) {
        const Symbol* symbol = symbols_.lookup(name.text);
        defined = symbol != nullptr;
        if (peekRaw().is(TokenKind::LeftBracket)) {
            // #ifdef (A[i]): whether that element is set.
            std::size_t index = 0;
            const ArrayValue* array = defined && symbol->value && symbol->value->kind() == Value::Kind::Array
                                          ? symbol->value->array().get()
                                          : nullptr;
            for (std::size_t d = 0; peekRaw().is(TokenKind::LeftBracket); ++d) {
                takeRaw();
                const double i = parseFloat();
                expect(TokenKind::RightBracket, "to close the array index");
                if (!array || d >= array->dimensions.size() || i < 0 || int(i) >= array->dimensions[d]) {
                    array = nullptr;
                    continue;
                }
                index = index * array->dimensions[d] + std::size_t(i);
            }
            defined = array && array->elements[index].has_value();
        }
    } else if (!name.is(TokenKind::Keyword)) {
        unexpected(name, "an identifier");
    }
    expect(TokenKind::RightParen, "to close the identifier");
    return defined;
}

// ---------------------------------------------------------------------------------------------------
// Conditionals

Token Parser::skipToBranchEnd(const Token& from, std::initializer_list<Keyword> stops) {
    int depth = 0;
    for (;;) {
        Token token = takeRaw();
        if (token.is(TokenKind::EndOfFile))
            throw SceneError(from.location, "no matching #end for this " + from.text);
        if (!token.is(TokenKind::Directive)) continue;
        if (opensBlock(token.keyword)) {
            ++depth;
            continue;
        }
        if (depth > 0) {
            if (token.keyword == Keyword::End) --depth;
            continue;
        }
        for (Keyword stop : stops) {
            if (token.keyword == stop) {
                Token found = token;
                tokens_.unget(std::move(token));
                return found;
            }
        }
    }
}

void Parser::directiveIf(const Token& directive, bool negate, bool byDefinition) {
    bool condition = byDefinition ? isDefined(directive) : parseCondition();
    if (negate) condition = !condition;
    for (;;) {
        if (condition) {
            controls_.push_back({Control::Kind::If, directive.location, tokens_.depth()});
            return;
        }
        const Token stop = skipToBranchEnd(directive, {Keyword::Elseif, Keyword::Else, Keyword::End});
        takeRaw();
        if (stop.keyword == Keyword::End) return;
        condition = stop.keyword == Keyword::Else || parseCondition();
    }
}

void Parser::directiveElse(const Token& directive) {
    // Reached while running a branch: the branch is done; skip the rest up to #end.
    if (controls_.empty() || (controls_.back().kind != Control::Kind::If && controls_.back().kind != Control::Kind::Switch))
        throw SceneError(directive.location, directive.text + " without a matching #if");
    if (controls_.back().kind == Control::Kind::Switch) return;  // #else after a case that ran: fall through
    skipToBranchEnd(directive, {Keyword::End});
    takeRaw();
    controls_.pop_back();
}

void Parser::directiveSwitch(const Token& directive) {
    Control control{Control::Kind::Switch, directive.location, tokens_.depth()};
    expect(TokenKind::LeftParen, "after #switch");
    control.switchValue = parseExpression();
    expect(TokenKind::RightParen, "to close the #switch value");
    const double value = control.switchValue.isFloat() ? control.switchValue.number() : 0.0;
    controls_.push_back(control);
    // Find the first case that matches; its body runs from here.
    for (;;) {
        const Token stop = skipToBranchEnd(directive, {Keyword::Case, Keyword::Range, Keyword::Else, Keyword::End});
        takeRaw();
        if (stop.keyword == Keyword::End) {
            controls_.pop_back();
            return;
        }
        bool matches = true;
        if (stop.keyword == Keyword::Case) {
            expect(TokenKind::LeftParen, "after #case");
            matches = std::abs(parseFloat() - value) < kCaseEpsilon;
            expect(TokenKind::RightParen, "to close the #case value");
        } else if (stop.keyword == Keyword::Range) {
            expect(TokenKind::LeftParen, "after #range");
            const double low = parseFloat();
            acceptComma();
            const double high = parseFloat();
            expect(TokenKind::RightParen, "to close the #range");
            matches = low <= value && value <= high;
        }
        if (matches) {
            controls_.back().caseMatched = true;
            return;
        }
    }
}

void Parser::directiveCase(const Token& directive) {
    // A later #case or #range reached while a case runs: no #break came, so execution falls through.
    if (controls_.empty() || controls_.back().kind != Control::Kind::Switch)
        throw SceneError(directive.location, directive.text + " outside #switch");
    expect(TokenKind::LeftParen, ("after " + directive.text).c_str());
    parseFloat();
    if (directive.keyword == Keyword::Range) {
        acceptComma();
        parseFloat();
    }
    expect(TokenKind::RightParen, ("to close the " + directive.text).c_str());
}

void Parser::directiveBreak(const Token& directive) {
    // Leaves the innermost #switch, loop or macro, closing any #if inside it on the way.
    for (;;) {
        if (controls_.empty()) throw SceneError(directive.location, "#break outside #switch, #while, #for or a macro");
        const Control::Kind kind = controls_.back().kind;
        skipToBranchEnd(directive, {Keyword::End});
        if (kind == Control::Kind::Macro) return directiveEnd(takeRaw());
        takeRaw();
        controls_.pop_back();
        if (kind != Control::Kind::If) return;
    }
}

// ---------------------------------------------------------------------------------------------------
// Loops

void Parser::directiveWhile(const Token& directive) {
    Control control{Control::Kind::While, directive.location, tokens_.depth()};
    control.loopStart = peekRaw().location;
    if (!parseCondition()) {
        skipToBranchEnd(directive, {Keyword::End});
        takeRaw();
        return;
    }
    controls_.push_back(control);
}

void Parser::directiveFor(const Token& directive) {
    Control control{Control::Kind::For, directive.location, tokens_.depth()};
    expect(TokenKind::LeftParen, "after #for");
    const Token variable = takeRaw();
    if (!variable.is(TokenKind::Identifier)) unexpected(variable, "the loop variable");
    expect(TokenKind::Comma, "after the loop variable");
    const double start = parseFloat();
    expect(TokenKind::Comma, "after the start value");
    control.loopEnd = parseFloat();
    if (accept(TokenKind::Comma)) control.loopStep = parseFloat();
    expect(TokenKind::RightParen, "to close #for");
    if (control.loopStep == 0) throw SceneError(directive.location, "#for step must not be zero");
    control.loopVariable = variable.text;
    Symbol symbol;
    symbol.value = Value(start);
    symbols_.declare(variable.text, std::move(symbol));
    const bool runs = control.loopStep > 0 ? start <= control.loopEnd : start >= control.loopEnd;
    if (!runs) {
        skipToBranchEnd(directive, {Keyword::End});
        takeRaw();
        return;
    }
    control.loopStart = peekRaw().location;
    controls_.push_back(control);
}

void Parser::directiveEnd(const Token& directive) {
    if (controls_.empty()) throw SceneError(directive.location, "#end without a matching #if, #while, #for, #switch or #macro");
    Control& control = controls_.back();
    switch (control.kind) {
    case Control::Kind::If:
    case Control::Kind::Switch: controls_.pop_back(); return;
    case Control::Kind::Macro:
        tokens_.popMacro();
        while (symbols_.depth() > control.scopeDepth) symbols_.closeScope();
        controls_.pop_back();
        return;
    case Control::Kind::While:
    case Control::Kind::For: break;
    }
    if (tokens_.depth() != control.streamDepth)
        throw SceneError(directive.location, "#end of a loop in another file than its start");
    if (++control.iterations > kMaxLoopIterations)
        throw SceneError(control.opened, "loop ran " + std::to_string(kMaxLoopIterations) +
                                             " times; it does not seem to end");
    if (control.kind == Control::Kind::For) {
        const SymbolSlot slot = symbols_.find(control.loopVariable);
        const double current = slot && slot->value && slot->value->isFloat() ? slot->value->number() : control.loopEnd;
        const double next = current + control.loopStep;
        // The variable keeps the first value past the end, as in POV-Ray.
        Symbol symbol;
        symbol.value = Value(next);
        symbols_.declare(control.loopVariable, std::move(symbol));
        const bool again = control.loopStep > 0 ? next <= control.loopEnd : next >= control.loopEnd;
        if (!again) {
            controls_.pop_back();
            return;
        }
        tokens_.seek(control.loopStart);
        return;
    }
    const Token opened{TokenKind::Directive, Keyword::While, control.opened, "#while", 0.0};
    tokens_.seek(control.loopStart);
    if (!parseCondition()) {
        controls_.pop_back();
        skipToBranchEnd(opened, {Keyword::End});
        takeRaw();
    }
}

// ---------------------------------------------------------------------------------------------------
// Macros

void Parser::directiveMacro(const Token& directive) {
    auto macro = std::make_shared<MacroDefinition>();
    const Token name = takeRaw();
    if (!name.is(TokenKind::Identifier)) {
        if (name.is(TokenKind::Keyword))
            throw SceneError(name.location, "'" + name.text + "' is a reserved word and cannot name a macro");
        unexpected(name, "the macro's name");
    }
    macro->name = name.text;
    macro->definedAt = directive.location;
    expect(TokenKind::LeftParen, "after the macro's name");
    while (!peekRaw().is(TokenKind::RightParen)) {
        MacroDefinition::Parameter parameter;
        const Token parameterName = takeRaw();
        if (!parameterName.is(TokenKind::Identifier)) unexpected(parameterName, "a parameter name");
        parameter.name = parameterName.text;
        macro->parameters.push_back(parameter);
        // POV-Ray does not insist on the commas: `M(optional A)` declares two parameters.
        if (peekRaw().is(TokenKind::Comma)) takeRaw();
    }
    takeRaw();
    macro->bodyStart = peekRaw().location;
    skipToBranchEnd(directive, {Keyword::End});
    takeRaw();
    Symbol symbol;
    symbol.macro = std::move(macro);
    symbols_.declare(name.text, std::move(symbol));
}

void Parser::invokeMacro(const Token& name, std::shared_ptr<const MacroDefinition> macro) {
    expect(TokenKind::LeftParen, ("to call macro '" + name.text + "'").c_str());
    std::vector<SymbolSlot> arguments;
    for (std::size_t i = 0; i < macro->parameters.size(); ++i) {
        const Token& next = peek();
        if (next.is(TokenKind::RightParen) || next.is(TokenKind::Comma)) {
            throw SceneError(next.location, "macro '" + name.text + "' takes " +
                                                std::to_string(macro->parameters.size()) +
                                                " arguments; no value given for '" + macro->parameters[i].name + "'");
        } else if (next.is(TokenKind::Identifier)) {
            // A plain identifier is passed by reference, so the macro can assign to it.
            Token identifier = takeRaw();
            const TokenKind after = peekRaw().kind;
            const SymbolSlot slot = symbols_.find(identifier.text);
            const bool isMacro = slot && slot->macro;
            if ((after == TokenKind::Comma || after == TokenKind::RightParen) && !isMacro) {
                if (slot) {
                    arguments.push_back(slot);
                } else {
                    symbols_.declare(identifier.text, Symbol{});
                    arguments.push_back(symbols_.find(identifier.text));
                }
            } else {
                tokens_.unget(std::move(identifier));
                arguments.push_back(std::make_shared<Symbol>(Symbol{parseRValue(), nullptr}));
            }
        } else {
            arguments.push_back(std::make_shared<Symbol>(Symbol{parseRValue(), nullptr}));
        }
        // The comma is optional, as POV-Ray's commas mostly are: `M(Object(...) -y, 0)` passes -y on.
        if (i + 1 < macro->parameters.size()) accept(TokenKind::Comma);
    }
    Token close = take();
    if (close.is(TokenKind::Comma)) close = take();  // the first argument too many is the one to point at
    if (!close.is(TokenKind::RightParen))
        throw SceneError(close.location, "macro '" + name.text + "' takes " + std::to_string(macro->parameters.size()) +
                                             " arguments; expected ')', found " + describe(close));
    Control control{Control::Kind::Macro, name.location, tokens_.depth()};
    control.scopeDepth = symbols_.depth();
    symbols_.openScope();
    for (std::size_t i = 0; i < arguments.size(); ++i) symbols_.bind(macro->parameters[i].name, arguments[i]);
    controls_.push_back(control);
    tokens_.pushMacro(macro->bodyStart);
}

// ---------------------------------------------------------------------------------------------------
// Messages and versions

void Parser::directiveMessage(const Token& directive) {
    const std::string text = parseString();
    // A diagnostic is one line: the message's own line breaks would split it.
    std::string line = text;
    while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.pop_back();
    switch (directive.keyword) {
    case Keyword::Warning: warn(directive.location, line); return;
    case Keyword::Error: throw SceneError(directive.location, line);
    default:
        if (options_.debugOutput) options_.debugOutput(text);
        return;
    }
}

void Parser::directiveDefault(const Token& directive) {
    expect(TokenKind::LeftBrace, "after #default");
    for (;;) {
        const Token& token = peek();
        if (token.is(Keyword::Texture)) parseTexture(defaultTexture_.edit());
        else if (token.is(Keyword::Pigment)) parsePigment(defaultTexture_.edit().pigment);
        else if (token.is(Keyword::Finish)) parseFinish(defaultTexture_.edit().finish);
        else if (token.is(Keyword::Normal))
            parseNormal(defaultTexture_.edit().normal.emplace(defaultTexture_->normal.value_or(Normal{})));
        else if (accept(TokenKind::RightBrace)) return;
        else reject(take(), "'texture', 'pigment', 'normal', 'finish' or '}' in " + directive.text);
    }
}

// ---------------------------------------------------------------------------------------------------
// File I/O. As POV-Ray restricts it by default, scenes read from their folder and the library paths
// and write only below the folder povtrace runs in.

void Parser::directiveFopen(const Token& directive) {
    const Token handle = takeRaw();
    if (!handle.is(TokenKind::Identifier)) unexpected(handle, "a file handle name after #fopen");
    const SourceLocation where = peek().location;
    const std::string name = parseString();
    const Token mode = take();
    OpenFile file;
    if (mode.is(Keyword::Read)) {
        file.path = tokens_.resolve(name);
        const auto loaded = file.path.empty() ? std::nullopt : tokens_.load(file.path, where);
        if (!loaded) throw SceneError(where, "cannot open '" + name + "' for reading");
        file.input = std::make_unique<Lexer>(tokens_.sources(), *loaded);
    } else if (mode.is(Keyword::Write) || mode.is(Keyword::Append)) {
        file.path = name;
        if (file.path.is_absolute() || name.find("..") != std::string::npos)
            throw SceneError(where, "writing '" + name + "' is not allowed: scenes may write only below the current folder");
        const auto openMode = mode.is(Keyword::Append) ? std::ios::app : std::ios::trunc;
        file.output = std::make_unique<std::ofstream>(file.path, std::ios::out | openMode);
        if (!*file.output) throw SceneError(where, "cannot open '" + name + "' for writing");
    } else {
        unexpected(mode, "read, write or append");
    }
    files_[handle.text] = std::move(file);
    Symbol symbol;
    symbol.value = Value(name);  // so that #ifdef (Handle) holds while the file is open
    symbols_.declare(handle.text, std::move(symbol));
    (void)directive;
}

void Parser::directiveFclose(const Token& directive) {
    const Token handle = takeRaw();
    if (!handle.is(TokenKind::Identifier)) unexpected(handle, "a file handle after " + directive.text);
    files_.erase(handle.text);
    symbols_.undefine(handle.text);
}

// #write (Handle, ITEM, ...): strings as they are, floats as %g, vectors as <x,y,z>.
void Parser::directiveWrite(const Token& directive) {
    expect(TokenKind::LeftParen, ("after " + directive.text).c_str());
    const Token handle = take();
    const auto found = files_.find(handle.text);
    if (found == files_.end() || !found->second.output)
        throw SceneError(handle.location, "'" + handle.text + "' is not a file open for writing");
    std::ofstream& out = *found->second.output;
    // The commas are optional, as POV-Ray reads them: #write (File Header).
    for (;;) {
        accept(TokenKind::Comma);
        if (peek().is(TokenKind::RightParen)) break;
        const Value item = parseExpression();
        char number[64];
        auto write = [&](double v) {
            std::snprintf(number, sizeof number, "%g", v);
            out << number;
        };
        switch (item.kind()) {
        case Value::Kind::String: out << item.string(); break;
        case Value::Kind::Float: write(item.number()); break;
        case Value::Kind::Vector:
        case Value::Kind::Color: {
            const VectorValue v = item.isColor() ? item.asVector(5) : item.vector();
            out << '<';
            for (int i = 0; i < v.size; ++i) {
                if (i) out << ',';
                write(v[i]);
            }
            out << '>';
            break;
        }
        default: throw SceneError(handle.location, "#write cannot write a " + item.kindName());
        }
    }
    expect(TokenKind::RightParen, ("to close " + directive.text).c_str());
}

// #read (Handle, Var, ...): each variable takes the next comma-separated float, vector or string.
// At the end of the file the handle becomes undefined, which is how scenes end their read loops.
void Parser::directiveRead(const Token& directive) {
    expect(TokenKind::LeftParen, ("after " + directive.text).c_str());
    const Token handle = take();
    const auto found = files_.find(handle.text);
    if (found == files_.end() || !found->second.input)
        throw SceneError(handle.location, "'" + handle.text + "' is not a file open for reading");
    Lexer& input = *found->second.input;
    std::optional<Token>& pending = found->second.pendingRead;
    auto next = [&]() {
        if (pending) {
            Token t = std::move(*pending);
            pending.reset();
            return t;
        }
        return input.next();
    };
    auto readNumber = [&](Token first) -> std::optional<double> {
        double sign = 1;
        while (first.is(TokenKind::Minus) || first.is(TokenKind::Plus)) {
            if (first.is(TokenKind::Minus)) sign = -sign;
            first = next();
        }
        if (!first.is(TokenKind::Number)) return std::nullopt;
        return sign * first.number;
    };
    for (;;) {
        accept(TokenKind::Comma);
        if (peek().is(TokenKind::RightParen)) break;
        const Token variable = takeRaw();
        if (!variable.is(TokenKind::Identifier)) unexpected(variable, "a variable to read into");
        Token first = next();
        if (first.is(TokenKind::Comma)) first = next();
        if (first.is(TokenKind::EndOfFile)) {
            files_.erase(handle.text);
            symbols_.undefine(handle.text);
            break;
        }
        Value value;
        if (first.is(TokenKind::String)) {
            value = Value(first.text);
        } else if (first.is(TokenKind::LeftAngle)) {
            VectorValue v;
            v.size = 0;
            for (;;) {
                const auto component = readNumber(next());
                if (!component || v.size == 5) throw SceneError(first.location, "malformed vector in the file");
                v[v.size++] = *component;
                const Token separator = next();
                if (separator.is(TokenKind::RightAngle)) break;
                if (!separator.is(TokenKind::Comma)) throw SceneError(separator.location, "malformed vector in the file");
            }
            value = Value(v);
        } else {
            const auto number = readNumber(first);
            if (!number) throw SceneError(first.location, "#read expects a float, vector or string here");
            value = Value(*number);
        }
        Symbol symbol;
        symbol.value = value;
        symbols_.declare(variable.text, std::move(symbol));
    }
    // POV-Ray looks ahead: once nothing is left, the file closes and its handle is undefined.
    if (files_.count(handle.text)) {
        Token after = next();
        if (after.is(TokenKind::Comma)) after = next();
        if (after.is(TokenKind::EndOfFile)) {
            files_.erase(handle.text);
            symbols_.undefine(handle.text);
        } else {
            found->second.pendingRead = std::move(after);
        }
    }
    expect(TokenKind::RightParen, ("to close " + directive.text).c_str());
}

void Parser::directiveVersion(const Token&) {
    scene_.languageVersion = parseFloat();
    versionGiven_ = true;
    acceptSemicolon();
}

}  // namespace povtrace
