// The object modifiers that concern the object's geometry and how it takes part in the picture:
// clipped_by, bounded_by, inverse, sturm, hierarchy, split_union, cutaway_textures, photons { },
// radiosity { } and interior_texture. parseObjectModifiers() hands them here; textures, interiors and
// transformations it reads itself.

#include "parser/parser.h"

#include "geometry/intersect.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace povtrace {

namespace {

bool setSturm(Shape& shape) {
    if (auto* s = std::get_if<Torus>(&shape)) return s->sturm = true;
    if (auto* s = std::get_if<Blob>(&shape)) return s->sturm = true;
    if (auto* s = std::get_if<Lathe>(&shape)) return s->sturm = true;
    if (auto* s = std::get_if<Prism>(&shape)) return s->sturm = true;
    if (auto* s = std::get_if<Sor>(&shape)) return s->sturm = true;
    if (auto* s = std::get_if<Polynomial>(&shape)) return s->sturm = true;
    return false;
}

bool setHierarchy(Shape& shape, bool on) {
    if (auto* s = std::get_if<Blob>(&shape)) return s->hierarchy = on, true;
    if (auto* s = std::get_if<Mesh>(&shape)) return s->hierarchy = on, true;
    if (auto* s = std::get_if<HeightField>(&shape)) return s->hierarchy = on, true;
    return false;
}

}  // namespace

bool Parser::parseGeometryModifier(SceneObject& object) {
    const Token& next = peek();
    if (!next.is(TokenKind::Keyword)) return false;
    const Keyword keyword = next.keyword;
    switch (keyword) {
    case Keyword::ClippedBy:
    case Keyword::BoundedBy: {
        const Token token = take();
        const bool clip = keyword == Keyword::ClippedBy;
        std::vector<SceneObject>& list = clip ? object.clippedBy : object.boundedBy;
        expect(TokenKind::LeftBrace, ("after '" + token.text + "'").c_str());
        // clipped_by { bounded_by } clips by the bounds given so far, and the other way round.
        if (accept(clip ? Keyword::BoundedBy : Keyword::ClippedBy)) {
            list = clip ? object.boundedBy : object.clippedBy;
        } else {
            if (!beginsObject(peek())) unexpected(peek(), "an object");
            std::vector<SceneObject> objects;
            while (beginsObject(peek())) objects.push_back(parseObject());
            // The object's own transformations so far do not move them; later ones will.
            const Transform undo = object.transform.inverted();
            for (SceneObject& child : objects) child.transform = child.transform.then(undo);
            list.insert(list.end(), objects.begin(), objects.end());
        }
        expect(TokenKind::RightBrace, ("to close " + token.text).c_str());
        if (clip && !std::all_of(list.begin(), list.end(), [](const SceneObject& o) { return renderable(o); }))
            notRendered(token.location, "clipped_by with shapes not drawn yet");
        return true;
    }
    case Keyword::Inverse: {
        // Like POV-Ray, each `inverse` turns the object inside out again.
        object.inverse = !object.inverse;
        take();
        return true;
    }
    case Keyword::Sturm: {
        const Token token = take();
        if (!setSturm(object.shape)) throw SceneError(token.location, "Keyword 'sturm' cannot be used with this object.");
        return true;
    }
    case Keyword::Hierarchy: {
        const Token token = take();
        const bool on = parseOptionalSwitch();
        if (!setHierarchy(object.shape, on))
            throw SceneError(token.location, "Keyword 'hierarchy' cannot be used with this object.");
        return true;
    }
    case Keyword::SplitUnion: {
        const Token token = take();
        const bool on = parseOptionalSwitch();
        auto* csg = std::get_if<Csg>(&object.shape);
        if (!csg || (csg->kind != CsgKind::Union && csg->kind != CsgKind::Merge))
            throw SceneError(token.location, "split_union found in non-union object.");
        csg->splitUnion = on;
        return true;
    }
    case Keyword::CutawayTextures: {
        const Token token = take();
        const auto* csg = std::get_if<Csg>(&object.shape);
        if (!csg || (csg->kind != CsgKind::Intersection && csg->kind != CsgKind::Difference))
            throw SceneError(token.location, "cutaway_textures can only be used with intersection and difference.");
        object.cutawayTextures = true;
        notRendered(token.location, "cutaway_textures");
        return true;
    }
    case Keyword::UvMapping: {
        take();
        object.uvMapping = true;
        return true;
    }
    case Keyword::Photons: parseObjectPhotons(object.photons); return true;
    case Keyword::Radiosity: {
        const Token token = take();
        expect(TokenKind::LeftBrace, "after 'radiosity'");
        while (accept(Keyword::Importance)) object.radiosityImportance = parseFloat();
        expect(TokenKind::RightBrace, "to close the radiosity block");
        notRendered(token.location, "object radiosity");
        return true;
    }
    default: return false;
    }
}

