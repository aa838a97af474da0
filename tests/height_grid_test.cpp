// The 16-bit heights a height_field takes from a function or an image (parser/height_grids.h), against
// values worked out by hand and values POV-Ray 3.7 gave for the same input.

#include "parser/height_grids.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <vector>

namespace povtrace {
namespace {

// a*x + b*y + c.
std::shared_ptr<const Function> plane(double a, double b, double c) {
    Function::Builder f({"x", "y", "z"});
    f.emit(FunctionOp::Parameter, 0);
    f.emit(FunctionOp::MultiplyConstant, 0, 0, a);
    f.emit(FunctionOp::Parameter, 1);
    f.emit(FunctionOp::MultiplyConstant, 0, 0, b);
    f.emit(FunctionOp::Add);
    f.emit(FunctionOp::AddConstant, 0, 0, c);
    return f.finish();
}

// A pigment function of one colour.
class Uniform final : public VectorFunction {
public:
    Uniform(double r, double g, double b) : rgb_{r, g, b} {}
    int parameterCount() const override { return 3; }
    int resultSize() const override { return 5; }
    void evaluate(const double*, double* result, const FunctionContext&) const override {
        for (int i = 0; i < 3; ++i) result[i] = rgb_[i];
        result[3] = result[4] = 0.0;
    }
    std::string kindName() const override { return "pigment"; }

private:
    double rgb_[3];
};

std::vector<int> heightsOf(const HeightGrid& grid) { return {grid.heights.begin(), grid.heights.end()}; }

TEST(HeightGrid, FunctionIsSampledAtGridPointsWithItsLastRowAtZZero) {
    // x from 0 to 1 over three columns, y over two rows; y = 1 is the row at z = 0.
    const auto f = plane(0.5, 0.25, 0.0);
    const HeightGrid grid = heightGridOfFunction(f.get(), nullptr, 3, 2, {});
    EXPECT_EQ(grid.columns, 3);
    EXPECT_EQ(grid.rows, 2);
    // value * 65535, cut to a whole number: 0.25 -> 16383, 0.5 -> 32767, 0.75 -> 49151.
    EXPECT_EQ(heightsOf(grid), (std::vector<int>{16383, 32767, 49151, 0, 16383, 32767}));
}

TEST(HeightGrid, FunctionValuesOutsideZeroToOneWrapAroundAsInPovRay) {
    const auto above = plane(0, 0, 1.5), below = plane(0, 0, -0.25);
    // 1.5 * 65535 = 98302.5 -> 98302 - 65536; -0.25 * 65535 = -16383.75 -> 65536 - 16383.
    EXPECT_EQ(heightGridOfFunction(above.get(), nullptr, 2, 2, {}).at(1, 1), 32766);
    EXPECT_EQ(heightGridOfFunction(below.get(), nullptr, 2, 2, {}).at(0, 1), 49153);
}

TEST(HeightGrid, PigmentFunctionGivesTheGreyOfItsSixteenBitChannels) {
    // Channels 19660, 39321 and 58981 of 65535, weighted 0.297, 0.589, 0.114: POV-Ray gives 35722.
    const Uniform colour(0.3, 0.6, 0.9);
    const HeightGrid grid = heightGridOfFunction(nullptr, &colour, 2, 2, {});
    EXPECT_EQ(heightsOf(grid), (std::vector<int>{35722, 35722, 35722, 35722}));
    // White falls just short of 65535: the three weights add up to a hair under 1 in doubles.
    const Uniform white(1, 1, 1);
    EXPECT_EQ(heightGridOfFunction(nullptr, &white, 2, 2, {}).at(0, 0), 65534);
}

// A 1 x 1 picture of one colour, as readImage gives a file's values (stored / largest).
Image pixel(int r, int g, int b, int channels, int bits) {
    const float largest = float((1 << bits) - 1);
    Image image(2, 2);
    for (glm::vec4& p : image.pixels) p = {r / largest, g / largest, b / largest, 1.0f};
    image.fileChannels = channels;
    image.fileBits = bits;
    return image;
}

int heightOf(const Image& image, const std::string& format) { return heightGridOfImage(image, format).at(0, 0); }

TEST(HeightGrid, EightBitColourTakesRedAsTheHighByteAndGreenAsTheLow) {
    // As POV-Ray 3.7.0 gives them for PNG and TGA files; blue plays no part.
    EXPECT_EQ(heightOf(pixel(100, 200, 50, 3, 8), "png"), 100 * 256 + 200);
    EXPECT_EQ(heightOf(pixel(3, 7, 9, 3, 8), "jpeg"), 3 * 256 + 7);
    EXPECT_EQ(heightOf(pixel(255, 255, 0, 4, 8), "tga"), 65535);
}

TEST(HeightGrid, SixteenBitColourGivesItsGrey) {
    // (0.297 * 1000 + 0.589 * 30000 + 0.114 * 50000) / 65535 of the way up: 23667, a hair under in floats.
    EXPECT_EQ(heightOf(pixel(1000, 30000, 50000, 3, 16), "png"), 23666);
}

TEST(HeightGrid, GreyGivesItsValueScaledToSixteenBits) {
    EXPECT_EQ(heightOf(pixel(234, 234, 234, 1, 8), "pgm"), 234 * 257);
    EXPECT_EQ(heightOf(pixel(12345, 12345, 12345, 1, 16), "png"), 12345);
}

TEST(HeightGrid, EightBitGreyPngsComeOutAStepLowWhereTheirWeightedGreyDoes) {
    // POV-Ray 3.7.0 gives 233 * 257 for a grey PNG's 234, and 2 * 257 for its 3, but 77 * 257 for 77.
    EXPECT_EQ(heightOf(pixel(234, 234, 234, 1, 8), "png"), 233 * 257);
    EXPECT_EQ(heightOf(pixel(3, 3, 3, 1, 8), "png"), 2 * 257);
    EXPECT_EQ(heightOf(pixel(77, 77, 77, 1, 8), "png"), 77 * 257);
}

TEST(HeightGrid, PaletteImagesGiveTheirIndexTimes256) {
    // Expanded colours, as OpenImageIO gives them, turned back into indices 2 and 1.
    const std::vector<PaletteEntry> palette = {{{0, 0, 0}}, {{10, 20, 30}}, {{200, 100, 50}}};
    Image image = pixel(200, 100, 50, 3, 8);
    image.at(1, 1) = {10 / 255.0f, 20 / 255.0f, 30 / 255.0f, 1.0f};  // the bottom row's right pixel
    const HeightGrid grid = heightGridOfImage(image, "png", palette);
    EXPECT_EQ(heightsOf(grid), (std::vector<int>{512, 256, 512, 512}));
}

TEST(HeightGrid, PotFilesPairHighBytesOnTheLeftWithLowBytesOnTheRight) {
    std::vector<PaletteEntry> palette;
    for (int i = 0; i < 8; ++i) palette.push_back({{std::uint8_t(i * 30), 0, std::uint8_t(i)}});
    // 4 x 1 indices 1, 2 | 5, 7: a field of two points, 1 * 256 + 5 and 2 * 256 + 7.
    Image image(4, 2);
    const int indices[4] = {1, 2, 5, 7};
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 4; ++x) image.at(x, y) = {indices[x] * 30 / 255.0f, 0.0f, indices[x] / 255.0f, 1.0f};
    image.fileChannels = 3, image.fileBits = 8;
    const HeightGrid grid = heightGridOfImage(image, "pot", palette);
    EXPECT_EQ(grid.columns, 2);
    EXPECT_EQ(heightsOf(grid), (std::vector<int>{261, 519, 261, 519}));
}

TEST(HeightGrid, PaletteIsReadFromGifAndPngFiles) {
    const auto dir = std::filesystem::temp_directory_path();
    const auto write = [&](const char* name, const std::string& bytes) {
        std::ofstream(dir / name, std::ios::binary) << bytes;
        return dir / name;
    };
    // GIF87a, 2 x 1, a global table of 2 entries (packed byte 0x80); then nothing we read.
    const std::string gif = std::string("GIF87a\x02\x00\x01\x00\x80\x00\x00", 13) + "\x01\x02\x03\x04\x05\x06";
    const auto gifPath = write("povtrace_palette_test.gif", gif);
    EXPECT_EQ(paletteOf(gifPath), (std::vector<PaletteEntry>{{{1, 2, 3}}, {{4, 5, 6}}}));
    // PNG signature, IHDR (13 bytes, colour type 3), PLTE of one entry; CRCs are not checked.
    const std::string png = std::string("\x89PNG\r\n\x1a\n", 8) + std::string("\0\0\0\x0dIHDR\0\0\0\x01\0\0\0\x01\x08\x03\0\0\0CRC!", 25) +
                            std::string("\0\0\0\x03PLTE\x07\x08\x09" "CRC!", 15);
    const auto pngPath = write("povtrace_palette_test.png", png);
    EXPECT_EQ(paletteOf(pngPath), (std::vector<PaletteEntry>{{{7, 8, 9}}}));
    // A grey PNG (colour type 0) has no table to use.
    std::string grey = png;
    grey[8 + 8 + 9] = 0;
    EXPECT_TRUE(paletteOf(write("povtrace_palette_test_grey.png", grey)).empty());
    std::filesystem::remove(gifPath), std::filesystem::remove(pngPath), std::filesystem::remove(dir / "povtrace_palette_test_grey.png");
}

}  // namespace
}  // namespace povtrace
