// Whether the camera stands inside a closed object (or outside a scene modelled from inside): rays cast
// from it in all directions mostly meet the back of surfaces. Such a render shows the inside of a wall
// or nothing, so the renderer says why before it starts.
#pragma once
#include <optional>
#include <string>

#include "scene/scene.h"

namespace hollow {

// A message when at least 90% of 256 rays from the camera that hit anything hit a back face first.
std::optional<std::string> cameraInsideGeometry(const Scene& scene, const Camera& camera);

// A message when every light is at infinity (environment, sun, directional) yet none of 1024 diffuse
// random walks of up to 16 bounces from the camera leaves the scene: a closed scene the sky cannot light.
std::optional<std::string> closedToLightsAtInfinity(const Scene& scene, const Camera& camera);

}  // namespace hollow
