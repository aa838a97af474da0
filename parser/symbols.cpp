#include "parser/symbols.h"

#include <algorithm>
#include <iterator>

namespace povtrace {

SymbolSlot& SymbolTable::bindingAt(const std::string& name, std::size_t depth) {
    Bindings& bindings = names_[name];
    auto at = bindings.end();
    while (at != bindings.begin() && std::prev(at)->depth >= depth) --at;
    if (at != bindings.end() && at->depth == depth) return at->slot;
    scopes_[depth - 1].bound.push_back(&bindings);
    return bindings.insert(at, Binding{depth, nullptr})->slot;
}

void SymbolTable::declare(const std::string& name, Symbol symbol) {
    ++generation_;
    if (const Binding* binding = visible(name)) {
        *binding->slot = std::move(symbol);
        return;
    }
    bindingAt(name, 1) = std::make_shared<Symbol>(std::move(symbol));
}

void SymbolTable::local(const std::string& name, Symbol symbol, ScopeId id) {
    ++generation_;
    if (id.depth < 1 || id.depth > scopes_.size() || scopes_[id.depth - 1].serial != id.serial) return;
    SymbolSlot& slot = bindingAt(name, id.depth);
    if (slot) *slot = std::move(symbol);
    else slot = std::make_shared<Symbol>(std::move(symbol));
}

void SymbolTable::bind(const std::string& name, SymbolSlot slot) {
    ++generation_;
    bindingAt(name, scopes_.size()) = std::move(slot);
}

bool SymbolTable::undefine(const std::string& name) {
    ++generation_;
    const auto found = names_.find(name);
    if (found == names_.end() || found->second.empty()) return false;
    const bool wasDefined = found->second.back().slot->defined();
    found->second.pop_back();
    return wasDefined;
}

void SymbolTable::closeScope() {
    ++generation_;
    if (scopes_.size() <= 1) return;
    // Deeper scopes are closed already, so what this one binds is last in each list.
    const std::size_t depth = scopes_.size();
    for (Bindings* bindings : scopes_.back().bound)
        if (!bindings->empty() && bindings->back().depth == depth) bindings->pop_back();
    scopes_.pop_back();
}

std::vector<std::string> SymbolTable::visibleNames() const {
    std::vector<std::string> names;
    for (const auto& [name, bindings] : names_)
        for (const Binding& binding : bindings)
            if (binding.slot->defined()) names.push_back(name);
    return names;
}

namespace {

std::size_t editDistance(const std::string& a, const std::string& b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t above = row[j];
            const std::size_t substitution = diagonal + (a[i - 1] == b[j - 1] ? 0 : 1);
            row[j] = std::min({above + 1, row[j - 1] + 1, substitution});
            diagonal = above;
        }
    }
    return row[b.size()];
}

}  // namespace

std::optional<std::string> closestName(const std::string& name, const std::vector<std::string>& candidates) {
    std::optional<std::string> best;
    std::size_t bestDistance = std::max<std::size_t>(2, name.size() / 3) + 1;
    for (const auto& candidate : candidates) {
        const std::size_t distance = editDistance(name, candidate);
        if (distance < bestDistance || (distance == bestDistance && best && candidate < *best)) {
            if (distance < bestDistance) bestDistance = distance;
            best = candidate;
        }
    }
    return best;
}

}  // namespace povtrace
