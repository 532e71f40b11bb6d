// The one executable: one command line (cli::runCli) holds the commands (info, render, bench,
// slice) and the desktop application's own options; without a command the application starts,
// once it is clear that it can.
#include <CLI/CLI.hpp>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "cli/cli_main.h"
#include "cli/look_options.h"
#include "ui/shell/application.h"

namespace {

bool isSet(const char* variable) {
    const char* value = std::getenv(variable);
    return value && *value;
}

void declareApplicationOptions(CLI::App& app, voxscope::ui::StartOptions& options) {
    app.add_option("FILE", options.file,
                   "The application: a volume to open (default: the built-in phantom)");
    app.add_option("--scene", options.scene, "The application: open this scene file");
    app.add_option("--screenshot", options.screenshot,
                   "The application: save a picture of the window once it has drawn, then quit");
    voxscope::cli::addLookOptions(app, options.look,
                                  "what the volume starts with (auto for a volume alone, its own "
                                  "for a scene; with --tf-range alone, auto over that range)");
    app.add_option("--renderer", options.renderer,
                   "How the application's views draw: auto (the default: OpenGL 3.3 on a GPU, "
                   "the fast CPU ray caster where OpenGL is missing or a software rasteriser "
                   "such as llvmpipe), gpu (OpenGL wherever it works, software too) or cpu")
        ->check(CLI::IsMember({"auto", "gpu", "cpu"}));
}

// Why the application cannot start, in one line, or empty. Qt would otherwise abort (SIGABRT,
// its platform-plugin text) where there is no display, and a mistyped command would be taken
// for a file.
std::string whyNoApplication(const std::string& file) {
    std::error_code error;
    if (!file.empty() && file.rfind("phantom:", 0) != 0 && !std::filesystem::exists(file, error)) {
        return file +
               ": expected a file or a command (info, render, bench, slice; voxscope --help), "
               "found no such file";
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
    voxscope::ui::StartOptions options;
    const voxscope::cli::ApplicationEntry application{
        [&](CLI::App& app) { declareApplicationOptions(app, options); },
        [&] {
            if (const std::string why = whyNoApplication(options.file); !why.empty()) {
                std::cerr << "voxscope: " << why << "\n";
                return 1;
            }
            // Only the program's name: the command line is parsed already.
            int qtArgc = 1;
            return voxscope::ui::runApplication(qtArgc, argv, options);
        }};
    const std::vector<std::string> args(argv + 1, argv + argc);
    return voxscope::cli::runCli(args, std::cout, std::cerr, &application);
}
