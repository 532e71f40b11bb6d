#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <map>
#include <optional>
#include <string>

#include "core/scene/camera.h"
#include "core/scene/render_settings.h"

namespace voxscope::cli {

/// The options render and bench share (contracts section 4), as typed, then checked.
struct RenderOptions {
    std::string source;
    std::string series;                // a DICOM series UID; empty: the series with the most images
    std::string transferFunctionFile;  // empty: the default ramp; "auto": from the histogram
    std::string preset;                // a preset of the --tf file by name; empty: its first
    std::string transferRange;         // --tf-range: empty, "file" or "LO,HI" (data units)
    // The options of core::renderSettingFields() that were given, by option name, as typed;
    // makeRenderJob checks them. The others keep RenderSettings' defaults.
    std::map<std::string, std::string, std::less<>> settings;
    bool shadingGiven = false;  // --shading was on the command line: it overrides a preset's
    // "preset": a Slicer preset's gradientOpacity applies (none without one); "off": never.
    std::string gradientOpacity = "preset";
    std::string size = "512x512";
    std::string projection = "perspective";
    float azimuth = 30.0f;
    float elevation = 20.0f;
    float distance = 3.2f;
    float fov = 30.0f;
    float orthoHeight = 1.5f;
    std::string background = "0,0,0";
    std::string crop = "0,1,0,1,0,1";
    std::string clip;          // empty: none
    std::optional<float> iso;  // data units; none: the middle of the volume's [min, max]
    std::string renderer = "gpu";
    int threads = 0;
    int accumulate = 1;
    bool legend = false;  // render only: the colour legend in the picture
};

/// OpenGL, the fast CPU ray caster, or the CPU reference (the oracle); in --renderer's order.
enum class Renderer { Gpu, Cpu, Reference };

/// The --renderer name of a renderer, as bench reports it.
const char* rendererName(Renderer renderer);

/// What the options mean, after checking.
struct RenderJob {
    core::RenderSettings settings;
    core::OrbitCamera camera;
    int width = 512;
    int height = 512;
    Renderer renderer = Renderer::Gpu;
    int threads = 0;     // CPU renderers: 0 for every core
    int accumulate = 1;  // jittered frames averaged into the picture (1: one plain frame)
};

void addRenderOptions(CLI::App& command, RenderOptions& options);

/// --size's WxH, each from 1 to 16384; throws core::InputError naming --size otherwise.
void parseSize(const std::string& text, int& width, int& height);

/// Checks every option; throws core::InputError naming the option and what was expected.
RenderJob makeRenderJob(const RenderOptions& options);

}  // namespace voxscope::cli
