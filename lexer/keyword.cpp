#include "lexer/keyword.h"

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>

namespace povtrace {

namespace {

// keywords.def is sorted by spelling, so the enumerators are too: kSpellings[k - 1] spells Keyword k.
constexpr std::array kSpellings{
#define POVTRACE_KEYWORD(enumerator, spelling) std::string_view(spelling),
#include "lexer/keywords.def"
#undef POVTRACE_KEYWORD
};

static_assert(kSpellings.size() + 1 == static_cast<std::size_t>(Keyword::Count));
static_assert(std::is_sorted(kSpellings.begin(), kSpellings.end()),
              "keywords.def must be sorted by spelling");
static_assert(std::adjacent_find(kSpellings.begin(), kSpellings.end()) == kSpellings.end(),
              "keywords.def lists a spelling twice");

// The lexer looks up every word it reads, identifiers included, so the lookup is a hash table (open
// addressing, a quarter full) instead of a search. Each slot holds a Keyword's value, 0 when empty.
constexpr std::size_t kSlotCount = 2048;
static_assert(kSlotCount >= 4 * kSpellings.size());

constexpr std::uint32_t spellingHash(std::string_view word) {
    std::uint32_t hash = 2166136261u;  // FNV-1a
    for (const char c : word) hash = (hash ^ static_cast<unsigned char>(c)) * 16777619u;
    return hash;
}

constexpr std::array<std::uint16_t, kSlotCount> kSlots = [] {
    std::array<std::uint16_t, kSlotCount> slots{};
    for (std::size_t i = 0; i < kSpellings.size(); ++i) {
        std::size_t slot = spellingHash(kSpellings[i]) & (kSlotCount - 1);
        while (slots[slot] != 0) slot = (slot + 1) & (kSlotCount - 1);
        slots[slot] = static_cast<std::uint16_t>(i + 1);
    }
    return slots;
}();

}  // namespace

std::optional<Keyword> lookupKeyword(std::string_view word) {
    std::size_t slot = spellingHash(word) & (kSlotCount - 1);
    while (const std::uint16_t entry = kSlots[slot]) {
        if (kSpellings[entry - 1] == word) return static_cast<Keyword>(entry);
        slot = (slot + 1) & (kSlotCount - 1);
    }
    return std::nullopt;
}

std::string_view keywordName(Keyword keyword) {
    const auto index = static_cast<std::size_t>(keyword);
    if (index == 0 || index > kSpellings.size()) return {};
    return kSpellings[index - 1];
}

}  // namespace povtrace
