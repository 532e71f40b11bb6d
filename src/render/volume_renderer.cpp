#include "render/volume_renderer.h"

#include <array>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/matrix.hpp>
#include <string>

#include "core/base/input_error.h"
#include "core/base/shader_constants.h"
#include "core/scene/primitive_shape.h"
#include "render/gl_state_scope.h"
#include "render/shader_program.h"

namespace voxscope::render {

namespace {

namespace shader = core::shader;

// The unit cube's 12 triangles over core::kUnitCubeCorners, counter-clockwise seen from
// outside; clipFromLocal scales the corners to the volume's extent.
constexpr std::array<GLubyte, 36> kTriangles{
    0, 3, 2, 0, 2, 1,  // -z
    4, 5, 6, 4, 6, 7,  // +z
    0, 4, 7, 0, 7, 3,  // -x
    1, 2, 6, 1, 6, 5,  // +x
    0, 1, 5, 0, 5, 4,  // -y
    3, 7, 6, 3, 6, 2,  // +y
};

void setUniform(GLuint program, const char* name, float value) {
    glUniform1f(glGetUniformLocation(program, name), value);
}
void setUniform(GLuint program, const char* name, int value) {
    glUniform1i(glGetUniformLocation(program, name), value);
}
void setUniform(GLuint program, const char* name, unsigned value) {
    glUniform1ui(glGetUniformLocation(program, name), value);
}
void setUniform(GLuint program, const char* name, glm::vec2 value) {
    glUniform2fv(glGetUniformLocation(program, name), 1, glm::value_ptr(value));
}
void setUniform(GLuint program, const char* name, glm::vec3 value) {
    glUniform3fv(glGetUniformLocation(program, name), 1, glm::value_ptr(value));
}
void setUniform(GLuint program, const char* name, glm::vec4 value) {
    glUniform4fv(glGetUniformLocation(program, name), 1, glm::value_ptr(value));
}
void setUniform(GLuint program, const char* name, const glm::mat4& value) {
    glUniformMatrix4fv(glGetUniformLocation(program, name), 1, GL_FALSE, glm::value_ptr(value));
}

void bindTexture(int unit, GLenum target, GLuint texture) {
    glActiveTexture(GLenum(GL_TEXTURE0 + unit));
    glBindTexture(target, texture);
}

}  // namespace

VolumeRenderer::VolumeRenderer(std::shared_ptr<VolumeTextures> textures)
    : m_textures(textures ? std::move(textures) : std::make_shared<VolumeTextures>()),
      m_boxArray(createVertexArray()),
      m_boxVertices(createBuffer()),
      m_boxIndices(createBuffer()) {
    glBindVertexArray(m_boxArray.id());
    glBindBuffer(GL_ARRAY_BUFFER, m_boxVertices.id());
    glBufferData(GL_ARRAY_BUFFER, sizeof core::kUnitCubeCorners, core::kUnitCubeCorners.data(),
                 GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(glm::vec3), nullptr);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, m_boxIndices.id());
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof kTriangles, kTriangles.data(), GL_STATIC_DRAW);
    glBindVertexArray(0);
}

// True when part of the box lies nearer than the near plane: its front faces are then clipped,
// so the back faces must be rasterised instead (the rays start at the near plane).
bool VolumeRenderer::nearPlaneCutsBox(const VolumeView& view) const {
    const glm::mat4 clipFromLocal = view.projection * view.view * view.worldFromLocal;
    for (const glm::vec3& corner : core::kUnitCubeCorners) {
        const glm::vec4 clip =
            clipFromLocal * glm::vec4(corner * m_textures->geometry().extent, 1.0f);
        if (clip.w <= 0.0f || clip.z < -clip.w) {
            return true;
        }
    }
    return false;
}

// Skipping is exact either way; it is used where it pays. On llvmpipe the brick walk costs
// about half as much again where nothing is empty (foot.raw with the default ramp, unshaded:
// 610-680 -> 920-990 CPU ms a frame) and wins several times when a transfer function leaves
// space empty, so DVR skips only when at least kMinEmptyBricks of the bricks are empty. MIP
// and the isosurface always gain (most bricks of a scan lie on one side of an iso value).
bool VolumeRenderer::useSkipping(const core::RenderSettings& settings) const {
    constexpr float kMinEmptyBricks = 0.2f;
    if (!settings.emptySpaceSkipping) {
        return false;
    }
    return settings.mode == core::RenderMode::MaximumIntensityProjection ||
           settings.mode == core::RenderMode::Isosurface ||
           m_textures->emptyBrickFraction() >= kMinEmptyBricks;
}

// Where the volume was too large for them, the gradients are computed on the fly.
bool VolumeRenderer::usePrecomputedGradients(const core::RenderSettings& settings) const {
    return core::readsPrecomputedGradients(settings) && m_textures->gradientTexture() != 0;
}

