#include "render/renderer.h"

#include "render/camera_rays.h"
#include "render/gamma.h"
#include "render/jitter.h"
#include "render/radiosity_pretrace.h"
#include "render/tracer.h"

#include <glm/common.hpp>
#include <glm/exponential.hpp>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <mutex>

namespace povtrace {

namespace {

// POV-Ray renders, and anti-aliases, in blocks of 32x32 pixels. Method 1 compares a pixel with its
// left and upper neighbours, and a neighbour outside the block is never supersampled from inside it,
// so the block grid shows in the picture: it must be POV-Ray's grid for the pixels to match.
constexpr int kBlockSize = 32;
// POV-Ray's loop tolerance when stepping across the subsample grid.
constexpr double kEpsilon = 1e-5;

// Red, green, blue (working space) and transmit, as POV-Ray's samples carry them.
using Sample = glm::dvec4;

struct Block {
    int left, top, right, bottom;  // half-open
};

PixelRegion clippedRegion(const RenderSettings& settings) {
    PixelRegion r = settings.region;
    if (r.endColumn <= r.startColumn && r.startColumn == 0) r.endColumn = settings.width;
    if (r.endRow <= r.startRow && r.startRow == 0) r.endRow = settings.height;
    r.startColumn = std::clamp(r.startColumn, 0, settings.width);
    r.endColumn = std::clamp(r.endColumn, r.startColumn, settings.width);
    r.startRow = std::clamp(r.startRow, 0, settings.height);
    r.endRow = std::clamp(r.endRow, r.startRow, settings.height);
    return r;
}

// A block's samples with a one-pixel frame around it (method 1 needs the row above and the column
// to the left, method 2 the row below and the column to the right).
class SampleGrid {
public:
    explicit SampleGrid(const Block& block)
        : left_(block.left - 1), top_(block.top - 1), width_(block.right - block.left + 2),
          samples_(std::size_t(width_) * (block.bottom - block.top + 2)), encoded_(samples_.size()),
          done_(samples_.size(), 0) {}

    Sample& at(int x, int y) { return samples_[index(x, y)]; }
    // The sample as anti-aliasing compares it (encodeForComparison), kept beside it so that each is
    // encoded once rather than at every comparison: the gamma's pow() was 9% of a plain scene's time.
    Sample& encoded(int x, int y) { return encoded_[index(x, y)]; }
    char& done(int x, int y) { return done_[index(x, y)]; }

private:
    std::size_t index(int x, int y) const { return std::size_t(y - top_) * width_ + (x - left_); }
    int left_, top_, width_;
    std::vector<Sample> samples_, encoded_;
    std::vector<char> done_;
};

class BlockRenderer {
public:
    BlockRenderer(const Scene& scene, const RenderSettings& settings, GammaPolicy gamma)
        : scene_(scene), tracer_(scene, settings.outputAlpha), cameraRays_(scene.camera, tracer_.lookupSettings()), settings_(settings),
          gamma_(gamma) {}

    // Renders `block` into `out` (working-space samples, one per pixel of the picture).
    void render(const Block& block, std::vector<Sample>& out) const {
        const auto& aa = settings_.antialias;
        if (!aa.enabled) return renderPlain(block, out);
        if (aa.method == 2) return renderRecursive(block, out);
        renderNonRecursive(block, out);
    }

    void describeIndex(RenderReport& report) const { tracer_.describeIndex(report.objects, report.unboundedObjects, report.tree); }

