#pragma once
// The scene povtrace renders when it is given none: scenes/showcase.pov, built into the executable so
// that it works from any folder.

#include <string_view>

namespace povtrace {
extern const std::string_view kDefaultScene;
}
