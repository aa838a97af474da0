#include "render/dispersion.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace povtrace {
namespace {

constexpr double kViolet = 380.0;
constexpr double kRed = 730.0;
constexpr double kSpectrumWidth = kRed - kViolet;
constexpr double kSpectrumCentre = (kViolet + kRed) / 2.0;

// POV-Ray 3.7's hue integral: its older per-band hue formula, taken as made for a display gamma of
// 1.8, linearised and integrated over wavelength. One row per 5 nm from 375 nm.
constexpr double kTableStart = 375.0;
constexpr double kTableStep = 5.0;
constexpr std::array<std::array<double, 3>, 74> kHueIntegral{{
    {0.0000, 0.0000, 0.0000}, {0.0009, 0.0000, 0.0038}, {0.0029, 0.0000, 0.0113}, {0.0058, 0.0000, 0.0222},  // 375-390
    {0.0094, 0.0000, 0.0363}, {0.0135, 0.0000, 0.0534}, {0.0178, 0.0000, 0.0734}, {0.0223, 0.0000, 0.0960},  // 395-410
    {0.0267, 0.0000, 0.1210}, {0.0308, 0.0000, 0.1482}, {0.0344, 0.0000, 0.1775}, {0.0374, 0.0000, 0.2085},  // 415-430
    {0.0394, 0.0000, 0.2412}, {0.0404, 0.0000, 0.2753}, {0.0404, 0.0000, 0.3106}, {0.0404, 0.0000, 0.3470},  // 435-450
    {0.0404, 0.0000, 0.3841}, {0.0404, 0.0000, 0.4219}, {0.0404, 0.0000, 0.4600}, {0.0404, 0.0000, 0.4984},  // 455-470
    {0.0404, 0.0000, 0.5368}, {0.0404, 0.0000, 0.5750}, {0.0404, 0.0000, 0.6128}, {0.0404, 0.0000, 0.6500},  // 475-490
    {0.0404, 0.0000, 0.6864}, {0.0404, 0.0045, 0.7218}, {0.0404, 0.0131, 0.7560}, {0.0404, 0.0256, 0.7888},  // 495-510
    {0.0404, 0.0417, 0.8200}, {0.0404, 0.0612, 0.8494}, {0.0404, 0.0839, 0.8768}, {0.0404, 0.1095, 0.9020},  // 515-530
    {0.0404, 0.1378, 0.9248}, {0.0404, 0.1684, 0.9449}, {0.0404, 0.2013, 0.9623}, {0.0404, 0.2360, 0.9767},  // 535-550
    {0.0404, 0.2724, 0.9878}, {0.0404, 0.3102, 0.9956}, {0.0404, 0.3492, 0.9997}, {0.0404, 0.3891, 1.0000},  // 555-570
    {0.0429, 0.4297, 1.0000}, {0.0502, 0.4707, 1.0000}, {0.0620, 0.5119, 1.0000}, {0.0780, 0.5530, 1.0000},  // 575-590
    {0.0979, 0.5937, 1.0000}, {0.1215, 0.6340, 1.0000}, {0.1483, 0.6733, 1.0000}, {0.1781, 0.7117, 1.0000},  // 595-610
    {0.2105, 0.7487, 1.0000}, {0.2454, 0.7841, 1.0000}, {0.2823, 0.8178, 1.0000}, {0.3210, 0.8494, 1.0000},  // 615-630
    {0.3611, 0.8786, 1.0000}, {0.4024, 0.9054, 1.0000}, {0.4446, 0.9293, 1.0000}, {0.4873, 0.9501, 1.0000},  // 635-650
    {0.5302, 0.9677, 1.0000}, {0.5731, 0.9817, 1.0000}, {0.6155, 0.9919, 1.0000}, {0.6573, 0.9981, 1.0000},  // 655-670
    {0.6982, 1.0000, 1.0000}, {0.7377, 1.0000, 1.0000}, {0.7756, 1.0000, 1.0000}, {0.8116, 1.0000, 1.0000},  // 675-690
    {0.8454, 1.0000, 1.0000}, {0.8767, 1.0000, 1.0000}, {0.9052, 1.0000, 1.0000}, {0.9306, 1.0000, 1.0000},  // 695-710
    {0.9525, 1.0000, 1.0000}, {0.9707, 1.0000, 1.0000}, {0.9849, 1.0000, 1.0000}, {0.9947, 1.0000, 1.0000},  // 715-730
    {0.9998, 1.0000, 1.0000}, {1.0000, 1.0000, 1.0000},                                                      // 735-740
}};

}  // namespace

glm::dvec3 spectralHueIntegral(double wavelength) {
    const double last = double(kHueIntegral.size() - 1);
    double offset = std::clamp((wavelength - kTableStart) / kTableStep, 0.0, last);
    const int row = std::min(int(offset), int(kHueIntegral.size()) - 2);
    offset -= row;
    const auto& a = kHueIntegral[std::size_t(row)];
    const auto& b = kHueIntegral[std::size_t(row) + 1];
    return (1.0 - offset) * glm::dvec3(a[0], a[1], a[2]) + offset * glm::dvec3(b[0], b[1], b[2]);
}

SpectralBand SpectralBand::of(int band, int bands) {
    // Single precision, as POV-Ray keeps them: the indices then agree to the last bit.
    return {float(kViolet + kSpectrumWidth * ((float(band) + 0.5f) / float(bands))), float(kSpectrumWidth / float(bands))};
}

double SpectralBand::ior(double ior, double dispersion) const {
    return ior * std::pow(dispersion, -(double(wavelength) - kSpectrumCentre) / kSpectrumWidth);
}

glm::dvec3 SpectralBand::hue() const {
    const double half = double(bandwidth) / 2.0;
    return (spectralHueIntegral(wavelength + half) - spectralHueIntegral(wavelength - half)) *
           (kSpectrumWidth / double(bandwidth));
}

}  // namespace povtrace