void VolumeRenderer::setUniforms(GLuint p, const VolumeView& view,
                                 const core::RenderSettings& settings) const {
    const glm::mat4 clipFromWorld = view.projection * view.view;
    const glm::mat4 scaleToExtent = glm::scale(glm::mat4(1.0f), m_textures->geometry().extent);
    setUniform(p, "clipFromLocal", clipFromWorld * view.worldFromLocal * scaleToExtent);
    setUniform(p, "worldFromClip", glm::inverse(clipFromWorld));
    setUniform(p, "localFromWorld", glm::inverse(view.worldFromLocal));
    setUniform(p, "viewport", glm::vec4(view.viewport));
    setUniform(p, "volumeTexture", shader::kVolumeTextureUnit);
    setUniform(p, "transferTexture", shader::kTransferTextureUnit);
    setUniform(p, "sceneDepth", shader::kSceneDepthUnit);
    setUniform(p, "hasSceneDepth", view.sceneDepthTexture != 0 ? 1 : 0);
    const core::VolumeGeometry& geometry = m_textures->geometry();
    const core::ValueDomain domain = m_textures->domain();
    setUniform(p, "valueScale", m_textures->valueScale());
    setUniform(p, "valueDomain", glm::vec2(domain.low, domain.high));
    // A hair below the largest value, so that the texture's rounding of it still counts.
    setUniform(p, "mipStopValue", m_textures->valueMax() * (1.0f - 1.0f / 65536.0f));
    setUniform(p, "isoValue",
               core::isoStoredValue(settings, m_textures->valueRange(), m_textures->units()));
    setUniform(p, "extent", geometry.extent);
    const core::LocalBox crop = core::croppedBox(geometry.extent, settings.crop);
    setUniform(p, "cropLow", crop.low);
    setUniform(p, "cropHigh", crop.high);
    setUniform(p, "clipEnabled", settings.clip.enabled ? 1 : 0);
    setUniform(p, "clipPlane", glm::vec4(settings.clip.normal, settings.clip.distance));
    setUniform(p, "dims", geometry.dims);
    setUniform(p, "spacingInMinSpacings", geometry.spacingInMinSpacings);
    setUniform(p, "stepLocal", settings.stepVoxels * geometry.voxelLocal);
    setUniform(p, "stepVoxels", settings.stepVoxels);
    setUniform(p, "gradientStepVoxels", settings.gradientStepVoxels);
    const core::PhongMaterial& m = settings.phong;
    setUniform(p, "phong", glm::vec4(m.ambient, m.diffuse, m.specular, m.shininess));
    setUniform(p, "jitter", settings.jitter ? 1 : 0);
    setUniform(p, "jitterFrame", settings.jitterFrame);
    setUniform(p, "occupancyTexture", shader::kOccupancyTextureUnit);
    setUniform(p, "brickRangeTexture", shader::kBrickRangeTextureUnit);
    setUniform(p, "gradientTexture", shader::kGradientTextureUnit);
    setUniform(p, "gradientScale", m_textures->gradientValueRange() / (domain.high - domain.low));
    glUniform3iv(glGetUniformLocation(p, "brickCount"), 1,
                 glm::value_ptr(m_textures->brickCount()));
    if (core::appliesGradientOpacity(settings)) {
        setGradientOpacityUniforms(p, settings.gradientOpacity);
    }
}

// Only the programs that apply gradient opacity have these uniforms.
void VolumeRenderer::setGradientOpacityUniforms(GLuint p,
                                                const core::GradientOpacity& function) const {
    const float dataPerGradient = core::dataGradientPerRendererGradient(
        m_textures->domain(), m_textures->units().scale, m_textures->geometry().minSpacing);
    setUniform(p, "gradientOpacityEntries",
               core::gradientOpacityEntriesPerRendererGradient(function, dataPerGradient));
    static_assert(core::GradientOpacity::kEntryCount % 4 == 0, "whole vec4s of factors");
    glUniform4fv(glGetUniformLocation(p, "gradientOpacityFactors"),
                 core::GradientOpacity::kEntryCount / 4, function.factors().data());
}

