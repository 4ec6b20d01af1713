// The scene accessors of shared/scene_access.h on the CPU: they read the scene bound to the calling
// thread. Every task of a CPU render binds its integrator's scene for as long as it runs (SceneBinding),
// so several CPU renders may run in one process, on any threads, each seeing only its own scene.
#pragma once
#include <vector>

#include "guide/guide_field.h"
#include "scene/embree_scene.h"
#include "scene/scene_tables.h"
#include "shared/scene_access.h"
#include "skeleton/skeleton_precompute.h"

namespace hollow {

// What the shared headers read on the CPU; any part may be null where the render does not use it.
struct BoundScene {
    const SceneTables* tables = nullptr;
    const EmbreeScene* embree = nullptr;
    const SkeletonPrecompute* skeleton = nullptr;
    const std::vector<gpu::NodeGuide>* nodeGuides = nullptr;
    const GuideField* field = nullptr;
    const gpu::Window* windows = nullptr;  // the frame's (FrameBlock)
};

inline const BoundScene*& threadBoundScene() {
    thread_local const BoundScene* scene = nullptr;
    return scene;
}

// Binds a scene to this thread while in scope. The previous binding comes back at the end: a TBB
// thread waiting in one render may run another render's task in between.
class SceneBinding {
public:
    explicit SceneBinding(const BoundScene& scene) : previous_(threadBoundScene()) { threadBoundScene() = &scene; }
    ~SceneBinding() { threadBoundScene() = previous_; }
    SceneBinding(const SceneBinding&) = delete;
    SceneBinding& operator=(const SceneBinding&) = delete;

private:
    const BoundScene* previous_;
};

}  // namespace hollow

namespace hollow::gpu {

inline const SceneTables& boundTables() { return *threadBoundScene()->tables; }

inline Triangle sceneTriangle(uint i) { return boundTables().triangles[i]; }
inline TriangleShading sceneShading(uint i) { return boundTables().shading[i]; }
inline Material sceneMaterial(uint i) { return boundTables().materials[i]; }
inline Light sceneLight(uint i) { return boundTables().lights[i]; }
inline uint sceneLightCount() { return uint(boundTables().lights.size()); }
inline TextureInfo sceneTexture(uint i) { return boundTables().textures[i]; }
inline uint sceneTexel(uint i) { return boundTables().texels[i]; }
inline vec3 sceneEnvironmentRadiance(uint i) { return boundTables().environmentRadiance[i]; }
inline float sceneEnvironmentCdf(uint i) { return boundTables().environmentCdf[i]; }
inline Window sceneWindow(uint i) { return threadBoundScene()->windows[i]; }
inline bool sceneOccluded(vec3 origin, vec3 direction, float tMax) {
    return threadBoundScene()->embree->occluded(origin, direction, tMax);
}

inline vec3 skeletonImportancePoint(uint node) { return threadBoundScene()->skeleton->importance.points[node]; }
inline NodeGuide skeletonNodeGuide(uint node) { return (*threadBoundScene()->nodeGuides)[node]; }
inline uint packedGridWord(uint g, uint i) {
    const BoundScene& s = *threadBoundScene();
    return g == HOLLOW_GRID_FIELD_ROOT ? s.field->rootGridWords()[i] : s.skeleton->nearestNodeBricks.words[i];
}

inline GuideSpatialNode guideSpatialNode(uint i) { return threadBoundScene()->field->spatialNodes()[i]; }
inline GuideQuadNode guideQuadNode(uint i) { return threadBoundScene()->field->quadNodes()[i]; }

}  // namespace hollow::gpu

#include "shared/camera.h"
#include "shared/field_record.h"
#include "shared/guide_record.h"
#include "shared/path_vertex.h"
#include "shared/vertex_guide.h"
