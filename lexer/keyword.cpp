#include "lexer/keyword.h"

#include <algorithm>
#include <array>
#include <cstddef>

namespace povtrace {

namespace {

// keywords.def is sorted by spelling, so the enumerators are too: kSpellings[k - 1] spells Keyword k, and a
// binary search over the spellings finds the enumerator directly.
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

}  // namespace

std::optional<Keyword> lookupKeyword(std::string_view word) {
    const auto found = std::lower_bound(kSpellings.begin(), kSpellings.end(), word);
    if (found == kSpellings.end() || *found != word) return std::nullopt;
    return static_cast<Keyword>(found - kSpellings.begin() + 1);
}

std::string_view keywordName(Keyword keyword) {
    const auto index = static_cast<std::size_t>(keyword);
    if (index == 0 || index > kSpellings.size()) return {};
    return kSpellings[index - 1];
}

}  // namespace povtrace