GLuint VolumeRenderer::program(const core::RenderSettings& settings) const {
    const bool compute = settings.pipeline == core::Pipeline::Compute;
    const auto define = [](const char* name, int value) {
        return "#define " + std::string(name) + " " + std::to_string(value) + "\n";
    };
    const std::string defines =
        // The shader's mode constants are RenderMode's values (shader_constants_test).
        define("VOXSCOPE_MODE", int(settings.mode)) +
        define("VOXSCOPE_COMPOSITING", settings.compositing == core::Compositing::BackToFront
                                           ? shader::kCompositingBackToFront
                                           : shader::kCompositingFrontToBack) +
        define("VOXSCOPE_SHADING", core::shades(settings) ? 1 : 0) +
        define("VOXSCOPE_SKIPPING", useSkipping(settings) ? 1 : 0) +
        define("VOXSCOPE_PRECOMPUTED_GRADIENTS", usePrecomputedGradients(settings) ? 1 : 0) +
        define("VOXSCOPE_GRADIENT_OPACITY", core::appliesGradientOpacity(settings) ? 1 : 0) +
        define("VOXSCOPE_COMPUTE", compute ? 1 : 0);
    auto found = m_programs.find(defines);
    if (found == m_programs.end()) {
        found = m_programs
                    .emplace(defines, compute ? buildComputeProgram("volume.comp", defines)
                                              : buildProgram("volume.vert", "volume.frag", defines))
                    .first;
    }
    return found->second.id();
}

bool VolumeRenderer::computeAvailable() {
    return epoxy_gl_version() >= 43 || epoxy_has_gl_extension("GL_ARB_compute_shader");
}

void VolumeRenderer::draw(const VolumeView& view, const core::RenderSettings& settings) const {
    const GlStateScope restoreState;
    if (settings.pipeline == core::Pipeline::Compute) {
        drawCompute(view, settings);
    } else {
        drawFragment(view, settings);
    }
    glUseProgram(0);
}

void VolumeRenderer::bindTextures(const VolumeView& view) const {
    bindTexture(shader::kVolumeTextureUnit, GL_TEXTURE_3D, m_textures->volumeTexture());
    bindTexture(shader::kTransferTextureUnit, GL_TEXTURE_1D, m_textures->transferTexture());
    bindTexture(shader::kSceneDepthUnit, GL_TEXTURE_2D, view.sceneDepthTexture);
    bindTexture(shader::kOccupancyTextureUnit, GL_TEXTURE_3D, m_textures->occupancyTexture());
    bindTexture(shader::kBrickRangeTextureUnit, GL_TEXTURE_3D, m_textures->brickRangeTexture());
    bindTexture(shader::kGradientTextureUnit, GL_TEXTURE_3D, m_textures->gradientTexture());
    glActiveTexture(GL_TEXTURE0);
}

void VolumeRenderer::drawFragment(const VolumeView& view,
                                  const core::RenderSettings& settings) const {
    const GLuint program = this->program(settings);
    glUseProgram(program);
    setUniforms(program, view, settings);
    bindTextures(view);

    // It is important to choose GL_ONE: the shader's colours are premultiplied by alpha.
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    glDisable(GL_DEPTH_TEST);  // the shader reads the scene depth itself
    glDepthMask(GL_FALSE);
    glEnable(GL_CULL_FACE);
    glCullFace(nearPlaneCutsBox(view) ? GL_FRONT : GL_BACK);
    // A mirrored node (a patient volume with one flipped axis) turns the box's winding over.
    glFrontFace(glm::determinant(glm::mat3(view.worldFromLocal)) < 0.0f ? GL_CW : GL_CCW);

    glBindVertexArray(m_boxArray.id());
    glDrawElements(GL_TRIANGLES, GLsizei(kTriangles.size()), GL_UNSIGNED_BYTE, nullptr);
    glBindVertexArray(0);
}

void VolumeRenderer::drawCompute(const VolumeView& view,
                                 const core::RenderSettings& settings) const {
    if (!computeAvailable()) {
        throw core::InputError(
            "pipeline compute: expected OpenGL 4.3 compute shaders, found OpenGL " +
            std::string(reinterpret_cast<const char*>(glGetString(GL_VERSION))));
    }
    if (view.colourTexture == 0) {
        throw core::InputError(
            "pipeline compute: expected a colour texture to write, found a target without one");
    }
    const GLuint program = this->program(settings);
    glUseProgram(program);
    setUniforms(program, view, settings);
    setUniform(program, "target", shader::kTargetImageUnit);
    bindTextures(view);
    glBindImageTexture(shader::kTargetImageUnit, view.colourTexture, 0, GL_FALSE, 0, GL_READ_WRITE,
                       GL_RGBA8);

    GLint group[3] = {1, 1, 1};  // volume.comp's local_size
    glGetProgramiv(program, GL_COMPUTE_WORK_GROUP_SIZE, group);
    const glm::ivec4 v = view.viewport;
    glDispatchCompute(GLuint((v.z + group[0] - 1) / group[0]),
                      GLuint((v.w + group[1] - 1) / group[1]), 1);
    // Whatever reads the target next (blits, read-backs, texture fetches, blending) sees the
    // image stores.
    glMemoryBarrier(GL_FRAMEBUFFER_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT |
                    GL_TEXTURE_UPDATE_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
    glBindImageTexture(shader::kTargetImageUnit, 0, 0, GL_FALSE, 0, GL_READ_WRITE, GL_RGBA8);
}

}  // namespace voxscope::render
