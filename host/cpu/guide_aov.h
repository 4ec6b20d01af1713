// Debug images of what the skeleton guide does at each pixel's first vertex (`hollow render --aov`):
// the lobe axis toward the importance point as a colour, the nearest node as a hashed colour, the
// selection probability c after the visibility test, and the lobe exponent s as log2(s) / 5 (2 -> 0.2,
// 8 -> 0.6, 32 -> 1). Computed by the CPU backend's code path, which uses the same shared headers as the
// kernels, so it shows what either backend does.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "cpu/cpu_integrator.h"
#include "film/film_io.h"

namespace hollow {

enum class GuideAov { Importance, Node, Probability, Exponent };

// "importance", "node", "c" or "s"; nullopt for anything else.
std::optional<GuideAov> parseGuideAov(const std::string& name);
const char* guideAovName(GuideAov aov);

Image guideAovImage(GuideAov aov, const std::vector<PrimaryGuide>& guides, std::uint32_t width, std::uint32_t height);

// render.png + "c" -> render.c.png: the AOV sits beside the image it explains, in the same format.
std::string guideAovPath(const std::string& output, GuideAov aov);

}  // namespace hollow
