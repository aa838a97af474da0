// The kd-tree: on random scenes and rays its walk finds exactly the closest hit a loop over every
// object finds (ties going to the earlier object), offers no item twice in one walk, and gives the
// same answers from many threads at once.

#include "geometry/bounds.h"
#include "geometry/intersect.h"
#include "geometry/kd_tree.h"
#include "geometry/shape_hits.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <set>

namespace povtrace {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

struct Closest {
    std::int64_t item = -1;
    double distance = kInfinity;
    bool operator==(const Closest&) const = default;
};

// The nearest of `objects` along the ray, as a loop in order finds it: a later object must be
// strictly nearer to win.
Closest bruteForce(const std::vector<SceneObject>& objects, const Ray& ray) {
    Closest best;
    for (std::size_t i = 0; i < objects.size(); ++i) {
        const auto hit = nearestHit(objects[i], ray, 1e-6, best.distance);
        if (hit) best = {std::int64_t(i), hit->distance};
    }
    return best;
}

// The same through the tree: an earlier object wins a tie whatever order the walk offers them in.
Closest throughTree(const KdTree& tree, const std::vector<SceneObject>& objects, const Ray& ray, int* repeats = nullptr) {
    Closest best;
    double maxDistance = kInfinity;
    std::set<std::uint32_t> seen;
    tree.forEachCandidate(ray, maxDistance, [&](std::uint32_t item, double& limit) {
        if (repeats && !seen.insert(item).second) ++*repeats;
        const bool winsTies = best.item >= 0 && std::int64_t(item) < best.item;
        const auto hit = nearestHit(objects[item], ray, 1e-6, winsTies ? std::nextafter(limit, kInfinity) : limit);
        if (hit) {
            best = {std::int64_t(item), hit->distance};
            limit = hit->distance;
        }
        return true;
    });
    return best;
}

SceneObject sphere(glm::dvec3 center, double radius) {
    SceneObject o;
    o.shape = Sphere{center, radius};
    return o;
}

SceneObject box(glm::dvec3 corner, glm::dvec3 size) {
    SceneObject o;
    o.shape = Box{corner, corner + size};
    return o;
}

// Spheres and boxes of every size, some duplicated (exact ties), some flat (planar split events),
// some overlapping many others.
std::vector<SceneObject> randomScene(std::mt19937& random, int count) {
    std::uniform_real_distribution<double> position(-10, 10), unit(0, 1);
    std::vector<SceneObject> objects;
    for (int i = 0; i < count; ++i) {
        const double kind = unit(random);
        const glm::dvec3 p(position(random), position(random), position(random));
        if (kind < 0.05 && !objects.empty()) {
            objects.push_back(objects[std::size_t(random() % objects.size())]);
        } else if (kind < 0.5) {
            objects.push_back(sphere(p, 0.05 + 0.5 * std::pow(unit(random), 3) * 10));
        } else if (kind < 0.65) {
            glm::dvec3 size(unit(random), unit(random), unit(random));
            size[random() % 3] = 0.0;  // a flat box
            objects.push_back(box(p, size));
        } else {
            objects.push_back(box(p, glm::dvec3(unit(random), unit(random), unit(random)) * 2.0));
        }
    }
    return objects;
}

Ray randomRay(std::mt19937& random) {
    std::uniform_real_distribution<double> position(-15, 15), direction(-1, 1), unit(0, 1);
    Ray ray{{position(random), position(random), position(random)},
            {direction(random), direction(random), direction(random)}};
    // Axis-parallel rays and rays along split planes are the walk's special cases.
    if (unit(random) < 0.2) ray.direction[random() % 3] = 0.0;
    if (unit(random) < 0.1) ray.direction = glm::dvec3(0.0), ray.direction[random() % 3] = unit(random) < 0.5 ? -1 : 1;
    if (unit(random) < 0.1) ray.origin = glm::round(ray.origin);
    if (ray.direction == glm::dvec3(0.0)) ray.direction.x = 1;
    return ray;
}

std::vector<BoundingBox> boxesOf(const std::vector<SceneObject>& objects) {
    std::vector<BoundingBox> boxes;
    // POV-Ray's boxes are rounded to single precision; the tree needs boxes that hold the surface.
    for (const SceneObject& o : objects) {
        const BoundingBox b = bounds(o);
        const glm::dvec3 margin = 1e-5 * (glm::abs(b.minimum) + glm::abs(b.maximum)) + 1e-9;
        boxes.push_back({b.minimum - margin, b.maximum + margin});
    }
    return boxes;
}

KdTree treeOver(const std::vector<SceneObject>& objects) { return KdTree(boxesOf(objects)); }

TEST(KdTree, FindsTheClosestHitOfABruteForceLoop) {
    std::mt19937 random(12345);
    int hits = 0;
    for (int scene = 0; scene < 40; ++scene) {
        const auto objects = randomScene(random, 1 + int(random() % 600));
        const KdTree tree = treeOver(objects);
        for (int r = 0; r < 500; ++r) {
            const Ray ray = randomRay(random);
            int repeats = 0;
            const Closest expected = bruteForce(objects, ray);
            const Closest found = throughTree(tree, objects, ray, &repeats);
            ASSERT_EQ(found, expected) << "scene " << scene << " ray " << r;
            ASSERT_EQ(repeats, 0) << "an item was offered twice in one walk";
            hits += expected.item >= 0;
        }
    }
    EXPECT_GT(hits, 5000);  // the rays do hit things: the comparison means something
}

TEST(KdTree, SplitsLargeScenesIntoSmallLeaves) {
    std::mt19937 random(7);
    std::uniform_real_distribution<double> position(-100, 100);
    std::vector<SceneObject> objects;
    for (int i = 0; i < 20000; ++i) objects.push_back(sphere({position(random), position(random), position(random)}, 0.5));
    const KdTree tree = treeOver(objects);
    const KdTree::Shape shape = tree.shape();
    EXPECT_EQ(shape.items, objects.size());
    EXPECT_GT(shape.leaves, 5000u);
    EXPECT_LT(double(shape.references) / double(shape.items), 3.0);
    EXPECT_LE(shape.depth, 64);
}

TEST(KdTree, GivesTheSameAnswersFromManyThreads) {
    std::mt19937 random(99);
    const auto objects = randomScene(random, 2000);
    const KdTree tree = treeOver(objects);
    std::vector<Ray> rays;
    for (int i = 0; i < 20000; ++i) rays.push_back(randomRay(random));
    std::vector<Closest> expected(rays.size()), found(rays.size());
    for (std::size_t i = 0; i < rays.size(); ++i) expected[i] = bruteForce(objects, rays[i]);
    tbb::parallel_for(std::size_t(0), rays.size(), [&](std::size_t i) { found[i] = throughTree(tree, objects, rays[i]); });
    EXPECT_EQ(found, expected);
}

// Large trees are built on several threads at once; the tree must come out the same as on one.
TEST(KdTree, IsBuiltTheSameOnOneThreadAsOnMany) {
    std::mt19937 random(31);
    const auto objects = randomScene(random, 12000);
    std::unique_ptr<KdTree> alone;
    {
        tbb::global_control oneThread(tbb::global_control::max_allowed_parallelism, 1);
        alone = std::make_unique<KdTree>(boxesOf(objects));
    }
    const KdTree together = treeOver(objects);
    const KdTree::Shape a = alone->shape(), b = together.shape();
    EXPECT_EQ(a.nodes, b.nodes);
    EXPECT_EQ(a.leaves, b.leaves);
    EXPECT_EQ(a.emptyLeaves, b.emptyLeaves);
    EXPECT_EQ(a.references, b.references);
    EXPECT_EQ(a.depth, b.depth);
    int hits = 0;
    for (int r = 0; r < 400; ++r) {
        const Ray ray = randomRay(random);
        const Closest expected = bruteForce(objects, ray);
        ASSERT_EQ(throughTree(together, objects, ray), expected) << "ray " << r;
        ASSERT_EQ(throughTree(*alone, objects, ray), expected) << "ray " << r;
        hits += expected.item >= 0;
    }
    EXPECT_GT(hits, 100);
}

// A mesh's triangles through its tree give the same hits as testing every triangle.
TEST(KdTree, MeshHitsThroughTheTreeAreEveryTrianglesHits) {
    std::mt19937 random(2024);
    std::uniform_real_distribution<double> position(-5, 5), offset(-0.6, 0.6);
    auto data = std::make_shared<MeshData>();
    for (int i = 0; i < 3000; ++i) {
        const glm::dvec3 corner(position(random), position(random), position(random));
        const int first = int(data->vertices.size());
        data->vertices.push_back(corner);
        data->vertices.push_back(corner + glm::dvec3(offset(random), offset(random), offset(random)));
        // Some triangles lie flat in an axis plane: planar split events.
        glm::dvec3 third = corner + glm::dvec3(offset(random), offset(random), offset(random));
        if (i % 7 == 0) third.y = corner.y, data->vertices[std::size_t(first) + 1].y = corner.y;
        data->vertices.push_back(third);
        MeshTriangle triangle;
        triangle.vertices = {first, first + 1, first + 2};
        data->triangles.push_back(triangle);
    }
    auto plain = std::make_shared<MeshData>(*data);
    data->triangleTree = buildTriangleTree(*data);
    ASSERT_NE(data->triangleTree, nullptr);
    SceneObject withTree, withoutTree;
    Mesh mesh;
    mesh.data = data;
    withTree.shape = mesh;
    mesh.data = plain;
    withoutTree.shape = mesh;
    auto hits = [](const SceneObject& mesh, const Ray& ray) {
        std::vector<SurfaceHit> found;
        allHits(mesh, ray, 1e-6, kInfinity, found);
        std::vector<std::pair<double, int>> result;
        for (const SurfaceHit& hit : found) result.emplace_back(hit.distance, hit.element);
        std::sort(result.begin(), result.end());
        return result;
    };
    int crossings = 0;
    for (int r = 0; r < 3000; ++r) {
        const Ray ray = randomRay(random);
        const auto expected = hits(withoutTree, ray);
        ASSERT_EQ(hits(withTree, ray), expected) << "ray " << r;
        crossings += int(expected.size());
        const auto nearest = nearestHit(withTree, ray, 1e-6, kInfinity);
        ASSERT_EQ(nearest.has_value(), !expected.empty());
        if (nearest) {
            EXPECT_EQ(nearest->distance, expected.front().first);
        }
    }
    EXPECT_GT(crossings, 300);  // the rays do cross triangles
}

TEST(KdTree, EmptyAndSingleItemTrees) {
    const KdTree empty(std::vector<BoundingBox>{});
    double maxDistance = kInfinity;
    int offered = 0;
    empty.forEachCandidate(Ray{{0, 0, -5}, {0, 0, 1}}, maxDistance, [&](std::uint32_t, double&) { return ++offered, true; });
    EXPECT_EQ(offered, 0);
    const std::vector<SceneObject> one{sphere({0, 0, 0}, 1)};
    const KdTree single = treeOver(one);
    EXPECT_EQ(throughTree(single, one, Ray{{0, 0, -5}, {0, 0, 1}}), (Closest{0, 4.0}));
    EXPECT_EQ(throughTree(single, one, Ray{{0, 3, -5}, {0, 0, 1}}), Closest{});
}

}  // namespace
}  // namespace povtrace
