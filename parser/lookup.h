#pragma once
// What a declared identifier holds, by type: `declared<Camera>(symbol)` is the camera an identifier
// names, or nullptr when it names something else.

#include "parser/declared.h"
#include "parser/symbols.h"
#include "parser/value.h"

#include <variant>

namespace povtrace {

template <typename T>
const T* declared(const Value& value) {
    if (value.kind() != Value::Kind::Thing) return nullptr;
    return std::get_if<T>(&value.thing()->thing);
}

template <typename T>
const T* declared(const Symbol* symbol) {
    if (!symbol || !symbol->value) return nullptr;
    return declared<T>(*symbol->value);
}

}  // namespace povtrace
