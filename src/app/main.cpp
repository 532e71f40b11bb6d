// The one executable: a command (info, render, bench, --help) goes to the command line;
// anything else starts the desktop application.
#include <iostream>
#include <set>
#include <string>
#include <vector>

#include "cli/cli_main.h"
#include "ui/application.h"

namespace {

bool isCommandLine(int argc, char** argv) {
    static const std::set<std::string> kCommands{"info",   "render", "bench",
                                                 "--help", "-h",     "--version"};
    return argc > 1 && kCommands.count(argv[1]) > 0;
}

}  // namespace

int main(int argc, char** argv) {
    if (isCommandLine(argc, argv)) {
        const std::vector<std::string> args(argv + 1, argv + argc);
        return voxscope::cli::runCli(args, std::cout, std::cerr);
    }
    return voxscope::ui::runApplication(argc, argv);
}
