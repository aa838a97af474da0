#pragma once
// Every reserved word of POV-Ray 3.7, generated from the table in keywords.def.

#include <cstdint>
#include <optional>
#include <string_view>

namespace povtrace {

enum class Keyword : std::uint16_t {
    None,
#define POVTRACE_KEYWORD(enumerator, spelling) enumerator,
#include "lexer/keywords.def"
#undef POVTRACE_KEYWORD
    Count
};

// The reserved word spelled exactly `word` (POV-Ray is case-sensitive), if there is one.
std::optional<Keyword> lookupKeyword(std::string_view word);
std::string_view keywordName(Keyword keyword);

}  // namespace povtrace
