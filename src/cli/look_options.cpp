#include "cli/look_options.h"

namespace voxscope::cli {

void addLookOptions(CLI::App& command, std::string& transferFunction, std::string& preset,
                    std::string& transferRange, std::string_view withoutTf) {
    command.add_option("--tf", transferFunction,
                       "Transfer function: a ParaView preset (.json), a 3D Slicer presets.xml "
                       "(data units; its lighting too), or auto (made from the volume's "
                       "histogram); without it, " +
                           std::string(withoutTf));
    command.add_option(
        "--preset", preset,
        "The preset of the --tf file with this name (default: the first); a "
        "Slicer preset's lighting comes with it (in render and bench, unless --shading "
        "is given)");
    command.add_option("--tf-range", transferRange,
                       "The data-unit range the transfer function covers: LO,HI, or file (a "
                       "ParaView preset's x values as data units, e.g. Hounsfield units); "
                       "default the volume's [min, max], onto which a preset is stretched");
}

void addLookOptions(CLI::App& command, core::LookOptions& look, std::string_view withoutTf) {
    addLookOptions(command, look.transferFunction, look.preset, look.transferRange, withoutTf);
}

}  // namespace voxscope::cli
