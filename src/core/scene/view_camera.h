#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "core/scene/camera.h"

namespace voxscope::core {

/// Which way a viewport looks. Perspective orbits; the three orthographic views look along a
/// world axis and only pan and zoom.
enum class ViewKind { Perspective, Top, Front, Side };

const char* viewKindName(ViewKind kind);

/// A viewport's camera. Perspective is an OrbitCamera (contracts section 1). Top looks down -Y
/// with -Z up the screen and +X to the right; Front looks along -Z with +Y up and +X right;
/// Side looks along -X from +X with +Y up and -Z to the right. All keep `target` centred.
struct ViewCamera {
    ViewKind kind = ViewKind::Perspective;
    OrbitCamera orbit;  // perspective: all of it; orthographic: target, distance, orthoHeight

    static ViewCamera standard(ViewKind kind);

    glm::vec3 eye() const;
    glm::vec3 up() const;
    glm::mat4 viewMatrix() const;
    glm::mat4 projectionMatrix(float aspect) const;

    /// Perspective only: turn by degrees (azimuth, elevation); elevation stays within +-89.
    void orbitBy(float azimuthDeg, float elevationDeg);
    /// Moves the target so the scene follows the mouse: pixels in a viewport `heightPixels` tall.
    void panByPixels(glm::vec2 pixels, float heightPixels);
    /// factor > 1 zooms in (closer, or a smaller ortho height).
    void zoomBy(float factor);
    /// Centres on a sphere of this radius so that it fills most of a view of this aspect
    /// (width over height): it fits the narrower of the two fields of view.
    void frame(glm::vec3 centre, float radius, float aspect = 1.0f);
    /// The world height the view shows at the target's depth.
    float visibleHeight() const;
};

}  // namespace voxscope::core