    // Radiosity's pretrace, pass after pass, each pass's blocks in parallel.
    void pretraceRadiosity(const std::vector<Block>& blocks, int width, int height) const {
        Radiosity* radiosity = tracer_.radiosity();
        if (!radiosity) return;
        radiosity->beginPretrace();
        for (const double spacing : pretraceSpacings(radiosity->settings(), width, height)) {
            std::vector<RadiosityCache> gathered(blocks.size());
            tbb::parallel_for(tbb::blocked_range<std::size_t>(0, blocks.size(), 1), [&](const auto& range) {
                for (std::size_t b = range.begin(); b < range.end(); ++b) {
                    radiosity->beginBlock();
                    const Block& block = blocks[b];
                    forEachPretracePosition(spacing, block.left, block.top, block.right, block.bottom,
                                            [&](double x, double y) { trace(x, y); });
                    gathered[b] = radiosity->takeBlockSamples();
                }
            });
            radiosity->endPass(gathered);
        }
        radiosity->beginFinal();
    }
    void beginBlock() const {
        if (const Radiosity* radiosity = tracer_.radiosity()) radiosity->beginBlock();
    }

private:
    // POV-Ray's pixel coordinates: an integer (x, y) is the centre of that pixel.
    Sample trace(double x, double y) const {
        if (const FocalBlurLens* lens = cameraRays_.lens()) {
            return lens->pixel(x, y, [&](double sx, double sy, int number) -> std::optional<glm::dvec4> {
                const std::optional<Ray> ray = cameraRays_(sx, sy, settings_.width, settings_.height, number);
                if (!ray) return std::nullopt;
                const glm::dvec4 traced = tracer_.trace(*ray);
                // Without an alpha channel the lens's variance test sees no transmittance (measured:
                // under POV-Ray's default clear background a blurred horizon samples as under an
                // opaque black one; counting the background's transmit there samples it longer).
                return glm::dvec4(traced.r, traced.g, traced.b, settings_.outputAlpha ? 1.0 - traced.a : 0.0);
            });
        }
        // The traced rays' colours and transparencies are averaged; none traced is transparent black.
        glm::dvec4 sum(0.0);
        int traced = 0;
        for (int number = 0; number < cameraRays_.raysPerSample(); ++number) {
            const std::optional<Ray> ray = cameraRays_(x, y, settings_.width, settings_.height, number);
            if (!ray) continue;
            sum += tracer_.trace(*ray);
            ++traced;
        }
        if (traced == 0) return {0.0, 0.0, 0.0, 0.0};
        const glm::dvec4 c = sum / double(traced);
        return {c.r, c.g, c.b, 1.0 - c.a};
    }

    Sample traceJittered(double x, double y, double jitterScale) const {
        if (jitterScale <= 0) return trace(x, y);
        const glm::dvec2 offset = jitter2d(x, y);
        return trace(x + offset.x * jitterScale, y + offset.y * jitterScale);
    }

    // Anti-aliasing compares colours after the anti-aliasing gamma (2.5 unless Antialias_Gamma says
    // otherwise) is applied to linear light.
    Sample encodeForComparison(const Sample& s) const {
        const double aaGamma = settings_.antialias.gamma;
        auto encode = [&](double v) {
            v = std::max(v, 0.0);
            if (gamma_.enabled && gamma_.workingGamma != 1.0) v = std::pow(v, gamma_.workingGamma);
            return aaGamma > 0 ? std::pow(v, 1.0 / aaGamma) : v;
        };
        return {encode(s.r), encode(s.g), encode(s.b), s.a};
    }

    // POV-Ray's colour distance: the channels' differences summed. Transparency counts only where
    // the picture keeps it (+UA): without an alpha channel POV-Ray's pixels carry none (measured: a
    // see-through surface over sticks gets twice the supersampled pixels when it counted).
    bool differ(const Sample& a, const Sample& b) const {
        const Sample d = glm::abs(a - b);
        const double alpha = settings_.outputAlpha ? d.a : 0.0;
        return d.r + d.g + d.b + alpha >= settings_.antialias.threshold;
    }

    std::size_t index(int x, int y) const { return std::size_t(y) * settings_.width + x; }

    void renderPlain(const Block& block, std::vector<Sample>& out) const {
        for (int y = block.top; y < block.bottom; ++y)
            for (int x = block.left; x < block.right; ++x) out[index(x, y)] = trace(x, y);
    }

    // Method 1: one ray per pixel; a pixel that differs from its left or upper neighbour by the
    // threshold gets depth x depth more rays, averaged with the first one.
    void supersample(int x, int y, Sample& sample) const {
        const int depth = settings_.antialias.depth;
        const double jitterScale = settings_.antialias.jitterAmount / depth;
        const double step = 1.0 / depth;
        const double range = 0.5 - step * 0.5;
        for (double dy = -range; dy <= range + kEpsilon; dy += step)
            for (double dx = -range; dx <= range + kEpsilon; dx += step)
                sample += traceJittered(x + dx, y + dy, jitterScale);
        sample /= double(depth * depth + 1);
    }

