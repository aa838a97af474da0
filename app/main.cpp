// povtrace: a drop-in for POV-Ray's `povray` command, plus `povtrace compare` to diff against it.

#include "app/compare_command.h"
#include "app/render_command.h"

#include <string>
#include <vector>

int main(int argc, char** argv) {
    std::vector<std::string> arguments(argv + 1, argv + argc);
    if (!arguments.empty() && arguments[0] == "compare")
        return povtrace::runCompare(std::vector<std::string>(arguments.begin() + 1, arguments.end()));
    return povtrace::runRender(arguments);
}
