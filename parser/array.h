#pragma once
// SDL arrays: `array[4]`, `array[2][3] { {...}, {...} }`. Elements start out undefined, and reading one
// before it is set is an error, as in POV-Ray.

#include "parser/value.h"

#include <optional>
#include <vector>

namespace povtrace {

struct ArrayValue {
    std::vector<int> dimensions;             // sizes, outermost first
    std::vector<std::optional<Value>> elements;  // row-major
    // POV-Ray 3.7 arrays hold one kind of value: the kind of the first element set.
    std::optional<Value::Kind> elementKind;

    explicit ArrayValue(std::vector<int> sizes) : dimensions(std::move(sizes)) {
        std::size_t count = 1;
        for (int size : dimensions) count *= std::size_t(size);
        elements.resize(count);
    }
};

}  // namespace povtrace