    void renderNonRecursive(const Block& block, std::vector<Sample>& out) const {
        SampleGrid grid(block);
        const auto traceInto = [&](int x, int y) {
            grid.at(x, y) = trace(x, y);
            grid.encoded(x, y) = encodeForComparison(grid.at(x, y));
        };
        const auto supersampleInto = [&](int x, int y) {
            supersample(x, y, grid.at(x, y));
            grid.encoded(x, y) = encodeForComparison(grid.at(x, y));
            grid.done(x, y) = 1;
        };
        // The row above and the column to the left are traced for comparison only; they count as
        // supersampled already, because this block may not change them.
        for (int x = block.left; x < block.right; ++x) {
            traceInto(x, block.top - 1);
            grid.done(x, block.top - 1) = 1;
        }
        for (int y = block.top; y < block.bottom; ++y) {
            traceInto(block.left - 1, y);
            grid.done(block.left - 1, y) = 1;
            for (int x = block.left; x < block.right; ++x) {
                traceInto(x, y);
                const Sample& encoded = grid.encoded(x, y);
                const bool leftDiffers = differ(grid.encoded(x - 1, y), encoded);
                const bool aboveDiffers = differ(grid.encoded(x, y - 1), encoded);
                if (leftDiffers && !grid.done(x - 1, y)) supersampleInto(x - 1, y);
                if (aboveDiffers && !grid.done(x, y - 1)) supersampleInto(x, y - 1);
                if (leftDiffers || aboveDiffers) supersampleInto(x, y);
            }
        }
        for (int y = block.top; y < block.bottom; ++y)
            for (int x = block.left; x < block.right; ++x) out[index(x, y)] = grid.at(x, y);
    }

    // Method 2: rays through the pixel's corners; where they differ, the pixel is split in four and
    // each quarter treated the same way, down to `depth` levels. Samples shared by neighbouring
    // sub-pixels are traced once.
    struct Subdivision {
        int size;  // samples per side, minus one: 2^depth
        std::vector<Sample> samples;
        std::vector<char> traced;
        explicit Subdivision(int depth)
            : size(1 << depth), samples(std::size_t(size + 1) * (size + 1)), traced(samples.size(), 0) {}
        std::size_t at(int i, int j) const { return std::size_t(j) * (size + 1) + i; }
    };

    void sampleOnce(Subdivision& s, int i, int j, double x, double y, double jitterScale) const {
        if (s.traced[s.at(i, j)]) return;
        s.samples[s.at(i, j)] = traceJittered(x, y, jitterScale);
        s.traced[s.at(i, j)] = 1;
    }

    Sample subdivide(Subdivision& s, double x, double y, double d, int i, int j, int step, int level,
                     double jitterScale) const {
        const Sample c00 = s.samples[s.at(i, j)], c02 = s.samples[s.at(i, j + step)];
        const Sample c20 = s.samples[s.at(i + step, j)], c22 = s.samples[s.at(i + step, j + step)];
        const Sample g00 = encodeForComparison(c00), g02 = encodeForComparison(c02);
        const Sample g20 = encodeForComparison(c20), g22 = encodeForComparison(c22);
        const bool split = level > 0 && (differ(g00, g02) || differ(g00, g20) || differ(g00, g22) ||
                                         differ(g02, g20) || differ(g02, g22) || differ(g20, g22));
        if (!split) return (c00 + c02 + c20 + c22) / 4.0;
        const int half = step / 2;
        sampleOnce(s, i, j + half, x - d, y, jitterScale);
        sampleOnce(s, i + half, j, x, y - d, jitterScale);
        sampleOnce(s, i + step, j + half, x + d, y, jitterScale);
        sampleOnce(s, i + half, j + step, x, y + d, jitterScale);
        sampleOnce(s, i + half, j + half, x, y, jitterScale);
        const double d2 = d * 0.5;
        return (subdivide(s, x - d2, y - d2, d2, i, j, half, level - 1, jitterScale) +
                subdivide(s, x - d2, y + d2, d2, i, j + half, half, level - 1, jitterScale) +
                subdivide(s, x + d2, y - d2, d2, i + half, j, half, level - 1, jitterScale) +
                subdivide(s, x + d2, y + d2, d2, i + half, j + half, half, level - 1, jitterScale)) /
               4.0;
    }

