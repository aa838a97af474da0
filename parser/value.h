#pragma once
// What an SDL expression evaluates to, and what an identifier can name.
//
// Numbers, vectors (2 to 5 components), colours (red, green, blue, filter, transmit) and strings are
// values proper. POV-Ray promotes where the context asks: a float becomes <f,f,f> where a vector is
// expected, a vector becomes a colour with no filter or transmit. Scene things that `#declare` can
// name (objects, textures, pigments, ...) are held by shared pointer: declaring one costs nothing,
// and each use copies it where it is modified.

#include "scene/color.h"

#include <glm/vec3.hpp>

#include <array>
#include <memory>
#include <string>
#include <variant>
#include <vector>

namespace povtrace {

// A vector of 2 to 5 components (uv vectors, 3-d vectors, 4-d and 5-d vectors for colours).
struct VectorValue {
    std::array<double, 5> components{};
    int size = 3;

    double operator[](int i) const { return components[i]; }
    double& operator[](int i) { return components[i]; }
    glm::dvec3 xyz() const { return {components[0], components[1], components[2]}; }
    static VectorValue of(glm::dvec3 v) { return {{v.x, v.y, v.z, 0, 0}, 3}; }
};

struct ColorValue {
    std::array<double, 5> channels{};  // red, green, blue, filter, transmit

    Color toColor() const { return {{channels[0], channels[1], channels[2]}, channels[3], channels[4]}; }
    static ColorValue of(const Color& c) { return {{c.rgb.r, c.rgb.g, c.rgb.b, c.filter, c.transmit}}; }
};

struct ArrayValue;       // parser/array.h
struct DeclaredThing;    // parser/declared.h: objects, textures, pigments, ... as #declare holds them

class Value {
public:
    enum class Kind { Float, Vector, Color, String, Array, Thing };

    Value() : payload_(0.0) {}
    Value(double number) : payload_(number) {}
    Value(VectorValue vector) : payload_(vector) {}
    Value(ColorValue color) : payload_(color) {}
    Value(std::string text) : payload_(std::move(text)) {}
    Value(std::shared_ptr<ArrayValue> array) : payload_(std::move(array)) {}
    Value(std::shared_ptr<const DeclaredThing> thing) : payload_(std::move(thing)) {}

    Kind kind() const { return Kind(payload_.index()); }
    bool isFloat() const { return kind() == Kind::Float; }
    bool isVector() const { return kind() == Kind::Vector; }
    bool isColor() const { return kind() == Kind::Color; }
    bool isString() const { return kind() == Kind::String; }
    bool isNumeric() const { return isFloat() || isVector() || isColor(); }

    double number() const { return std::get<double>(payload_); }
    const VectorValue& vector() const { return std::get<VectorValue>(payload_); }
    const ColorValue& color() const { return std::get<ColorValue>(payload_); }
    const std::string& string() const { return std::get<std::string>(payload_); }
    const std::shared_ptr<ArrayValue>& array() const { return std::get<std::shared_ptr<ArrayValue>>(payload_); }
    const std::shared_ptr<const DeclaredThing>& thing() const {
        return std::get<std::shared_ptr<const DeclaredThing>>(payload_);
    }

    // The numeric value as `size` components, promoting as POV-Ray does: a float fills every
    // component, a shorter vector is padded with zeros. Only for numeric values.
    VectorValue asVector(int size = 3) const;
    // A float f is <f,f,f,f,f>; a vector of n components fills the first n channels.
    ColorValue asColor() const;

    // "float", "vector", "color", "string", "array", or what the thing is ("object", "texture"...).
    std::string kindName() const;

private:
    std::variant<double, VectorValue, ColorValue, std::string, std::shared_ptr<ArrayValue>,
                 std::shared_ptr<const DeclaredThing>>
        payload_;
};

}  // namespace povtrace
