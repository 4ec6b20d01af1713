// Draws a skeleton graph over a rendered image through the scene's camera (the paper's Figure 3).
#pragma once
#include "film/film_io.h"
#include "film/integrator_settings.h"
#include "skeleton/skeleton_graph.h"

namespace hollow {

// Edges in yellow, node -> importance point segments (if given) in cyan. No depth test: the whole graph
// shows, as a see-through overlay.
void drawSkeletonOverlay(Image& image, const IntegratorSettings& camera, const SkeletonGraph& graph,
                         const std::vector<glm::vec3>* importancePoints);

}  // namespace hollow
