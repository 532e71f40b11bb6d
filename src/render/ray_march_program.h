#pragma once

#include <compare>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <span>
#include <string>
#include <vector>

#include "core/scene/render_settings.h"
#include "render/shader_program.h"

namespace voxscope::render {

/// One variant of the ray-march program: the compile-time switches of ray_march.glsl.
struct RayMarchVariant {
    core::RenderMode mode = core::RenderMode::DirectVolumeRendering;
    core::Compositing compositing = core::Compositing::FrontToBack;
    bool shading = false;
    bool skipping = false;
    bool precomputedGradients = false;
    bool gradientOpacity = false;
    bool compute = false;  // volume.comp (OpenGL 4.3), else volume.vert + volume.frag

    /// The #define lines of the switches, prepended to each shader file.
    std::string defines() const;
    friend auto operator<=>(const RayMarchVariant&, const RayMarchVariant&) = default;
};

/// A linked ray-march program with a typed setter for each of its uniforms, each location
/// looked up once here rather than by name at every draw. The samplers and the compute
/// target are set to their units here, once. Every method needs the context current that
/// made it; set() needs the program current (glUseProgram(id())).
class RayMarchProgram {
private:
    // Before the uniforms: their initialisers use them.
    Program m_program;
    std::vector<std::string> m_names;

    template <class T>
    Uniform<T> find(const char* name) {
        m_names.emplace_back(name);
        return Uniform<T>(m_program.id(), name);
    }

public:
    /// Compiles and links the variant; throws core::InputError as buildProgram does.
    explicit RayMarchProgram(const RayMarchVariant& variant);

    GLuint id() const { return m_program.id(); }
    /// The GLSL names of the uniforms below (a GL test compares them with the linked ones).
    std::span<const std::string> uniformNames() const { return m_names; }

    // volume.vert and ray_setup.glsl: the camera, the viewport and the scene's depth.
    const Uniform<glm::mat4> clipFromLocal = find<glm::mat4>("clipFromLocal");
    const Uniform<glm::mat4> worldFromClip = find<glm::mat4>("worldFromClip");
    const Uniform<glm::mat4> localFromWorld = find<glm::mat4>("localFromWorld");
    const Uniform<glm::vec4> viewport = find<glm::vec4>("viewport");
    const Uniform<bool> jitter = find<bool>("jitter");
    const Uniform<unsigned> jitterFrame = find<unsigned>("jitterFrame");
    const Uniform<bool> hasSceneDepth = find<bool>("hasSceneDepth");
    // ray_march.glsl: the volume, its value mapping and geometry.
    const Uniform<float> valueScale = find<float>("valueScale");
    const Uniform<glm::vec2> valueDomain = find<glm::vec2>("valueDomain");
    const Uniform<float> mipStopValue = find<float>("mipStopValue");
    const Uniform<glm::vec3> extent = find<glm::vec3>("extent");
    const Uniform<glm::vec3> dims = find<glm::vec3>("dims");
    const Uniform<glm::vec3> spacingInMinSpacings = find<glm::vec3>("spacingInMinSpacings");
    const Uniform<glm::ivec3> brickCount = find<glm::ivec3>("brickCount");
    const Uniform<float> gradientScale = find<float>("gradientScale");
    // ray_march.glsl: the render settings.
    const Uniform<float> stepLocal = find<float>("stepLocal");
    const Uniform<float> stepVoxels = find<float>("stepVoxels");
    const Uniform<float> gradientStepVoxels = find<float>("gradientStepVoxels");
    const Uniform<glm::vec4> phong = find<glm::vec4>("phong");
    const Uniform<glm::vec3> cropLow = find<glm::vec3>("cropLow");
    const Uniform<glm::vec3> cropHigh = find<glm::vec3>("cropHigh");
    const Uniform<bool> clipEnabled = find<bool>("clipEnabled");
    const Uniform<glm::vec4> clipPlane = find<glm::vec4>("clipPlane");
    const Uniform<float> isoValue = find<float>("isoValue");
    const Uniform<std::span<const float>> gradientOpacityFactors =
        find<std::span<const float>>("gradientOpacityFactors");
    const Uniform<float> gradientOpacityEntries = find<float>("gradientOpacityEntries");
    // Texture and image units, set by the constructor.
    const Uniform<int> volumeTexture = find<int>("volumeTexture");
    const Uniform<int> transferTexture = find<int>("transferTexture");
    const Uniform<int> sceneDepth = find<int>("sceneDepth");
    const Uniform<int> occupancyTexture = find<int>("occupancyTexture");
    const Uniform<int> brickRangeTexture = find<int>("brickRangeTexture");
    const Uniform<int> gradientTexture = find<int>("gradientTexture");
    const Uniform<int> target = find<int>("target");  // volume.comp's image
};

}  // namespace voxscope::render
