// global_settings { radiosity { ... } }: POV-Ray 3.7's radiosity settings, with its checks.

#include "parser/parser.h"

namespace povtrace {

void Parser::parseRadiositySettings(const Token& keyword) {
    expect(TokenKind::LeftBrace, "after 'radiosity'");
    RadiositySettings settings;
    for (;;) {
        const Token token = take();
        if (token.is(TokenKind::RightBrace)) break;
        switch (token.kind == TokenKind::Keyword ? token.keyword : Keyword::None) {
        case Keyword::AdcBailout: settings.adcBailout = parseFloat(); break;
        case Keyword::AlwaysSample: settings.alwaysSample = parseOptionalSwitch(); break;
        case Keyword::Brightness: settings.brightness = parseFloat(); break;
        case Keyword::Count_:
            settings.count = int(parseFloat());
            if (accept(TokenKind::Comma)) settings.directionPoolSize = int(parseFloat());
            break;
        case Keyword::ErrorBound: settings.errorBound = parseFloat(); break;
        case Keyword::GrayThreshold: settings.grayThreshold = parseFloat(); break;
        case Keyword::LowErrorFactor: settings.lowErrorFactor = parseFloat(); break;
        case Keyword::MaxSample: settings.maxSample = parseFloat(); break;
        case Keyword::MaximumReuse:
            settings.maximumReuse = parseFloat();
            settings.maximumReuseSet = true;
            break;
        case Keyword::MinimumReuse:
            settings.minimumReuse = parseFloat();
            settings.minimumReuseSet = true;
            break;
        case Keyword::NearestCount:
            settings.nearestCount = int(parseFloat());
            if (accept(TokenKind::Comma)) settings.adaptiveCoverage = int(parseFloat());
            break;
        case Keyword::RecursionLimit: settings.recursionLimit = int(parseFloat()); break;
        case Keyword::Normal: settings.normal = parseOptionalSwitch(); break;
        case Keyword::Media: settings.media = parseOptionalSwitch(); break;
        case Keyword::Subsurface: settings.subsurface = parseOptionalSwitch(); break;
        case Keyword::PretraceStart: settings.pretraceStart = parseFloat(); break;
        case Keyword::PretraceEnd: settings.pretraceEnd = parseFloat(); break;
        case Keyword::Importance: settings.defaultImportance = parseFloat(); break;
        case Keyword::Brilliance: parseOptionalSwitch(); break;  // not in POV-Ray 3.7.0's picture
        case Keyword::SaveFile:
        case Keyword::LoadFile: parseString(); break;  // 3.6's cache files: the picture does not change
        default: reject(token, "a radiosity setting or '}'");
        }
    }
    // POV-Ray's limits and its repairs of settings that contradict each other.
    if (settings.recursionLimit < 1) settings.recursionLimit = 1;
    if (settings.recursionLimit > 20) settings.recursionLimit = 20;
    if (settings.nearestCount < 1) settings.nearestCount = 1;
    if (settings.nearestCount > 20) settings.nearestCount = 20;
    if (settings.count < 1) settings.count = 1;
    if (settings.pretraceEnd > settings.pretraceStart)
        throw SceneError(keyword.location, "Radiosity pretrace end must be smaller than or equal to pretrace start.");
    if (settings.minimumReuse > settings.maximumReuse * 0.5) {
        if (!settings.minimumReuseSet) settings.minimumReuse = settings.maximumReuse * 0.5;
        else if (!settings.maximumReuseSet) settings.maximumReuse = settings.minimumReuse * 2.0;
    }
    scene_.globals.radiosity = settings;
}

}  // namespace povtrace
