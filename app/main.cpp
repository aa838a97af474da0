// povtrace: a drop-in for POV-Ray's `povray` command, plus `povtrace compare` to diff against it.

#include "app/compare_command.h"
#include "app/render_command.h"

#include <iostream>
#include <string>
#include <vector>

namespace {

constexpr const char* kUsage = R"(usage: povtrace [switches] [scene.pov] [file.ini ...]
       povtrace compare scene.pov [switches] [--tolerance T] [--max-fraction F]
                        [--sheet FILE] [--reference-cache DIR]

Switches are POV-Ray's: +Iscene.pov +Oout.png +W320 +H240 +A0.3 +AM2 +R3 +J -J +WT4 +Lpath
+FN +FN16 +FT +FP +FE +FH +UA +D -D +V -V +P +K1.0 +SR +ER +SC +EC Declare=Name=Value.
With no scene, povtrace renders its built-in showcase scene.
)";

}  // namespace

int main(int argc, char** argv) {
    std::vector<std::string> arguments(argv + 1, argv + argc);
    if (!arguments.empty() && (arguments[0] == "--help" || arguments[0] == "-h" || arguments[0] == "help")) {
        std::cout << kUsage;
        return 0;
    }
    if (!arguments.empty() && arguments[0] == "compare")
        return povtrace::runCompare(std::vector<std::string>(arguments.begin() + 1, arguments.end()));
    return povtrace::runRender(arguments);
}
