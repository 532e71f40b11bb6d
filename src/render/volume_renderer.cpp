#include "render/volume_renderer.h"

#include <array>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/matrix.hpp>

#include "core/input_error.h"
#include "render/gl_state_scope.h"
#include "render/shader_program.h"

namespace voxscope::render {

namespace {

// The unit cube's corners and its 12 triangles, counter-clockwise seen from outside; scaled to
// the extent in the vertex data.
constexpr std::array<glm::vec3, 8> kCorners{{{-0.5f, -0.5f, -0.5f},
                                             {0.5f, -0.5f, -0.5f},
                                             {0.5f, 0.5f, -0.5f},
                                             {-0.5f, 0.5f, -0.5f},
                                             {-0.5f, -0.5f, 0.5f},
                                             {0.5f, -0.5f, 0.5f},
                                             {0.5f, 0.5f, 0.5f},
                                             {-0.5f, 0.5f, 0.5f}}};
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

}  // namespace

VolumeRenderer::VolumeRenderer(std::shared_ptr<VolumeTextures> textures)
    : m_textures(textures ? std::move(textures) : std::make_shared<VolumeTextures>()),
      m_program(buildProgram("volume.vert", "volume.frag")),
      m_boxArray(createVertexArray()),
      m_boxVertices(createBuffer()),
      m_boxIndices(createBuffer()) {
    glBindVertexArray(m_boxArray.id());
    glBindBuffer(GL_ARRAY_BUFFER, m_boxVertices.id());
    glBufferData(GL_ARRAY_BUFFER, sizeof kCorners, kCorners.data(), GL_STATIC_DRAW);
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
    for (const glm::vec3& corner : kCorners) {
        const glm::vec4 clip =
            clipFromLocal * glm::vec4(corner * m_textures->geometry().extent, 1.0f);
        if (clip.w <= 0.0f || clip.z < -clip.w) {
            return true;
        }
    }
    return false;
}

// Skipping is exact either way; it is used where it pays. On llvmpipe the skipping loop costs
// about 18% more per sample (foot.raw, ramp: 690 -> 813 ms) and wins 1.5 to 2.5 times when a
// transfer function leaves space empty (lobster 122 -> 79 ms, cthead16 618 -> 252 ms), so DVR
// skips only when at least kMinEmptyBricks of the bricks are empty. MIP always gains.
bool VolumeRenderer::useSkipping(const core::RenderSettings& settings) const {
    constexpr float kMinEmptyBricks = 0.2f;
    if (!settings.emptySpaceSkipping) {
        return false;
    }
    return settings.mode == core::RenderMode::MaximumIntensityProjection ||
           m_textures->emptyBrickFraction() >= kMinEmptyBricks;
}

void VolumeRenderer::setUniforms(const VolumeView& view,
                                 const core::RenderSettings& settings) const {
    const GLuint p = m_program.id();
    const glm::mat4 clipFromWorld = view.projection * view.view;
    const glm::mat4 scaleToExtent = glm::scale(glm::mat4(1.0f), m_textures->geometry().extent);
    setUniform(p, "clipFromLocal", clipFromWorld * view.worldFromLocal * scaleToExtent);
    setUniform(p, "worldFromClip", glm::inverse(clipFromWorld));
    setUniform(p, "localFromWorld", glm::inverse(view.worldFromLocal));
    setUniform(p, "viewport", glm::vec4(view.viewport));
    setUniform(p, "volumeTexture", 0);
    setUniform(p, "transferTexture", 1);
    setUniform(p, "sceneDepth", 2);
    setUniform(p, "hasSceneDepth", view.sceneDepthTexture != 0 ? 1 : 0);
    const core::VolumeGeometry& geometry = m_textures->geometry();
    const core::ValueDomain domain = m_textures->domain();
    setUniform(p, "valueScale", m_textures->valueScale());
    setUniform(p, "valueDomain", glm::vec2(domain.low, domain.high));
    setUniform(p, "extent", geometry.extent);
    setUniform(p, "dims", geometry.dims);
    setUniform(p, "spacingInMinSpacings", geometry.spacingInMinSpacings);
    setUniform(p, "stepLocal", settings.stepVoxels * geometry.voxelLocal);
    setUniform(p, "stepVoxels", settings.stepVoxels);
    setUniform(p, "gradientStepVoxels", settings.gradientStepVoxels);
    setUniform(p, "shading", settings.shading ? 1 : 0);
    const core::PhongMaterial& m = settings.phong;
    setUniform(p, "phong", glm::vec4(m.ambient, m.diffuse, m.specular, m.shininess));
    setUniform(p, "mode", settings.mode == core::RenderMode::MaximumIntensityProjection ? 1 : 0);
    setUniform(p, "compositing", settings.compositing == core::Compositing::BackToFront ? 1 : 0);
    setUniform(p, "jitter", settings.jitter ? 1 : 0);
    setUniform(p, "skipping", useSkipping(settings) ? 1 : 0);
    setUniform(p, "occupancyTexture", 3);
    setUniform(p, "brickMaxTexture", 4);
    glUniform3iv(glGetUniformLocation(p, "brickCount"), 1,
                 glm::value_ptr(m_textures->brickCount()));
}

void VolumeRenderer::draw(const VolumeView& view, const core::RenderSettings& settings) const {
    const GlStateScope restoreState;
    glUseProgram(m_program.id());
    setUniforms(view, settings);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_3D, m_textures->volumeTexture());
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_1D, m_textures->transferTexture());
    glActiveTexture(GL_TEXTURE2);
    glBindTexture(GL_TEXTURE_2D, view.sceneDepthTexture);
    glActiveTexture(GL_TEXTURE3);
    glBindTexture(GL_TEXTURE_3D, m_textures->occupancyTexture());
    glActiveTexture(GL_TEXTURE4);
    glBindTexture(GL_TEXTURE_3D, m_textures->brickMaxTexture());
    glActiveTexture(GL_TEXTURE0);

    // It is important to choose GL_ONE: the shader's colours are premultiplied by alpha.
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    glDisable(GL_DEPTH_TEST);  // the shader reads the scene depth itself
    glDepthMask(GL_FALSE);
    glEnable(GL_CULL_FACE);
    glCullFace(nearPlaneCutsBox(view) ? GL_FRONT : GL_BACK);

    glBindVertexArray(m_boxArray.id());
    glDrawElements(GL_TRIANGLES, GLsizei(kTriangles.size()), GL_UNSIGNED_BYTE, nullptr);
    glBindVertexArray(0);
    glUseProgram(0);
}

}  // namespace voxscope::render
