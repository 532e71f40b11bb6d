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

// An empty 1x1x1 volume, so that a renderer without a volume still draws well-defined nothing.
core::Volume placeholderVolume() {
    core::Volume volume({1, 1, 1}, glm::vec3(1.0f), core::VoxelType::UInt8);
    volume.voxels8()[0] = 0;
    volume.updateValueRange();
    return volume;
}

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

VolumeRenderer::VolumeRenderer()
    : m_program(buildProgram("volume.vert", "volume.frag")),
      m_boxArray(createVertexArray()),
      m_boxVertices(createBuffer()),
      m_boxIndices(createBuffer()),
      m_transferTexture(createTexture()),
      m_geometry(placeholderVolume()) {
    glBindVertexArray(m_boxArray.id());
    glBindBuffer(GL_ARRAY_BUFFER, m_boxVertices.id());
    glBufferData(GL_ARRAY_BUFFER, sizeof kCorners, kCorners.data(), GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(glm::vec3), nullptr);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, m_boxIndices.id());
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof kTriangles, kTriangles.data(), GL_STATIC_DRAW);
    glBindVertexArray(0);

    glBindTexture(GL_TEXTURE_1D, m_transferTexture.id());
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA32F, core::kTransferEntryCount, 0, GL_RGBA, GL_FLOAT,
                 core::TransferFunction().data());
    setVolume(placeholderVolume());
}

void VolumeRenderer::setVolume(const core::Volume& volume) {
    GLint maxSize = 0;
    glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &maxSize);
    const glm::ivec3 dims = volume.dims();
    if (dims.x > maxSize || dims.y > maxSize || dims.z > maxSize) {
        throw core::InputError("volume: expected at most " + std::to_string(maxSize) +
                               " voxels a side (GL_MAX_3D_TEXTURE_SIZE), found " +
                               std::to_string(dims.x) + "x" + std::to_string(dims.y) + "x" +
                               std::to_string(dims.z));
    }
    const bool eightBit = volume.type() == core::VoxelType::UInt8;
    Texture texture = createTexture();
    glBindTexture(GL_TEXTURE_3D, texture.id());
    for (const GLenum wrap : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R}) {
        glTexParameteri(GL_TEXTURE_3D, wrap, GL_CLAMP_TO_EDGE);
    }
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);  // rows of odd byte counts are packed tight
    glTexImage3D(GL_TEXTURE_3D, 0, eightBit ? GL_R8 : GL_R16, dims.x, dims.y, dims.z, 0, GL_RED,
                 eightBit ? GL_UNSIGNED_BYTE : GL_UNSIGNED_SHORT, volume.bytes().data());
    m_volumeTexture = std::move(texture);
    m_geometry = core::VolumeGeometry(volume);
    m_valueScale = eightBit ? 255.0f : 65535.0f;
    m_domain = core::defaultValueDomain(volume);
}

void VolumeRenderer::setTransferFunction(const core::TransferFunction& transferFunction) {
    glBindTexture(GL_TEXTURE_1D, m_transferTexture.id());
    glTexSubImage1D(GL_TEXTURE_1D, 0, 0, core::kTransferEntryCount, GL_RGBA, GL_FLOAT,
                    transferFunction.data());
}

// True when part of the box lies nearer than the near plane: its front faces are then clipped,
// so the back faces must be rasterised instead (the rays start at the near plane).
bool VolumeRenderer::nearPlaneCutsBox(const VolumeView& view) const {
    const glm::mat4 clipFromLocal = view.projection * view.view * view.worldFromLocal;
    for (const glm::vec3& corner : kCorners) {
        const glm::vec4 clip = clipFromLocal * glm::vec4(corner * m_geometry.extent, 1.0f);
        if (clip.w <= 0.0f || clip.z < -clip.w) {
            return true;
        }
    }
    return false;
}

void VolumeRenderer::setUniforms(const VolumeView& view,
                                 const core::RenderSettings& settings) const {
    const GLuint p = m_program.id();
    const glm::mat4 clipFromWorld = view.projection * view.view;
    const glm::mat4 scaleToExtent = glm::scale(glm::mat4(1.0f), m_geometry.extent);
    setUniform(p, "clipFromLocal", clipFromWorld * view.worldFromLocal * scaleToExtent);
    setUniform(p, "worldFromClip", glm::inverse(clipFromWorld));
    setUniform(p, "localFromWorld", glm::inverse(view.worldFromLocal));
    setUniform(p, "viewport", glm::vec4(view.viewport));
    setUniform(p, "volumeTexture", 0);
    setUniform(p, "transferTexture", 1);
    setUniform(p, "sceneDepth", 2);
    setUniform(p, "hasSceneDepth", view.sceneDepthTexture != 0 ? 1 : 0);
    setUniform(p, "valueScale", m_valueScale);
    setUniform(p, "valueDomain", glm::vec2(m_domain.low, m_domain.high));
    setUniform(p, "extent", m_geometry.extent);
    setUniform(p, "dims", m_geometry.dims);
    setUniform(p, "spacingInMinSpacings", m_geometry.spacingInMinSpacings);
    setUniform(p, "stepLocal", settings.stepVoxels * m_geometry.voxelLocal);
    setUniform(p, "stepVoxels", settings.stepVoxels);
    setUniform(p, "gradientStepVoxels", settings.gradientStepVoxels);
    setUniform(p, "shading", settings.shading ? 1 : 0);
    const core::PhongMaterial& m = settings.phong;
    setUniform(p, "phong", glm::vec4(m.ambient, m.diffuse, m.specular, m.shininess));
    setUniform(p, "mode", settings.mode == core::RenderMode::MaximumIntensityProjection ? 1 : 0);
    setUniform(p, "compositing", settings.compositing == core::Compositing::BackToFront ? 1 : 0);
    setUniform(p, "jitter", settings.jitter ? 1 : 0);
}

void VolumeRenderer::draw(const VolumeView& view, const core::RenderSettings& settings) const {
    const GlStateScope restoreState;
    glUseProgram(m_program.id());
    setUniforms(view, settings);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_3D, m_volumeTexture.id());
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_1D, m_transferTexture.id());
    glActiveTexture(GL_TEXTURE2);
    glBindTexture(GL_TEXTURE_2D, view.sceneDepthTexture);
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
