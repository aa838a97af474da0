#include "parser/value.h"

#include "parser/declared.h"

#include <algorithm>
#include <stdexcept>

// POV-Ray's promotions, as povray 3.7.0 shows them (each checked with vstr(5, ..., ",", 0, 1)):
//   - a float is a vector or colour with every component that value: `color 0.5` has filter 0.5 and
//     transmit 0.5 too, and in `<0,0> + 5` the 5 becomes <5,5>;
//   - a shorter vector is padded with zeros: <1,2> + <0,0,5> is <1,2,5>, and `color <1,2,3>` has filter
//     and transmit 0;
//   - a vector of 4 or 5 components fills a colour's channels in order: `color <1,2,3,4>` has filter 4;
//   - the sum of two terms has as many components as the longer one (<1,2,3,4> + <1,2> is <2,4,3,4>).
// POV-Ray refuses a colour or a 4- or 5-component vector where a 3-d vector is expected ("Vector expected
// but color expression found"); that check is the caller's, asVector truncates.

namespace povtrace {

VectorValue Value::asVector(int size) const {
    VectorValue result;
    result.size = size;
    switch (kind()) {
    case Kind::Float: std::fill_n(result.components.begin(), size, number()); break;
    case Kind::Vector: {
        const VectorValue& v = vector();
        std::copy_n(v.components.begin(), std::min(size, v.size), result.components.begin());
        break;
    }
    case Kind::Color: std::copy_n(color().channels.begin(), size, result.components.begin()); break;
    default: throw std::logic_error("Value::asVector on a " + kindName());
    }
    return result;
}

ColorValue Value::asColor() const {
    switch (kind()) {
    case Kind::Float: {
        ColorValue result;
        result.channels.fill(number());
        return result;
    }
    case Kind::Vector: {
        ColorValue result;
        const VectorValue& v = vector();
        std::copy_n(v.components.begin(), v.size, result.channels.begin());
        return result;
    }
    case Kind::Color: return color();
    default: throw std::logic_error("Value::asColor on a " + kindName());
    }
}

std::string Value::kindName() const {
    switch (kind()) {
    case Kind::Float: return "float";
    case Kind::Vector: return "vector";
    case Kind::Color: return "color";
    case Kind::String: return "string";
    case Kind::Array: return "array";
    case Kind::Thing: return thing() ? thing()->kindName() : "declared item";
    }
    return "value";
}

}  // namespace povtrace
