#pragma once
// Finding where a pattern's value falls in a blend map, as POV-Ray's Search_Blend_Map does: the entry
// at or after the value and the one before it, equal when the value sits on an entry or past an end.

#include <cstddef>
#include <utility>

namespace povtrace {

// POV-Ray keeps map values in single precision: an entry at 0.3 sits at float(0.3).
inline double entryValue(double value) { return double(float(value)); }

template <typename Entries>
std::pair<std::size_t, std::size_t> blendNeighbours(const Entries& entries, double value) {
    const std::size_t last = entries.size() - 1;
    if (value >= entryValue(entries[last].value)) return {last, last};
    std::size_t previous = 0, current = 0;
    while (value > entryValue(entries[current].value)) previous = current++;
    if (value == entryValue(entries[current].value)) previous = current;
    return {previous, current};
}

// How far `value` lies from the previous entry towards the current one, 0 to 1.
template <typename Entries>
double blendFraction(const Entries& entries, std::pair<std::size_t, std::size_t> neighbours, double value) {
    const double from = entryValue(entries[neighbours.first].value);
    const double to = entryValue(entries[neighbours.second].value);
    return (value - from) / (to - from);
}

}  // namespace povtrace
