#include "app/reference_renderer.h"

#include <cstdint>
#include <cstdio>
#include <fcntl.h>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

namespace povtrace {

namespace {

// FNV-1a: small, stable across builds and machines, and enough to tell cached pictures apart.
struct Fingerprint {
    std::uint64_t value = 1469598103934665603ull;
    void add(std::string_view bytes) {
        for (unsigned char c : bytes) value = (value ^ c) * 1099511628211ull;
        value = (value ^ 0xff) * 1099511628211ull;  // a separator, so "ab"+"c" differs from "a"+"bc"
    }
    std::string hex() const {
        char text[17];
        std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(value));
        return text;
    }
};

std::string readWhole(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

std::string povrayIdentity() {
    // The installed binary's size and time stand for its version: a new POV-Ray means new references.
    struct stat info{};
    for (const char* dir : {"/usr/bin/povray", "/usr/local/bin/povray"})
        if (stat(dir, &info) == 0) return std::to_string(info.st_size) + ":" + std::to_string(info.st_mtime);
    return "povray";
}

std::string lastLines(const std::string& text, int count) {
    std::size_t pos = text.size();
    for (int i = 0; i <= count && pos != std::string::npos && pos > 0; ++i) pos = text.rfind('\n', pos - 1);
    return pos == std::string::npos ? text : text.substr(pos + 1);
}

// Runs `arguments` with `folder` as the working directory, output to `logFile`; returns the exit status.
int run(const std::vector<std::string>& arguments, const std::filesystem::path& folder,
        const std::filesystem::path& logFile) {
    const pid_t child = fork();
    if (child < 0) throw std::runtime_error("cannot start povray: fork failed");
    if (child == 0) {
        const int log = open(logFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (log >= 0) {
            dup2(log, 1);
            dup2(log, 2);
        }
        const int nothing = open("/dev/null", O_RDONLY);
        if (nothing >= 0) dup2(nothing, 0);
        if (chdir(folder.c_str()) != 0) _exit(126);
        std::vector<char*> argv;
        for (const auto& a : arguments) argv.push_back(const_cast<char*>(a.c_str()));
        argv.push_back(nullptr);
        execvp(argv[0], argv.data());
        _exit(127);
    }
    int status = 0;
    while (waitpid(child, &status, 0) < 0) {
    }
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

}  // namespace

std::filesystem::path renderReference(const ReferenceRequest& request, const std::filesystem::path& scratch) {
    const auto scene = std::filesystem::absolute(request.scene);
    std::filesystem::path cached;
    if (!request.cacheFolder.empty()) {
        Fingerprint key;
        key.add(povrayIdentity());
        for (const auto& s : request.switches) key.add(s);
        key.add(scene.filename().string());
        for (const auto& input : request.inputs) key.add(readWhole(input));
        std::filesystem::create_directories(request.cacheFolder);
        cached = request.cacheFolder / (scene.stem().string() + "-" + key.hex() + ".png");
        if (std::filesystem::exists(cached)) return cached;
    }

    const auto picture = std::filesystem::absolute(scratch / request.pictureName);
    const auto log = scratch / "povray.log";
    std::vector<std::string> arguments{"povray"};
    arguments.insert(arguments.end(), request.switches.begin(), request.switches.end());
    // Ours come last so that they win: the scene, a PNG of our choosing, and no display window.
    arguments.push_back("+I" + scene.string());
    arguments.push_back("+O" + std::filesystem::absolute(scratch / "povray.png").string());
    arguments.push_back("+FN");
    arguments.push_back("-D");
    arguments.push_back("-P");
    const int status = run(arguments, scene.parent_path(), log);
    if (status == 127) throw std::runtime_error("cannot run 'povray': is POV-Ray 3.7 installed?");
    if (status != 0 || !std::filesystem::exists(picture))
        throw std::runtime_error("POV-Ray failed on " + scene.string() + " (exit status " + std::to_string(status) +
                                 "):\n" + lastLines(readWhole(log), 12));
    if (cached.empty()) return picture;
    const auto partial = cached.string() + ".partial" + std::to_string(getpid());
    std::filesystem::copy_file(picture, partial, std::filesystem::copy_options::overwrite_existing);
    std::filesystem::rename(partial, cached);
    return cached;
}

}  // namespace povtrace
