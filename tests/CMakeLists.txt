find_package(GTest REQUIRED)
include(GoogleTest)

set(HOLLOW_TEST_ENV
  "VK_DRIVER_FILES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json"
  "VK_ICD_FILENAMES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json"
  "LP_NUM_THREADS=2")

# Tests that need a Vulkan device (lavapipe in CI); the validation layer is always on in them.
add_executable(hollow_gpu_tests
  gpu/gpu_test.cpp
  gpu/furnace_test.cpp
  gpu/bvh_embree_test.cpp)
target_link_libraries(hollow_gpu_tests PRIVATE hollow_render hollow_warnings GTest::gtest_main)
target_compile_definitions(hollow_gpu_tests PRIVATE HOLLOW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(hollow_gpu_tests
  PROPERTIES ENVIRONMENT "${HOLLOW_TEST_ENV}" LABELS gpu TIMEOUT 600
  DISCOVERY_TIMEOUT 60)

# CPU-only tests: scene loading, layouts, sampling math.
add_executable(hollow_tests
  scene_load_test.cpp)
target_link_libraries(hollow_tests PRIVATE hollow_scene hollow_warnings GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(hollow_tests PRIVATE HOLLOW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(hollow_tests PROPERTIES LABELS cpu TIMEOUT 300 DISCOVERY_TIMEOUT 60)
