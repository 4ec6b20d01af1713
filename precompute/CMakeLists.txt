# The CPU precompute, no Vulkan dependency: usable on its own. Two layers, the lower first:
# scene/ loads glTF and descriptors into scene tables, the BVH and the Embree scene; skeleton/ builds the
# skeleton of the scene's void on top of it (voxels, distance transform, thinning, graph, nearest-node
# grid, importance points, cache). Headers are included by folder: "scene/scene.h", "skeleton/thinning.h".
add_library(hollow_scene STATIC
  scene/scene.cpp
  scene/gltf_accessors.cpp
  scene/gltf_materials.cpp
  scene/gltf_load.cpp
  scene/gltf_prevalidate.cpp
  scene/camera_check.cpp
  scene/scene_descriptor.cpp
  scene/exr_image.cpp
  scene/file_bytes.cpp
  scene/environment_distribution.cpp
  scene/preetham_sky.cpp
  scene/bvh_build.cpp
  scene/wide_bvh.cpp
  scene/scene_tables.cpp
  scene/embree_scene.cpp
  scene/embree_bvh_build.cpp)
target_include_directories(hollow_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(hollow_scene PRIVATE /usr/include/stb)
target_link_libraries(hollow_scene
  PUBLIC hollow_shared_headers
  PRIVATE hollow_warnings TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json embree TBB::tbb OpenEXR::OpenEXR)

add_library(hollow_skeleton STATIC
  skeleton/voxelize.cpp
  skeleton/distance_transform.cpp
  skeleton/simple_points.cpp
  skeleton/thinning.cpp
  skeleton/skeleton_graph.cpp
  skeleton/nearest_node_grid.cpp
  skeleton/nearest_node_bricks.cpp
  skeleton/importance_points.cpp
  skeleton/portals.cpp
  skeleton/windows.cpp
  skeleton/skeleton_precompute.cpp
  skeleton/skeleton_cache.cpp)
target_link_libraries(hollow_skeleton PUBLIC hollow_scene PRIVATE hollow_warnings TBB::tbb)
