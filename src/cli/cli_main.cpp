#include "cli/cli_main.h"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <exception>
#include <new>
#include <vector>

#include "cli/bench_command.h"
#include "cli/info_command.h"
#include "cli/render_command.h"
#include "cli/slice_command.h"
#include "core/base/input_error.h"

namespace voxscope::cli {

namespace {

// The contract promises one stderr line per error, whatever the message holds.
void reportError(std::ostream& err, std::string message) {
    std::replace(message.begin(), message.end(), '\n', ' ');
    err << "voxscope: " << message << '\n';
}

// The options given to a command, by their long names.
std::vector<std::string> givenOptions(const CLI::App& command) {
    std::vector<std::string> given;
    for (const CLI::Option* option : command.get_options()) {
        if (option->count() > 0) {
            given.push_back(option->get_name());
        }
    }
    return given;
}

int parseAndRun(std::span<const std::string> args, std::ostream& out, std::ostream& err,
                const ApplicationEntry* application) {
    CLI::App app{
        "Voxscope: a volume viewer for CT, MRI, micro-CT and simulations.\n"
        "Without a command it starts the application with the options below; the\n"
        "commands run without a display.",
        "voxscope"};
    app.set_version_flag("--version", "voxscope 0.1.0");
    app.require_subcommand(0, 1);

    std::string infoSource;
    CLI::App* info = app.add_subcommand("info", "Print a JSON description of a volume");
    info->add_option("FILE", infoSource, "Volume file or DICOM folder, or phantom:NAME[:SIZE]")
        ->required();
    std::string infoSeries;
    info->add_option(
        "--series", infoSeries,
        "DICOM series: UID or UID:stack (default: a file's own stack, a folder's largest)");

    RenderOptions renderOptions;
    std::string renderOutput;
    CLI::App* render = app.add_subcommand("render", "Render a volume to a PNG, without a display");
    addRenderOptions(*render, renderOptions);
    render->get_option("FILE")->required(false);  // or --scene
    render->add_option("--scene", renderOptions.scene,
                       "Render this scene file's perspective view (its volume, transfer "
                       "function, settings and primitives) instead of FILE; camera options "
                       "override its camera");
    render->add_option("-o,--output", renderOutput, "The PNG to write")->required();
    render->add_flag("--legend", renderOptions.legend,
                     "Draw the transfer function's colour legend at the right, with values in "
                     "data units");

    RenderOptions benchOptions;
    int benchFrames = 20;
    CLI::App* bench = app.add_subcommand("bench", "Time rendering; print one JSON object");
    addRenderOptions(*bench, benchOptions);
    bench->add_option("--frames", benchFrames, "Timed frames after one warm-up frame");

    SliceOptions sliceOptions;
    CLI::App* slice = app.add_subcommand("slice", "Write one slice of a volume as a PNG");
    addSliceOptions(*slice, sliceOptions);

    if (application) {
        application->declareOptions(app);
    }

    // CLI11 parses the arguments in reverse order when given a vector.
    std::vector<std::string> reversed(args.rbegin(), args.rend());
    try {
        app.parse(reversed);
    } catch (const CLI::ParseError& e) {
        if (e.get_exit_code() == 0) {  // --help or --version
            return app.exit(e, out, err);
        }
        reportError(err, e.what());
        return 1;
    }

    if (*info) {
        runInfo(infoSource, out, infoSeries);
        return 0;
    }
    if (*render) {
        renderOptions.given = givenOptions(*render);
        runRender(renderOptions, renderOutput, err);
        return 0;
    }
    if (*slice) {
        runSlice(sliceOptions);
        return 0;
    }
    if (*bench) {
        runBench(benchOptions, benchFrames, out);
        return 0;
    }
    if (application) {
        return application->start();
    }
    out << app.help();
    return 0;
}

}  // namespace

int runCli(std::span<const std::string> args, std::ostream& out, std::ostream& err,
           const ApplicationEntry* application) {
    try {
        return parseAndRun(args, out, err, application);
    } catch (const core::InputError& e) {
        reportError(err, e.what());
    } catch (const std::bad_alloc&) {
        reportError(err, "out of memory");
    } catch (const std::exception& e) {
        reportError(err, std::string("internal error: ") + e.what());
    }
    return 1;
}

}  // namespace voxscope::cli