// photons { [target [SPACING]] [refraction B] [reflection B] [collect B] [pass_through [B]] }
void Parser::parseObjectPhotons(ObjectPhotons& photons) {
    const Token keyword = take();
    expect(TokenKind::LeftBrace, "after 'photons'");
    photons.given = true;
    for (;;) {
        if (accept(Keyword::Target)) {
            photons.target = true;
            if (beginsFloat(peekOperator())) photons.spacingMultiplier = parseFloat();
        } else if (accept(Keyword::Refraction)) photons.refraction = parseCondition();
        else if (accept(Keyword::Reflection)) photons.reflection = parseCondition();
        else if (accept(Keyword::Collect)) photons.collect = parseCondition();
        else if (accept(Keyword::PassThrough)) photons.passThrough = parseOptionalSwitch();
        else if (accept(TokenKind::RightBrace)) break;
        else reject(take(), "a photons item or '}'");
    }
    if (photons.passThrough && photons.refraction.value_or(false) && photons.target) {
        warn(keyword.location, "Cannot use pass_through with refraction & target. Turning off refraction.");
        photons.refraction = false;
    }
}

// POV-Ray folds some transformations into the shape instead of keeping a matrix: a plane always; a
// sphere's translate, rotate and uniform scale and a box's translate and scale while no matrix was
// needed before; CSG hands every transformation on to its children (their textures move with them).
// The arithmetic of a hit then matches POV-Ray's to the last bit, which decides which of two
// coinciding surfaces (a box standing on a plane) a ray meets first.
void Parser::placeShape(SceneObject& object, const Transform& step, Keyword kind) {
    const glm::dvec3 offset(step.matrix[3]);
    const glm::dvec3 factors(step.matrix[0][0], step.matrix[1][1], step.matrix[2][2]);
    bool folded = false;
    if (auto* csg = std::get_if<Csg>(&object.shape); csg && object.transform.isIdentity()) {
        for (SceneObject& child : csg->children) moveObject(child, step, kind);
        for (LightSource& light : csg->lights) transformLight(light, step);
        folded = true;
    } else if (auto* plane = std::get_if<Plane>(&object.shape); plane && object.transform.isIdentity()) {
        if (kind == Keyword::Translate) {
            plane->distance += glm::dot(plane->normal, offset);
        } else if (kind == Keyword::Rotate) {
            plane->normal = step.direction(plane->normal);
        } else {
            const glm::dvec3 onPlane = step.point(plane->distance * plane->normal);
            const glm::dvec3 normal = step.normal(plane->normal);
            const double length = glm::length(normal);
            plane->normal = normal / length;
            plane->distance = kind == Keyword::Scale ? plane->distance / length : glm::dot(plane->normal, onPlane);
        }
        folded = true;
    } else if (auto* sphere = std::get_if<Sphere>(&object.shape);
               sphere && object.transform.isIdentity() && !object.uvMapping) {
        // (A uv-mapped sphere keeps its transformations: its longitude and latitude turn with it.)
        if (kind == Keyword::Translate) {
            sphere->center += offset;
            folded = true;
        } else if (kind == Keyword::Rotate) {
            sphere->center = step.point(sphere->center);
            folded = true;
        } else if (kind == Keyword::Scale && factors.x == factors.y && factors.x == factors.z) {
            sphere->center *= factors.x;
            sphere->radius *= std::fabs(factors.x);
            folded = true;
        }
    } else if (auto* box = std::get_if<Box>(&object.shape); box && object.transform.isIdentity()) {
        if (kind == Keyword::Translate) {
            box->minimum += offset;
            box->maximum += offset;
            folded = true;
        } else if (kind == Keyword::Scale) {
            box->minimum *= factors;
            box->maximum *= factors;
            for (int axis = 0; axis < 3; ++axis)
                if (box->minimum[axis] > box->maximum[axis]) std::swap(box->minimum[axis], box->maximum[axis]);
            folded = true;
        }
    } else if (auto* patch = std::get_if<BicubicPatch>(&object.shape); patch && object.transform.isIdentity()) {
        // POV-Ray moves a patch's control points, so its flatness is measured as the patch is drawn.
        for (glm::dvec3& point : patch->points) point = step.point(point);
        folded = true;
    }
    if (!folded) {
        object.transform = object.transform.then(step);
        return;
    }
    // What clips or bounds the object lives in its space: it moves with the folded shape.
    for (SceneObject& clip : object.clippedBy) placeShape(clip, step, kind);
    for (SceneObject& bound : object.boundedBy) placeShape(bound, step, kind);
}

}  // namespace povtrace
