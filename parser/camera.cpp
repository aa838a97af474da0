// camera { [CAMERA_TYPE] [CAMERA_ITEMS...] } — POV-Ray 3.7's rule.

#include "parser/lookup.h"
#include "parser/parser.h"

#include <glm/geometric.hpp>

#include <cmath>
#include <optional>

namespace povtrace {

namespace {

constexpr double kEpsilon = 1e-10;  // POV-Ray's EPSILON

// The projection a camera-type keyword names, or nullopt.
std::optional<Projection> projectionOf(Keyword keyword) {
    switch (keyword) {
    case Keyword::Perspective: return Projection::Perspective;
    case Keyword::Orthographic: return Projection::Orthographic;
    case Keyword::Fisheye: return Projection::Fisheye;
    case Keyword::UltraWideAngle: return Projection::UltraWideAngle;
    case Keyword::Omnimax: return Projection::Omnimax;
    case Keyword::Panoramic: return Projection::Panoramic;
    case Keyword::Cylinder: return Projection::Cylinder;
    case Keyword::Spherical: return Projection::Spherical;
    case Keyword::MeshCamera: return Projection::MeshCamera;
    default: return std::nullopt;
    }
}

bool isFlat(Projection projection) {
    return projection == Projection::Perspective || projection == Projection::Orthographic;
}

}  // namespace

void Parser::parseCamera() {
    const SourceLocation start = take().location;
    expect(TokenKind::LeftBrace, "after 'camera'");
    Camera& camera = scene_.camera;
    // A declared camera is taken as it is: POV-Ray 3.7 lets only transformations follow its name.
    bool copied = false;
    if (peek().is(TokenKind::Identifier)) {
        const Token name = take();
        const Camera* base = declared<Camera>(symbols_.lookup(name.text));
        if (!base) throw SceneError(name.location, "'" + name.text + "' is not a camera");
        camera = *base;
        copied = true;
    }
    // POV-Ray 3.5 and later apply camera items in a fixed order, whatever order the scene writes them in:
    // right, direction, angle, up, sky, location, then look_at.
    std::optional<double> angle;
    std::optional<glm::dvec3> lookAt;
    bool hadUp = false, hadRight = false;
    Transform transform;
    for (;;) {
        if (parseTransformItem(transform)) continue;
        const Token token = take();
        if (token.is(TokenKind::RightBrace)) break;
        if (copied) unexpected(token, "a transformation or '}' after a declared camera");
        const Keyword item = token.kind == TokenKind::Keyword ? token.keyword : Keyword::None;
        if (const auto projection = projectionOf(item)) {
            camera.projection = *projection;
            if (item == Keyword::Cylinder) {
                const Token where = peek();
                camera.cylinderType = int(parseFloat());
                if (camera.cylinderType < 1 || camera.cylinderType > 4)
                    throw SceneError(where.location, "the cylinder camera's type must be 1, 2, 3 or 4");
            }
            if (item == Keyword::MeshCamera) parseMeshCamera(camera.mesh, token);
            continue;
        }
        switch (item) {
        case Keyword::Aperture: camera.blur.aperture = parseFloat(); break;
        case Keyword::BlurSamples: {
            // blur_samples MAX or MIN, MAX; a MAX of 0 is none.
            const Token first = peek();
            const int count = int(parseFloat());
            if (count <= 0) throw SceneError(first.location, "illegal number of focal blur samples");
            acceptComma();
            const int second = beginsFloat(peekOperator()) ? int(parseFloat()) : 0;
            camera.blur.minSamples = second == 0 ? 0 : count;
            camera.blur.maxSamples = second == 0 ? count : second;
            if (camera.blur.minSamples > camera.blur.maxSamples)
                throw SceneError(first.location, "focal blur samples minimum must not be larger than maximum");
            break;
        }
        case Keyword::Confidence: {
            const double confidence = parseFloat();
            if (confidence > 0.0 && confidence < 1.0) camera.blur.confidence = confidence;
            else warn(token.location, "illegal confidence value; the default is used");
            break;
        }
        case Keyword::Variance: {
            const double variance = parseFloat();
            if (variance >= 0.0 && variance <= 1.0) camera.blur.variance = variance;
            else warn(token.location, "illegal variance value; the default is used");
            break;
        }
        case Keyword::FocalPoint: camera.blur.focalPoint = parseVector(); break;
        case Keyword::Bokeh: skipBlock(token); break;
        case Keyword::Normal: {
            expect(TokenKind::LeftBrace, "after 'normal'");
            Normal normal;
            parseNormalBody(normal);
            expect(TokenKind::RightBrace, "to close the normal");
            camera.normal = std::move(normal);
            break;
        }
        case Keyword::Location: camera.location = parseVector(); break;
        case Keyword::LookAt: lookAt = parseVector(); break;
        case Keyword::Right: camera.right = parseVector(); hadRight = true; break;
        case Keyword::Up: camera.up = parseVector(); hadUp = true; break;
        case Keyword::Direction: camera.direction = parseVector(); break;
        case Keyword::Sky: camera.sky = parseVector(); break;
        case Keyword::Angle: {
            // An orthographic camera's angle may go without its value, which is then 0 (POV-Ray's
            // Allow_Float): it still sizes the camera as an angle does. Blender writes it so.
            const bool bare = camera.projection == Projection::Orthographic && !beginsFloat(peekOperator());
            angle = bare ? 0.0 : parseFloat();
            if (*angle < 0) throw SceneError(token.location, "negative viewing angle");
            // Only the flat projections need less than 180 degrees; fisheye and the like take more.
            if (*angle >= 180 && isFlat(camera.projection))
                throw SceneError(token.location, "viewing angle has to be smaller than 180 degrees");
            camera.angle = *angle;
            // angle HORIZONTAL [, VERTICAL]: the spherical camera's second angle.
            if (camera.projection == Projection::Spherical) {
                acceptComma();
                if (beginsFloat(peekOperator())) camera.verticalAngle = parseFloat();
            }
            break;
        }
        default: reject(token, "a camera item or '}'");
        }
    }
    if (angle && *angle > 0 && isFlat(camera.projection)) {
        const double directionLength = glm::length(camera.right) / std::tan(*angle * M_PI / 360.0) / 2.0;
        camera.direction = glm::normalize(camera.direction) * directionLength;
    }
    if (lookAt) {
        const double directionLength = glm::length(camera.direction);
        const double upLength = glm::length(camera.up);
        const double rightLength = glm::length(camera.right);
        const double handedness = glm::dot(glm::cross(camera.up, camera.direction), camera.right);
        const glm::dvec3 toTarget = *lookAt - camera.location;
        if (glm::dot(toTarget, toTarget) < 1e-10)
            throw SceneError(peek().location, "camera location and look_at point must be different");
        camera.direction = glm::normalize(toTarget);
        glm::dvec3 right = glm::cross(camera.sky, camera.direction);
        if (glm::dot(right, right) < 1e-20) {
            warn(peek().location, "camera look_at direction and sky direction should differ; using the right vector");
            right = camera.right;
        }
        camera.right = glm::normalize(right);
        camera.up = glm::cross(camera.direction, camera.right);
        camera.direction *= directionLength;
        camera.right *= handedness > 0 ? rightLength : -rightLength;
        camera.up *= upLength;
        camera.lookAt = *lookAt;
    }
    // An orthographic camera is sized to show what the perspective one would at the look_at point:
    // its right and up grow by the distance to look_at over the direction's length, unless it sets
    // up or right itself and no angle (POV-Ray's Parse_Camera).
    if (!copied && camera.projection == Projection::Orthographic && ((!hadUp && !hadRight) || angle)) {
        const double k1 = glm::length(camera.lookAt - camera.location);
        const double k2 = glm::length(camera.direction);
        if (k1 > kEpsilon && k2 > kEpsilon) {
            camera.right *= k1 / k2;
            camera.up *= k1 / k2;
        }
    }
    // The focal plane lies as far as focal_point, or as the direction is long, before any
    // transformation (POV-Ray's Parse_Camera).
    if (!copied) {
        FocalBlur& blur = camera.blur;
        blur.focalDistance = blur.focalPoint ? glm::length(*blur.focalPoint - camera.location) : glm::length(camera.direction);
        if (blur.focalDistance == 0.0) blur.focalDistance = 1.0;
    }
    // POV-Ray looks the camera's normal up where each projection's own arithmetic leaves its screen
    // coordinates; only the perspective and orthographic ones are followed so far.
    if (camera.normal && camera.projection != Projection::Perspective && camera.projection != Projection::Orthographic)
        notRendered(start, "a normal on this camera projection");
    // Transformations move the finished camera, whatever their place among the items.
    camera.location = transform.point(camera.location);
    camera.direction = transform.direction(camera.direction);
    camera.right = transform.direction(camera.right);
    camera.up = transform.direction(camera.up);
}

// mesh_camera { rays_per_pixel distribution_type [max_distance] MESH... }
// mesh_camera { RAYS DISTRIBUTION [MAX_DISTANCE] MESH... [smooth] }, the numbers without commas. Only
// the keywords mesh and mesh2 bring a mesh, and both are read as a mesh (POV-Ray's Parse_Mesh): a
// mesh2 works only as `mesh2 { Declared }`, a copy.
void Parser::parseMeshCamera(MeshCameraSetup& mesh, const Token& keyword) {
    expect(TokenKind::LeftBrace, "after 'mesh_camera'");
    const Token raysAt = peek();
    const double rays = parseFloat();
    if (int(rays) == 0) throw SceneError(raysAt.location, "Rays per pixel may not be 0");
    mesh.raysPerPixel = int(rays);
    const Token distributionAt = peek();
    mesh.distribution = int(parseFloat());
    if (mesh.distribution < 0 || mesh.distribution > 3)
        throw SceneError(distributionAt.location, "Unrecognized distribution method");
    if ((mesh.distribution == 2 || mesh.distribution == 3) && mesh.raysPerPixel != 1)
        throw SceneError(distributionAt.location, "Rays per pixel must be 1 for distribution method #2 or #3");
    mesh.maxDistance = nextIsFloat() ? parseFloat() : 0.0;
    if (mesh.maxDistance > 0) notRendered(keyword.location, "mesh_camera max distance");
    mesh.meshes.clear();
    while (peek().is(Keyword::Mesh) || peek().is(Keyword::Mesh2))
        mesh.meshes.push_back(std::make_shared<const SceneObject>(parseObject(&Parser::parseMesh)));
    const Token smooth = peek();
    mesh.smooth = accept(Keyword::Smooth);
    if (mesh.smooth && mesh.distribution != 3)
        throw SceneError(smooth.location, "Smooth can only be used with distribution method #3");
    if (mesh.meshes.empty() && peek().is(TokenKind::RightBrace)) unexpected(peek(), "a mesh or mesh2");
    expect(TokenKind::RightBrace, "to close the mesh_camera");
    if (mesh.distribution == 0 && std::size_t(mesh.raysPerPixel) > mesh.meshes.size())
        throw SceneError(keyword.location, "Rays per pixel must be <= number of meshes for distribution method #0");
    if (mesh.distribution == 3 && mesh.meshes.size() > 1)
        warn(keyword.location, "Additional meshes after the first are ignored for distribution method #3");
}

}  // namespace povtrace
