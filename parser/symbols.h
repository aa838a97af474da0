#pragma once
// Identifiers and their scopes, as POV-Ray keeps them. There is one global scope; each included
// file and each macro call opens a local one, closed when the file or call ends.
//   #local X = ...    sets X in the innermost scope;
//   #declare X = ...  sets the X that is visible, wherever it lives, or makes a global one.
// A macro parameter passed a plain identifier shares that identifier's slot (by reference), so a
// #declare of the parameter inside the macro changes the caller's variable.

#include "lexer/source.h"
#include "parser/value.h"

#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <variant>
#include <vector>

namespace povtrace {

struct MacroDefinition {
    struct Parameter {
        std::string name;  // POV-Ray 3.7 has no optional parameters: every call gives every one
    };
    std::string name;
    std::vector<Parameter> parameters;
    SourceLocation definedAt;  // the '#macro' directive
    SourceLocation bodyStart;  // the first token after the parameter list
};

// What an identifier names: a value (perhaps not yet set, for an out-parameter) or a macro.
struct Symbol {
    std::optional<Value> value;
    std::shared_ptr<const MacroDefinition> macro;

    bool defined() const { return value.has_value() || macro != nullptr; }
};

using SymbolSlot = std::shared_ptr<Symbol>;

class SymbolTable {
public:
    SymbolTable() { openScope(); }

    // The visible slot for `name`, innermost scope first; nullptr if none.
    SymbolSlot find(const std::string& name) const {
        const Binding* binding = visible(name);
        return binding ? binding->slot : nullptr;
    }
    const Symbol* lookup(const std::string& name) const {
        const Binding* binding = visible(name);
        return binding && binding->slot->defined() ? binding->slot.get() : nullptr;
    }

    void declare(const std::string& name, Symbol symbol);  // #declare
    // A scope, as long as it stays open: a later scope at the same depth is another one.
    struct ScopeId {
        std::size_t depth = 0;
        unsigned long serial = 0;
    };
    ScopeId currentScope() const { return {scopes_.size(), scopes_.back().serial}; }
    // #local, in `scope`: the one open when the directive began, which the value's macro calls may
    // have left by the time it ends (`#local V = Macro()` reads the macro's ';'). If that scope has
    // closed meanwhile (an include file's last `#local X = Value` ends with the file), the symbol goes
    // with it, as in POV-Ray.
    void local(const std::string& name, Symbol symbol, ScopeId scope);
    // Binds `name` in the innermost scope to an existing slot (a by-reference macro parameter).
    void bind(const std::string& name, SymbolSlot slot);
    // Removes the visible definition of `name`; false if there was none.
    bool undefine(const std::string& name);

    void openScope() {
        scopes_.push_back({{}, ++serials_});
        ++generation_;
    }
    void closeScope();
    std::size_t depth() const { return scopes_.size(); }
    // Changes whenever what a name finds may have changed (a declaration, a scope opened or closed),
    // so that a caller can keep what it found meanwhile.
    unsigned long generation() const { return generation_; }

    // Every visible name, for "did you mean" suggestions.
    std::vector<std::string> visibleNames() const;

private:
    // One table for all scopes: each name maps to its bindings, outermost scope first, so that finding
    // the visible one is a single hash lookup however deep macro calls and include files nest.
    struct Binding {
        std::size_t depth;  // of the scope it lives in, 1 for the global one
        SymbolSlot slot;
    };
    using Bindings = std::vector<Binding>;
    const Binding* visible(const std::string& name) const {
        const auto found = names_.find(name);
        return found == names_.end() || found->second.empty() ? nullptr : &found->second.back();
    }
    // The binding of `name` in the scope at `depth`, made (empty) if there is none.
    SymbolSlot& bindingAt(const std::string& name, std::size_t depth);

    struct Scope {
        // The names bound in this scope, to unbind when it closes. Entries of names_ are never erased,
        // so these stay valid; one may be listed twice, or no longer bound here after an #undef.
        std::vector<Bindings*> bound;
        unsigned long serial = 0;
    };
    std::unordered_map<std::string, Bindings> names_;
    std::vector<Scope> scopes_;
    unsigned long serials_ = 0;
    unsigned long generation_ = 0;
};

// The visible name closest to `name` by edit distance, if one is close enough to be a likely typo.
std::optional<std::string> closestName(const std::string& name, const std::vector<std::string>& candidates);

}  // namespace povtrace
