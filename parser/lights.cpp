// light_source { <position>, COLOR [LIGHT_MODIFIERS...] } — POV-Ray 3.7's rule, item by item.

#include "parser/parser.h"

#include <glm/geometric.hpp>

#include <cmath>

namespace povtrace {

LightSource Parser::parseLightSource() {
    take();
    expect(TokenKind::LeftBrace, "after 'light_source'");
    LightSource light;
    bool copied = false;  // light_source { Lamp ... }: a declared light, then modifiers
    if (peek().is(TokenKind::Identifier)) {
        const Symbol* symbol = symbols_.lookup(peek().text);
        if (symbol && symbol->value && symbol->value->kind() == Value::Kind::Thing) {
            if (const auto* base = std::get_if<LightSource>(&symbol->value->thing()->thing)) {
                take();
                light = *base;
                copied = true;
            }
        }
    }
    if (!copied) {
        light.position = parseVector();
        acceptComma();
        light.color = parseColor();
    }
    // Items act in the order written: a transformation moves what is set so far (point_at after a
    // translate stays where it is written).
    SourceLocation end;
    for (;;) {
        Transform transform;
        if (parseTransformItem(transform)) {
            transformLight(light, transform);
            continue;
        }
        const Token token = take();
        if (token.is(TokenKind::RightBrace)) {
            end = token.location;
            break;
        }
        const bool aimed = light.kind != LightKind::Point;
        auto onlyAimed = [&](const char* item) {
            // POV-Ray reads nothing after such an item and says so; the value that follows is then a
            // syntax error, as it is there.
            if (!aimed) warn(token.location, std::string("'") + item + "' cannot be used with a standard light source");
            return aimed;
        };
        switch (token.kind == TokenKind::Keyword ? token.keyword : Keyword::None) {
        case Keyword::Shadowless: light.shadowless = true; break;
        case Keyword::Parallel: light.parallel = true; break;
        case Keyword::Spotlight:
            light.kind = LightKind::Spotlight;
            light.radius = 30;
            light.falloff = 45;
            light.tightness = 0;
            break;
        case Keyword::Cylinder:
            light.kind = LightKind::Cylinder;
            light.radius = 0.75;
            light.falloff = 1;
            light.tightness = 0;
            light.parallel = true;
            break;
        case Keyword::PointAt:
            if (aimed || light.parallel) light.pointAt = parseVector();
            else warn(token.location, "'point_at' cannot be used with a standard light source");
            break;
        case Keyword::Radius: if (onlyAimed("radius")) light.radius = parseFloat(); break;
        case Keyword::Falloff: if (onlyAimed("falloff")) light.falloff = parseFloat(); break;
        case Keyword::Tightness: if (onlyAimed("tightness")) light.tightness = parseFloat(); break;
        case Keyword::FadeDistance: light.fadeDistance = parseFloat(); break;
        case Keyword::FadePower: light.fadePower = parseFloat(); break;
        case Keyword::AreaLight: {
            light.hasAreaLight = true;
            light.area.axis1 = parseVector();
            acceptComma();
            light.area.axis2 = parseVector();
            acceptComma();
            const Token first = peek();
            light.area.size1 = int(parseFloat());
            if (light.area.size1 == 0) throw SceneError(first.location, "area size must be greater than zero");
            acceptComma();
            const Token second = peek();
            light.area.size2 = int(parseFloat());
            if (light.area.size2 == 0) throw SceneError(second.location, "area size must be greater than zero");
            break;
        }
        case Keyword::Jitter: light.area.jitter = true; break;
        case Keyword::Orient:
            light.area.orient = true;
            if (!light.hasAreaLight) warn(token.location, "orient only affects area_light");
            break;
        case Keyword::Circular:
            light.area.circular = true;
            if (!light.hasAreaLight) warn(token.location, "circular only affects area_light");
            break;
        case Keyword::AreaIllumination:
            light.area.fullIllumination = beginsFloat(peekOperator()) ? parseFloat() > 0 : true;
            if (!light.hasAreaLight) warn(token.location, "area_illumination only affects area_light");
            break;
        case Keyword::Adaptive: light.area.adaptive = int(parseFloat()); break;
        case Keyword::MediaAttenuation:
            light.mediaAttenuation = beginsFloat(peekOperator()) ? parseFloat() > 0 : true;
            break;
        case Keyword::MediaInteraction:
            light.mediaInteraction = beginsFloat(peekOperator()) ? parseFloat() > 0 : true;
            break;
        case Keyword::Photons: parseLightPhotons(light.photons); break;
        case Keyword::LooksLike:
        case Keyword::ProjectedThrough: {
            auto& attached = token.is(Keyword::LooksLike) ? light.looksLike : light.projectedThrough;
            if (attached) throw SceneError(token.location, "only one " + token.text + " allowed per light_source");
            expect(TokenKind::LeftBrace, ("after '" + token.text + "'").c_str());
            if (!beginsObjectOrName(peek())) unexpected(peek(), "an object");
            SceneObject object = parseObjectOrName();
            // looks_like's object is made around the origin and goes where the light is.
            if (token.is(Keyword::LooksLike))
                object.transform = object.transform.then(Transform::translation(light.position));
            parseObjectModifiers(object);  // up to the block's '}'
            if (token.is(Keyword::LooksLike)) object.noShadow = true;
            attached = std::make_shared<const SceneObject>(std::move(object));
            break;
        }
        default: reject(token, "a light_source item or '}'");
        }
        // The renderer draws the rest.
        switch (token.keyword) {
        case Keyword::AreaIllumination:
            notRendered(token.location, "light_source " + token.text);
            break;
        default: break;
        }
    }
    if (light.area.circular && light.hasAreaLight && (light.area.size1 <= 1 || light.area.size2 <= 1))
        throw SceneError(end, "a circular area light must have more than 1 point per axis");
    return light;
}

// photons { [refraction B] [reflection B] [area_light] } inside a light_source.
void Parser::parseLightPhotons(LightPhotons& photons) {
    expect(TokenKind::LeftBrace, "after 'photons'");
    for (;;) {
        const Token token = take();
        if (token.is(TokenKind::RightBrace)) return;
        switch (token.kind == TokenKind::Keyword ? token.keyword : Keyword::None) {
        case Keyword::Refraction: photons.refraction = int(parseFloat()) != 0; break;
        case Keyword::Reflection: photons.reflection = int(parseFloat()) != 0; break;
        case Keyword::AreaLight:
            photons.areaLight = true;
            notRendered(token.location, "light_source photons area_light");  // photons shot from the light's centre only
            break;
        default: reject(token, "'refraction', 'reflection', 'area_light' or '}'");
        }
    }
}

}  // namespace povtrace
