#include "render/ray_march_program.h"

#include "core/base/shader_constants.h"

namespace voxscope::render {

namespace {

namespace shader = core::shader;

std::string define(const char* name, int value) {
    return "#define " + std::string(name) + " " + std::to_string(value) + "\n";
}

Program build(const RayMarchVariant& variant) {
    const std::string defines = variant.defines();
    return variant.compute ? buildComputeProgram("volume.comp", defines)
                           : buildProgram("volume.vert", "volume.frag", defines);
}

}  // namespace

std::string RayMarchVariant::defines() const {
    // The shader's mode constants are RenderMode's values (shader_constants_test).
    return define("VOXSCOPE_MODE", int(mode)) +
           define("VOXSCOPE_COMPOSITING", compositing == core::Compositing::BackToFront
                                              ? shader::kCompositingBackToFront
                                              : shader::kCompositingFrontToBack) +
           define("VOXSCOPE_SHADING", shading ? 1 : 0) +
           define("VOXSCOPE_SKIPPING", skipping ? 1 : 0) +
           define("VOXSCOPE_PRECOMPUTED_GRADIENTS", precomputedGradients ? 1 : 0) +
           define("VOXSCOPE_GRADIENT_OPACITY", gradientOpacity ? 1 : 0) +
           define("VOXSCOPE_COMPUTE", compute ? 1 : 0);
}

// The uniforms' initialisers run after m_program's, in declaration order.
RayMarchProgram::RayMarchProgram(const RayMarchVariant& variant) : m_program(build(variant)) {
    GLint current = 0;
    glGetIntegerv(GL_CURRENT_PROGRAM, &current);
    glUseProgram(m_program.id());
    volumeTexture.set(shader::kVolumeTextureUnit);
    transferTexture.set(shader::kTransferTextureUnit);
    sceneDepth.set(shader::kSceneDepthUnit);
    occupancyTexture.set(shader::kOccupancyTextureUnit);
    brickRangeTexture.set(shader::kBrickRangeTextureUnit);
    gradientTexture.set(shader::kGradientTextureUnit);
    target.set(shader::kTargetImageUnit);
    glUseProgram(GLuint(current));
}

}  // namespace voxscope::render
