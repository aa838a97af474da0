#include "parser/symbols.h"

#include <algorithm>

namespace povtrace {

SymbolSlot SymbolTable::find(const std::string& name) const {
    for (auto scope = scopes_.rbegin(); scope != scopes_.rend(); ++scope) {
        const auto found = scope->names.find(name);
        if (found != scope->names.end()) return found->second;
    }
    return nullptr;
}

void SymbolTable::declare(const std::string& name, Symbol symbol) {
    if (const SymbolSlot slot = find(name)) {
        *slot = std::move(symbol);
        return;
    }
    scopes_.front().names[name] = std::make_shared<Symbol>(std::move(symbol));
}

void SymbolTable::local(const std::string& name, Symbol symbol, ScopeId id) {
    if (id.depth < 1 || id.depth > scopes_.size() || scopes_[id.depth - 1].serial != id.serial) return;
    auto& names = scopes_[id.depth - 1].names;
    const auto found = names.find(name);
    if (found != names.end()) *found->second = std::move(symbol);
    else names[name] = std::make_shared<Symbol>(std::move(symbol));
}

void SymbolTable::bind(const std::string& name, SymbolSlot slot) { scopes_.back().names[name] = std::move(slot); }

bool SymbolTable::undefine(const std::string& name) {
    for (auto scope = scopes_.rbegin(); scope != scopes_.rend(); ++scope) {
        const auto found = scope->names.find(name);
        if (found != scope->names.end()) {
            const bool wasDefined = found->second->defined();
            scope->names.erase(found);
            return wasDefined;
        }
    }
    return false;
}

std::vector<std::string> SymbolTable::visibleNames() const {
    std::vector<std::string> names;
    for (const auto& scope : scopes_)
        for (const auto& [name, slot] : scope.names)
            if (slot->defined()) names.push_back(name);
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
