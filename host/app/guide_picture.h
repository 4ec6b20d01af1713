// `hollow render --guide-at X,Y,Z`: what the guide field holds at one point, as a picture. Two panels
// over the equal-area square of directions (x = (cos theta + 1) / 2 left to right, y = phi / 2 pi top to
// bottom, world axes): the prior the field started from, then what the render learned, each as
// log(1 + density) scaled to its own largest, with a grey gap between them. Where the point's leaf has a
// portal, the panels show the density the render samples: the quadtree's and, by the portal's share,
// the portal's as seen from the point (its rectangle's directions).
#pragma once
#include <cstdint>
#include <optional>
#include <string>

#include <glm/glm.hpp>

#include "film/film_io.h"
#include "guide/guide_field.h"
#include "skeleton/skeleton_precompute.h"

namespace hollow {

// The field's entry for a point: its skeleton node's (the node grid's cell holding it), or the one
// root of a field over the scene (skeleton null). nullopt outside the skeleton's grid.
std::optional<std::uint32_t> fieldEntryAt(const SkeletonPrecompute* skeleton, glm::vec3 p);

// The guide density of spatial leaf `leaf` seen from p, at position s of the square, per unit area of
// the square (a uniform distribution is 1 everywhere): its quadtree's, mixed with its portal's where it
// has one by the portal's share (path_vertex.h fieldDensity), with no cosine bound (no surface).
float guideSquareDensity(const GuideField& field, std::uint32_t leaf, glm::vec3 p, glm::vec2 s);

struct GuidePicture {
    Image image;
    std::uint32_t leaf = 0;          // the learned field's leaf holding the point
    float guideProbability = 0.0f;   // its c
    float outgoingRadiance = 0.0f;   // its L_o
};

// prior: the field before any record; learned: the render's. panelSize pixels per panel side.
GuidePicture guidePicture(const GuideField& prior, const GuideField& learned, std::uint32_t entry, glm::vec3 p,
                          std::uint32_t panelSize);

// "X,Y,Z" -> the point; throws std::runtime_error naming the flag.
glm::vec3 parsePoint(const std::string& flag, const std::string& text);

}  // namespace hollow
