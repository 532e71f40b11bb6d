#include "render/volume_renderer.h"

#include <array>
#include <glm/gtc/matrix_transform.hpp>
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

void VolumeRenderer::setUniforms(const RayMarchProgram& p, const VolumeView& view,
                                 const core::RenderSettings& settings) const {
    const glm::mat4 clipFromWorld = view.projection * view.view;
    const glm::mat4 scaleToExtent = glm::scale(glm::mat4(1.0f), m_textures->geometry().extent);
    p.clipFromLocal.set(clipFromWorld * view.worldFromLocal * scaleToExtent);
    p.worldFromClip.set(glm::inverse(clipFromWorld));
    p.localFromWorld.set(glm::inverse(view.worldFromLocal));
    p.viewport.set(glm::vec4(view.viewport));
    p.hasSceneDepth.set(view.sceneDepthTexture != 0);
    const core::VolumeGeometry& geometry = m_textures->geometry();
    const core::ValueDomain domain = m_textures->domain();
    p.valueScale.set(m_textures->valueScale());
    p.valueDomain.set(glm::vec2(domain.low, domain.high));
    // A hair below the largest value, so that the texture's rounding of it still counts.
    p.mipStopValue.set(m_textures->valueMax() * (1.0f - 1.0f / 65536.0f));
    p.isoValue.set(core::isoStoredValue(settings, m_textures->valueRange(), m_textures->units()));
    p.extent.set(geometry.extent);
    const core::LocalBox crop = core::croppedBox(geometry.extent, settings.crop);
    p.cropLow.set(crop.low);
    p.cropHigh.set(crop.high);
    p.clipEnabled.set(settings.clip.enabled);
    p.clipPlane.set(glm::vec4(settings.clip.normal, settings.clip.distance));
    p.dims.set(geometry.dims);
    p.spacingInMinSpacings.set(geometry.spacingInMinSpacings);
    p.stepLocal.set(settings.stepVoxels * geometry.voxelLocal);
    p.stepVoxels.set(settings.stepVoxels);
    p.gradientStepVoxels.set(settings.gradientStepVoxels);
    const core::PhongMaterial& m = settings.phong;
    p.phong.set(glm::vec4(m.ambient, m.diffuse, m.specular, m.shininess));
    p.jitter.set(settings.jitter);
    p.jitterFrame.set(settings.jitterFrame);
    p.gradientScale.set(m_textures->gradientValueRange() / (domain.high - domain.low));
    p.brickCount.set(m_textures->brickCount());
    if (core::appliesGradientOpacity(settings)) {
        setGradientOpacityUniforms(p, settings.gradientOpacity);
    }
}

// Only the programs that apply gradient opacity have these uniforms.
void VolumeRenderer::setGradientOpacityUniforms(const RayMarchProgram& p,
                                                const core::GradientOpacity& function) const {
    const float dataPerGradient = core::dataGradientPerRendererGradient(
        m_textures->domain(), m_textures->units().scale, m_textures->geometry().minSpacing);
    p.gradientOpacityEntries.set(
        core::gradientOpacityEntriesPerRendererGradient(function, dataPerGradient));
    static_assert(core::GradientOpacity::kEntryCount % 4 == 0, "whole vec4s of factors");
    p.gradientOpacityFactors.set(function.factors());
}

RayMarchVariant VolumeRenderer::variant(const core::RenderSettings& settings) const {
    return {.mode = settings.mode,
            .compositing = settings.compositing,
            .shading = core::shades(settings),
            .skipping = useSkipping(settings),
            .precomputedGradients = usePrecomputedGradients(settings),
            .gradientOpacity = core::appliesGradientOpacity(settings),
            .compute = settings.pipeline == core::Pipeline::Compute};
}

const RayMarchProgram& VolumeRenderer::useProgram(const core::RenderSettings& settings) const {
    const RayMarchVariant key = variant(settings);
    auto found = m_programs.find(key);
    if (found == m_programs.end()) {
        found = m_programs.emplace(key, RayMarchProgram(key)).first;
    }
    glUseProgram(found->second.id());
    return found->second;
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
    setUniforms(useProgram(settings), view, settings);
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
    const RayMarchProgram& program = useProgram(settings);
    setUniforms(program, view, settings);
    bindTextures(view);
    glBindImageTexture(shader::kTargetImageUnit, view.colourTexture, 0, GL_FALSE, 0, GL_READ_WRITE,
                       GL_RGBA8);

    GLint group[3] = {1, 1, 1};  // volume.comp's local_size
    glGetProgramiv(program.id(), GL_COMPUTE_WORK_GROUP_SIZE, group);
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
