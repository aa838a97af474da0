// global_settings { photons { } }.

#include "parser/parser.h"

namespace povtrace {

// photons { spacing F | count N [gather MIN, MAX] [media STEPS [, FACTOR]] [jitter F]
//           [max_trace_level N] [adc_bailout F] [save_file S | load_file S] [autostop F]
//           [expand_thresholds F, N] [radius [F] [, F] [, F] [, F]] }
void Parser::parsePhotonSettings(PhotonSettings& photons) {
    expect(TokenKind::LeftBrace, "after 'photons'");
    for (;;) {
        const Token token = take();
        if (token.is(TokenKind::RightBrace)) return;
        // What the photon pass does not do yet: media photons, photon map files.
        if (token.is(Keyword::Media) || token.is(Keyword::SaveFile) || token.is(Keyword::LoadFile))
            notRendered(token.location, "photons " + token.text);
        switch (token.kind == TokenKind::Keyword ? token.keyword : Keyword::None) {
        case Keyword::Spacing: photons.spacing = parseFloat(); break;
        case Keyword::Count_: photons.count = int(parseFloat()); break;
        case Keyword::Gather:
            photons.gatherMin = int(parseFloat());
            acceptComma();
            photons.gatherMax = int(parseFloat());
            break;
        case Keyword::Media:
            photons.mediaSteps = int(parseFloat());
            if (accept(TokenKind::Comma)) photons.mediaFactor = parseFloat();
            break;
        case Keyword::Jitter: photons.jitter = parseFloat(); break;
        case Keyword::MaxTraceLevel: photons.maxTraceLevel = int(parseFloat()); break;
        case Keyword::AdcBailout: photons.adcBailout = parseFloat(); break;
        case Keyword::SaveFile: photons.saveFile = parseString(); break;
        case Keyword::LoadFile: photons.loadFile = parseString(); break;
        case Keyword::Autostop: photons.autostop = parseFloat(); break;
        case Keyword::ExpandThresholds:
            photons.expandTolerance = parseFloat();
            acceptComma();
            photons.expandMin = int(parseFloat());
            break;
        case Keyword::Radius: {
            // Up to four numbers, any of them left out: the gather radius and its multiplier, then
            // the same for media.
            double* fields[] = {&photons.gatherRadius, &photons.gatherRadiusMultiplier, &photons.mediaGatherRadius,
                                &photons.mediaGatherRadiusMultiplier};
            for (int i = 0; i < 4; ++i) {
                if (beginsFloat(peekOperator())) *fields[i] = parseFloat();
                if (i < 3 && !accept(TokenKind::Comma)) break;
            }
            break;
        }
        default: reject(token, "a photons setting or '}'");
        }
    }
}

}  // namespace povtrace
