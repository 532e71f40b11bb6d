// The one executable: a command (info, render, bench, slice, --help) goes to the command line;
// anything else starts the desktop application, once it is clear that it can start.
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <set>
#include <string>
#include <vector>

#include "cli/cli_main.h"
#include "ui/shell/application.h"

namespace {

const std::set<std::string> kCommands{"info",   "render", "bench",    "slice",
                                      "--help", "-h",     "--version"};

bool isCommandLine(int argc, char** argv) { return argc > 1 && kCommands.count(argv[1]) > 0; }

bool isSet(const char* variable) {
    const char* value = std::getenv(variable);
    return value && *value;
}

// Why the application cannot start, in one line, or empty. Qt would otherwise abort (SIGABRT,
// its platform-plugin text) where there is no display, and a mistyped command would be taken
// for a file.
std::string whyNoApplication(int argc, char** argv) {
    const std::string first = argc > 1 ? argv[1] : "";
    const bool fileArgument = !first.empty() && first[0] != '-';
    std::error_code error;
    if (fileArgument && first.rfind("phantom:", 0) != 0 && !std::filesystem::exists(first, error)) {
        return first +
               ": expected a file or a command (info, render, bench, slice; voxscope --help), "
               "found "
               "no such file";
    }
    // QT_QPA_PLATFORM names a platform that needs no display server (offscreen, vnc, ...).
    if (!isSet("DISPLAY") && !isSet("WAYLAND_DISPLAY") && !isSet("QT_QPA_PLATFORM")) {
        return "no display (DISPLAY and WAYLAND_DISPLAY are empty): run the application from a "
               "desktop session or under a virtual one (xvfb-run -a voxscope ...), or use the "
               "commands that need none: info, render, bench, slice";
    }
    return {};
}

}  // namespace

int main(int argc, char** argv) {
    if (isCommandLine(argc, argv)) {
        const std::vector<std::string> args(argv + 1, argv + argc);
        return voxscope::cli::runCli(args, std::cout, std::cerr);
    }
    if (const std::string why = whyNoApplication(argc, argv); !why.empty()) {
        std::cerr << "voxscope: " << why << "\n";
        return 1;
    }
    return voxscope::ui::runApplication(argc, argv);
}
