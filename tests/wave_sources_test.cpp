// The sources of ripples and waves (texture/wave_sources.h) and global_settings { number_of_waves }.

#include "parser/parser.h"
#include "texture/pattern_value.h"
#include "texture/wave_sources.h"
#include "texture/waveforms.h"

#include "tests/scene_text.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <string>

namespace povtrace {
namespace {

ParseResult parse(const std::string& text) { return parseSceneText(text); }

TEST(WaveSources, SourceIDoesNotDependOnHowManyThereAre) {
    const WaveSources three = makeWaveSources(3);
    const WaveSources& ten = defaultWaveSources();
    ASSERT_EQ(three.count(), 3);
    ASSERT_EQ(ten.count(), 10);
    for (std::size_t i = 0; i < 3; ++i) {
        EXPECT_EQ(three.position[i], ten.position[i]);
        EXPECT_EQ(three.frequency[i], ten.frequency[i]);
        EXPECT_NEAR(glm::length(three.position[i]), 1.0, 1e-15);  // on the unit sphere
    }
    // POV-Ray's generator from its seed -560851967: the next state is 0xF45D9D9E, whose high half,
    // shifted as a signed number and masked to 15 bits, is 0x745D.
    EXPECT_NEAR(ten.frequency[0], 0x745D * 0.000030518509476 + 0.01, 1e-15);
}

TEST(WaveSources, NumberOfWavesIsAGlobalSetting) {
    const ParseResult result = parse("global_settings { number_of_waves 3 }");
    EXPECT_EQ(result.scene.globals.numberOfWaves, 3);
    // It once fell through to irid_wavelength, which read its number as a colour.
    EXPECT_EQ(result.scene.globals.iridWavelength, glm::dvec3(0.70, 0.52, 0.48));
    EXPECT_EQ(parse("").scene.globals.numberOfWaves, kDefaultWaveCount);
}

TEST(WaveSources, NoWavesIsChangedToOneWithAWarning) {
    const ParseResult result = parse("global_settings { number_of_waves 0 }");
    EXPECT_EQ(result.scene.globals.numberOfWaves, 1);
    ASSERT_EQ(result.warnings.size(), 1u);
}

TEST(WaveSources, RipplesOfOneWaveIsThatWave) {
    const WaveSources one = makeWaveSources(1);
    LookupSettings settings;
    settings.waves = &one;
    const Pattern ripples = makePattern(PatternKind::Ripples);
    const glm::dvec3 p(0.3, -0.8, 1.1);
    const double wave = cycloidal(glm::length(p - one.position[0]));
    EXPECT_NEAR(patternValue(ripples, p, settings), 0.5 * (1.0 + wave), 1e-14);
    EXPECT_NE(patternValue(ripples, p, settings), patternValue(ripples, p, LookupSettings{}));
}

}  // namespace
}  // namespace povtrace
