# Scene loading, BVH and (later) the skeleton precompute. No Vulkan dependency: usable on its own.
add_library(hollow_scene STATIC
  scene.cpp
  gltf_accessors.cpp
  gltf_materials.cpp
  gltf_load.cpp
  gltf_prevalidate.cpp
  camera_check.cpp
  scene_descriptor.cpp
  bvh_build.cpp
  scene_tables.cpp
  embree_scene.cpp
  voxelize.cpp
  distance_transform.cpp
  simple_points.cpp
  thinning.cpp
  skeleton_graph.cpp
  nearest_node_grid.cpp
  nearest_node_bricks.cpp
  importance_points.cpp
  skeleton_precompute.cpp
  skeleton_cache.cpp)
target_include_directories(hollow_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(hollow_scene PRIVATE /usr/include/stb)
target_link_libraries(hollow_scene
  PUBLIC hollow_shared_headers
  PRIVATE hollow_warnings TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json embree TBB::tbb)
