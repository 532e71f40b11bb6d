// The one executable: it hands argv to the command line, which runs a command or (once the
// desktop application exists) starts the GUI.
#include <iostream>
#include <string>
#include <vector>

#include "cli/cli_main.h"

int main(int argc, char** argv) {
    const std::vector<std::string> args(argv + 1, argv + argc);
    return voxscope::cli::runCli(args, std::cout, std::cerr);
}
