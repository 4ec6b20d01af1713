// The scene accessors the shared shading headers expect (see shaders/shared/surface.h), reading the CPU
// copy of the scene tables. One CPU render at a time per process: the tables are bound globally, the way
// the GPU binds its buffers.
#pragma once
#include "scene/scene_tables.h"
#include "skeleton/skeleton_precompute.h"

namespace hollow::gpu {

inline const SceneTables*& boundSceneTables() {
    static const SceneTables* tables = nullptr;
    return tables;
}

inline Triangle sceneTriangle(uint i) { return boundSceneTables()->triangles[i]; }
inline TriangleShading sceneShading(uint i) { return boundSceneTables()->shading[i]; }
inline Material sceneMaterial(uint i) { return boundSceneTables()->materials[i]; }
inline Light sceneLight(uint i) { return boundSceneTables()->lights[i]; }
inline uint sceneLightCount() { return uint(boundSceneTables()->lights.size()); }
inline TextureInfo sceneTexture(uint i) { return boundSceneTables()->textures[i]; }

inline const SkeletonPrecompute*& boundSkeleton() {
    static const SkeletonPrecompute* skeleton = nullptr;
    return skeleton;
}

inline const std::vector<NodeGuide>*& boundNodeGuides() {
    static const std::vector<NodeGuide>* guides = nullptr;
    return guides;
}

inline vec3 skeletonImportancePoint(uint node) { return boundSkeleton()->importance.points[node]; }
inline NodeGuide skeletonNodeGuide(uint node) { return (*boundNodeGuides())[node]; }
inline uint skeletonGridWord(uint i) { return boundSkeleton()->nearestNodeBricks.words[i]; }

}  // namespace hollow::gpu

#define HOLLOW_FETCH_TEXEL(i) (::hollow::gpu::boundSceneTables()->texels[i])

#include "shared/camera.h"
#include "shared/guide_record.h"
#include "shared/path_vertex.h"
#include "shared/skeleton_guide.h"