    void renderRecursive(const Block& block, std::vector<Sample>& out) const {
        const int depth = settings_.antialias.depth;
        const double jitterScale = settings_.antialias.jitterAmount / double((1 << depth) + 1);
        // Corner (x, y) is the upper-left corner of pixel (x, y); the block needs one more of each.
        const int columns = block.right - block.left + 1;
        std::vector<Sample> corners(std::size_t(columns) * (block.bottom - block.top + 1));
        auto corner = [&](int x, int y) -> Sample& { return corners[std::size_t(y - block.top) * columns + (x - block.left)]; };
        for (int y = block.top; y <= block.bottom; ++y)
            for (int x = block.left; x <= block.right; ++x) corner(x, y) = trace(x - 0.5, y - 0.5);

        Subdivision s(depth);
        for (int y = block.top; y < block.bottom; ++y) {
            for (int x = block.left; x < block.right; ++x) {
                std::fill(s.traced.begin(), s.traced.end(), 0);
                s.samples[s.at(0, 0)] = corner(x, y);
                s.samples[s.at(0, s.size)] = corner(x, y + 1);
                s.samples[s.at(s.size, 0)] = corner(x + 1, y);
                s.samples[s.at(s.size, s.size)] = corner(x + 1, y + 1);
                for (auto [i, j] : {std::pair{0, 0}, {0, s.size}, {s.size, 0}, {s.size, s.size}}) s.traced[s.at(i, j)] = 1;
                out[index(x, y)] = subdivide(s, x, y, 0.5, 0, 0, s.size, depth - 1, jitterScale);
            }
        }
    }

    const Scene& scene_;
    Tracer tracer_;
    CameraRays cameraRays_;
    const RenderSettings& settings_;
    GammaPolicy gamma_;
};

}  // namespace

void startThreadLibrary() { tbb::task_arena().initialize(); }

Image render(const Scene& scene, const RenderSettings& settings, RenderReport* report) {
    using Clock = std::chrono::steady_clock;
    resetStatistics();
    const auto buildStart = Clock::now();
    const GammaPolicy gamma = gammaPolicy(scene);
    const PixelRegion region = clippedRegion(settings);
    const BlockRenderer renderer(scene, settings, gamma);
    const auto traceStart = Clock::now();

    std::vector<Block> blocks;
    for (int top = region.startRow; top < region.endRow; top += kBlockSize)
        for (int left = region.startColumn; left < region.endColumn; left += kBlockSize)
            blocks.push_back({left, top, std::min(left + kBlockSize, region.endColumn),
                              std::min(top + kBlockSize, region.endRow)});

    std::vector<Sample> samples(std::size_t(settings.width) * settings.height, Sample(0, 0, 0, 1));
    const int threads = settings.threads > 0 ? settings.threads : tbb::this_task_arena::max_concurrency();
    tbb::task_arena arena(threads);
    std::atomic<std::size_t> blocksDone{0};
    std::mutex progressMutex;
    arena.execute([&] {
        renderer.pretraceRadiosity(blocks, settings.width, settings.height);
        // One block per task: blocks never share pixels, so the picture cannot depend on the schedule.
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, blocks.size(), 1), [&](const tbb::blocked_range<std::size_t>& range) {
            for (std::size_t b = range.begin(); b < range.end(); ++b) {
                renderer.beginBlock();
                renderer.render(blocks[b], samples);
                const std::size_t done = ++blocksDone;
                if (settings.progress) {
                    const std::lock_guard lock(progressMutex);
                    settings.progress(done, blocks.size());
                }
            }
        });
    });
    if (report) {
        report->buildSeconds = std::chrono::duration<double>(traceStart - buildStart).count();
        report->traceSeconds = std::chrono::duration<double>(Clock::now() - traceStart).count();
        report->threads = threads;
        report->pixels = std::size_t(region.endColumn - region.startColumn) * std::size_t(region.endRow - region.startRow);
        report->statistics = collectStatistics();
        renderer.describeIndex(*report);
    }

    Image image(settings.width, settings.height);
    for (std::size_t i = 0; i < samples.size(); ++i) {
        const Sample& s = samples[i];
        glm::dvec3 rgb(s);
        if (gamma.enabled && gamma.workingGamma != 1.0)
            rgb = glm::pow(glm::max(rgb, glm::dvec3(0.0)), glm::dvec3(gamma.workingGamma));
        image.pixels[i] = glm::vec4(glm::vec3(rgb), settings.outputAlpha ? float(1.0 - s.a) : 1.0f);
    }
    return image;
}

}  // namespace povtrace
