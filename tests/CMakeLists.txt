find_package(GTest REQUIRED)
include(GoogleTest)

set(HOLLOW_TEST_ENV
  "VK_DRIVER_FILES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json"
  "VK_ICD_FILENAMES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json"
  "LP_NUM_THREADS=2")

# Tests that need a Vulkan device (lavapipe in CI); the validation layer is always on in them.
# Test files mirror the sources they test (tests/skeleton/ tests precompute/skeleton/, ...); support/
# holds the helpers, corpus/, fuzz/ and cli/ the tests of whole commands. Included from tests/: "support/gpu_test.h".
hollow_add_shaders(TARGET hollow_test_shaders SOURCES support/trace_test_rays.comp)
add_executable(hollow_gpu_tests
  support/gpu_test.cpp
  support/gpu_ray_tracer.cpp
  support/block_comparison_test.cpp
  gpu/furnace_test.cpp
  gpu/bvh_embree_test.cpp
  gpu/nee_convergence_test.cpp
  vk/environment_test.cpp
  gpu/determinism_test.cpp
  gpu/backend_agreement_test.cpp
  gpu/skeleton_sampling_test.cpp
  gpu/guide_field_render_test.cpp
  gpu/environment_light_test.cpp
  gpu/large_scene_test.cpp
  gpu/sample_passes_test.cpp
  support/gltf_fixtures.cpp)
target_include_directories(hollow_gpu_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hollow_gpu_tests PRIVATE hollow_app hollow_test_shaders hollow_warnings GTest::gtest_main)
target_compile_definitions(hollow_gpu_tests PRIVATE HOLLOW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(hollow_gpu_tests
  PROPERTIES ENVIRONMENT "${HOLLOW_TEST_ENV}" LABELS gpu TIMEOUT 600
  DISCOVERY_TIMEOUT 60)

# Host code that needs no device: the benchmark's metrics, adaptive guiding's learner.
add_executable(hollow_host_tests app/bench/image_metrics_test.cpp film/adaptive_guide_test.cpp
  film/sampler_spec_test.cpp cpu/cpu_integrator_test.cpp
  app/film_resume_test.cpp app/guide_picture_test.cpp corpus/malformed_input_test.cpp fuzz/fuzz_regressions_test.cpp
  guide/directional_quadtree_test.cpp guide/field_record_share_test.cpp guide/field_trial_test.cpp guide/guide_field_test.cpp guide/guide_field_sampling_test.cpp
  guide/pass_records_test.cpp guide/sun_patch_test.cpp
  guide/guided_roulette_test.cpp scene/byte_archive_test.cpp scene/environment_sampling_test.cpp shared/light_groups_test.cpp
  support/chi_square.cpp)
target_link_libraries(hollow_host_tests PRIVATE hollow_app hollow_warnings GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(hollow_host_tests PRIVATE HOLLOW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(hollow_host_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
gtest_discover_tests(hollow_host_tests PROPERTIES LABELS cpu TIMEOUT 120 DISCOVERY_TIMEOUT 60)

# CPU-only tests: scene loading, layouts, sampling math.
# Where glslang's scalar layout puts every member of shared/layout.h, for layout_test.cpp.
set(GLSL_OFFSETS ${CMAKE_CURRENT_BINARY_DIR}/include/generated/glsl_layout_offsets.h)
add_custom_command(
  OUTPUT ${GLSL_OFFSETS}
  COMMAND ${CMAKE_COMMAND} -DGLSLANG=${GLSLANG_VALIDATOR} -DSHADERS=${PROJECT_SOURCE_DIR}/shaders
          -DOUT=${GLSL_OFFSETS} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/layout_reflection
          -P ${CMAKE_CURRENT_SOURCE_DIR}/shared/glsl_layout_offsets.cmake
  DEPENDS ${PROJECT_SOURCE_DIR}/shaders/shared/layout.h ${PROJECT_SOURCE_DIR}/shaders/shared/glsl_cpp.h
          ${CMAKE_CURRENT_SOURCE_DIR}/shared/glsl_layout_offsets.cmake
  COMMENT "glslang reflection of shared/layout.h"
  VERBATIM)
add_executable(hollow_tests
  support/gltf_fixtures.cpp
  scene/gltf_load_test.cpp
  scene/scene_descriptor_test.cpp
  scene/preetham_sky_test.cpp
  scene/bvh_build_quality_test.cpp
  tools/generated_scenes_test.cpp
  shared/bsdf_test.cpp
  shared/layout_test.cpp
  ${GLSL_OFFSETS}
  support/chi_square.cpp
  shared/sampling_chi_square_test.cpp
  shared/portal_sampling_test.cpp
  shared/window_sampling_test.cpp
  shared/pixel_samples_test.cpp
  support/void_grids.cpp
  skeleton/simple_points_test.cpp
  skeleton/distance_transform_test.cpp
  skeleton/thinning_test.cpp
  skeleton/skeleton_precompute_test.cpp
  skeleton/skeleton_cache_test.cpp
  skeleton/portals_test.cpp
  skeleton/windows_test.cpp
  skeleton/nearest_node_bricks_test.cpp)
target_include_directories(hollow_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/include)
target_link_libraries(hollow_tests PRIVATE hollow_skeleton hollow_warnings GTest::gtest_main nlohmann_json::nlohmann_json TBB::tbb
  OpenEXR::OpenEXR)
target_compile_definitions(hollow_tests PRIVATE HOLLOW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(hollow_tests PROPERTIES LABELS cpu TIMEOUT 300 DISCOVERY_TIMEOUT 60)

# Command-line behaviour: clean errors that name the file and element, never a crash.
set(HOLLOW_BIN $<TARGET_FILE:hollow>)
set(EXPECT_FAILURE ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect_failure.sh)
set(BAD_INPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/bad_input)
file(MAKE_DIRECTORY ${BAD_INPUT_DIR})
file(WRITE ${BAD_INPUT_DIR}/broken.json "{\"gltf\": ")
file(WRITE ${BAD_INPUT_DIR}/wrong_type.json "{\"gltf\": \"../../../scenes/furnace/furnace.gltf\", \"render\": {\"spp\": -3}}")
set(ASSIMP_GLTF /usr/share/assimp/models/glTF2)
function(hollow_cli_failure name regex)
  add_test(NAME cli.${name} COMMAND ${EXPECT_FAILURE} ${regex} ${HOLLOW_BIN} ${ARGN})
  set_tests_properties(cli.${name} PROPERTIES LABELS cli TIMEOUT 120 ENVIRONMENT "${HOLLOW_TEST_ENV}")
endfunction()
hollow_cli_failure(missing_file "does not exist" render --spp 1 /nonexistent/scene.gltf)
hollow_cli_failure(broken_json "broken.json: json: parse error" render --spp 1 ${BAD_INPUT_DIR}/broken.json)
hollow_cli_failure(wrong_type "wrong_type.json: render.spp: expected an integer" render --spp 1 ${BAD_INPUT_DIR}/wrong_type.json)
hollow_cli_failure(bad_resolution "--res 0x5" render --res 0x5 ${PROJECT_SOURCE_DIR}/scenes/furnace/furnace.json)
hollow_cli_failure(guided_roulette_needs_field "--roulette guided needs --sampler guide, ppg or bsdf" render --spp 1 --res 8x8 --sampler mis --roulette guided ${PROJECT_SOURCE_DIR}/scenes/furnace/furnace.json)
hollow_cli_failure(aov_needs_skeleton "--aov and --guide-ply show the skeleton guide: they need --sampler skeleton or mis" render --spp 1 --res 8x8 --sampler bsdf --aov c ${PROJECT_SOURCE_DIR}/scenes/furnace/furnace.json)
hollow_cli_failure(guide_at_needs_field "--guide-at shows the learned guide field: it needs --sampler guide or ppg" render --spp 1 --res 8x8 --sampler bsdf --guide-at 0,0,0 ${PROJECT_SOURCE_DIR}/scenes/furnace/furnace.json)
hollow_cli_failure(bad_guide_at "--guide-at 1,2: expected X,Y,Z" render --spp 1 --res 8x8 --sampler ppg --guide-at 1,2 ${PROJECT_SOURCE_DIR}/scenes/furnace/furnace.json)
hollow_cli_failure(auto_needs_mis "--c-skel auto needs --sampler mis" render --spp 1 --res 8x8 --sampler skeleton --c-skel auto ${PROJECT_SOURCE_DIR}/scenes/furnace/furnace.json)
hollow_cli_failure(c_skel_needs_mis "--c-skel 0.3 needs --sampler mis" render --spp 1 --res 8x8 --sampler guide --c-skel 0.3 ${PROJECT_SOURCE_DIR}/scenes/furnace/furnace.json)
hollow_cli_failure(s_needs_lobe "--s needs --sampler mis or skeleton" render --spp 1 --res 8x8 --sampler bsdf --s 4 ${PROJECT_SOURCE_DIR}/scenes/furnace/furnace.json)
hollow_cli_failure(bad_c_skel "--c-skel 1.5: expected a number in \\[0, 1\\] or auto" render --spp 1 --res 8x8 --c-skel 1.5 ${PROJECT_SOURCE_DIR}/scenes/furnace/furnace.json)
hollow_cli_failure(bad_output_extension "output must end in .exr or .png" render --spp 1 --res 8x8 --out x.jpg ${PROJECT_SOURCE_DIR}/scenes/furnace/furnace.json)
if(EXISTS ${ASSIMP_GLTF})
  hollow_cli_failure(index_out_of_range "IndexOutOfRange.gltf: meshes\\[0\\].primitives\\[0\\]: index 255" render --spp 1 ${ASSIMP_GLTF}/IndexOutOfRange/IndexOutOfRange.gltf)
  hollow_cli_failure(missing_bin "BoxTextured.gltf: gltf: File not found" render --spp 1 ${ASSIMP_GLTF}/MissingBin/BoxTextured.gltf)
  hollow_cli_failure(infinite_positions "BoxWithInfinites.glb: accessors\\[2\\]: element 0 is not finite" render --spp 1 ${ASSIMP_GLTF}/BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb)
  hollow_cli_failure(recursive_nodes "RecursiveNodes.gltf: nodes\\[0\\]: node hierarchy has a cycle" render --spp 1 ${ASSIMP_GLTF}/RecursiveNodes/RecursiveNodes.gltf)
  hollow_cli_failure(no_light "Box.*: lights: the scene has no light" render --spp 1 ${ASSIMP_GLTF}/BoxTextured-glTF/BoxTextured.gltf)
endif()

add_test(NAME cli.render_smoke COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/render_smoke.sh ${HOLLOW_BIN}
  ${PROJECT_SOURCE_DIR}/scenes/cornell-box/cornell-box.json ${CMAKE_CURRENT_BINARY_DIR}/smoke)
set_tests_properties(cli.render_smoke PROPERTIES LABELS "cli;gpu" TIMEOUT 300 ENVIRONMENT "${HOLLOW_TEST_ENV}")

# `hollow compare`: the bench's metrics of a render against a reference; a reference of another size refused.
add_test(NAME cli.compare COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/compare.sh ${HOLLOW_BIN}
  ${PROJECT_SOURCE_DIR}/scenes/cornell-box/cornell-box.json ${CMAKE_CURRENT_BINARY_DIR}/compare)
set_tests_properties(cli.compare PROPERTIES LABELS cli TIMEOUT 120 ENVIRONMENT "${HOLLOW_TEST_ENV}")

# SIGINT writes the image and a film; --resume and `hollow merge` of shards equal the uninterrupted render.
add_test(NAME cli.interrupt_resume COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/interrupt_resume.sh ${HOLLOW_BIN}
  ${PROJECT_SOURCE_DIR}/scenes/cornell-box/cornell-box.json ${CMAKE_CURRENT_BINARY_DIR}/interrupt)
set_tests_properties(cli.interrupt_resume PROPERTIES LABELS cli TIMEOUT 300 ENVIRONMENT "${HOLLOW_TEST_ENV}")
# tools/slurm on a single-node Slurm started by the test: shards merged, and a requeued shard, equal one render.
add_test(NAME cli.slurm_farm COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/slurm_farm.sh ${HOLLOW_BIN}
  ${PROJECT_SOURCE_DIR}/scenes/cornell-box/cornell-box.json ${CMAKE_CURRENT_BINARY_DIR}/slurm_farm)
set_tests_properties(cli.slurm_farm PROPERTIES LABELS "cli;farm" TIMEOUT 900 SKIP_RETURN_CODE 77
  ENVIRONMENT "${HOLLOW_TEST_ENV}")

# Limits: a buffer beyond the device's maxStorageBufferRange, a voxel grid beyond memory, lights of zero
# area or power: each refused naming the file, the element and the numbers, never a black image.
hollow_cli_failure(buffer_beyond_device_limit "buffer 'film sums' needs 256 MiB .* allows at most 128 MiB .*maxStorageBufferRange"
  render --spp 1 --res 4096x4096 --quiet ${PROJECT_SOURCE_DIR}/scenes/furnace/furnace.json)
set_tests_properties(cli.buffer_beyond_device_limit PROPERTIES LABELS "cli;gpu")
hollow_cli_failure(grid_too_large "voxel grid: .* cells exceed the limit of 2147483648. lower --grid-max or raise --voxel-size"
  precompute --voxel-size 0.0003 --no-cache ${PROJECT_SOURCE_DIR}/scenes/cornell-box/cornell-box.json)
file(WRITE ${BAD_INPUT_DIR}/zero_area_light.json "{\"gltf\": \"${PROJECT_SOURCE_DIR}/scenes/cornell-box/cornell-box.gltf\", \"lights\": [{\"type\": \"rect\", \"corner\": [0, 1, 0], \"edge_u\": [1, 0, 0], \"edge_v\": [2, 0, 0], \"radiance\": [5, 5, 5]}]}")
hollow_cli_failure(zero_area_light "zero_area_light.json: lights\\[0\\]: edge_u and edge_v span zero area"
  render --spp 1 --res 8x8 --backend cpu ${BAD_INPUT_DIR}/zero_area_light.json)
file(WRITE ${BAD_INPUT_DIR}/zero_power_light.json "{\"gltf\": \"${PROJECT_SOURCE_DIR}/scenes/cornell-box/cornell-box.gltf\", \"lights\": [{\"type\": \"point\", \"position\": [0, 1, 0], \"intensity\": [0, 0, 0]}]}")
hollow_cli_failure(zero_power_light "zero_power_light.json: lights\\[0\\]: a light with zero intensity emits nothing"
  render --spp 1 --res 8x8 --backend cpu ${BAD_INPUT_DIR}/zero_power_light.json)

# A Vulkan error mid-render (an injected device loss) saves the last film copy and exits 4.
add_test(NAME cli.device_lost COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/device_lost.sh ${HOLLOW_BIN}
  ${PROJECT_SOURCE_DIR}/scenes/cornell-box/cornell-box.json ${CMAKE_CURRENT_BINARY_DIR}/device_lost)
set_tests_properties(cli.device_lost PROPERTIES LABELS "cli;gpu" TIMEOUT 300 ENVIRONMENT "${HOLLOW_TEST_ENV}")

# The per-scene benchmark's quick mode writes every output, and they parse.
add_test(NAME cli.bench_quick COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/bench_quick.sh ${HOLLOW_BIN}
  ${CMAKE_CURRENT_BINARY_DIR}/bench_quick)
set_tests_properties(cli.bench_quick PROPERTIES LABELS "cli;gpu" TIMEOUT 600 ENVIRONMENT "${HOLLOW_TEST_ENV}")

# `hollow throughput` prints paths/s and traversal rays/s of both backends, for the same ray count.
add_test(NAME cli.throughput_columns COMMAND ${HOLLOW_BIN} throughput --validate --width 64 --height 64 --spp 1
  ${PROJECT_SOURCE_DIR}/scenes/cornell-box/cornell-box.json)
set_tests_properties(cli.throughput_columns PROPERTIES LABELS "cli;gpu" TIMEOUT 120 ENVIRONMENT "${HOLLOW_TEST_ENV}"
  PASS_REGULAR_EXPRESSION "gpu Mray/s +cpu Mray/s.*cornell-box +32 +1 +[0-9.]+ +[0-9.]+ +[0-9.]+ +0\\.0[1-9][0-9]+ +0\\.0[1-9][0-9]+ +(0\\.0[1-9]|0\\.[1-9][0-9]|[1-9][0-9]*\\.[0-9][0-9]) +(0\\.0[1-9]|0\\.[1-9][0-9]|[1-9][0-9]*\\.[0-9][0-9])")

# --help documents every flag of `render`.
add_test(NAME cli.render_help COMMAND ${HOLLOW_BIN} render --help)
set_tests_properties(cli.render_help PROPERTIES LABELS cli
  PASS_REGULAR_EXPRESSION "--spp.*--time.*--res.*--seed.*--max-depth.*--nee.*--out.*--aov.*--guide-at.*--backend.*--sampler.*--c-skel.*--s .*--skeleton-grid.*--device.*--max-paths-per-pass.*--samples.*--film.*--checkpoint-every.*--resume.*--validate.*--quiet")

# The skeleton commands produce their report and PLY files.
add_test(NAME cli.precompute_json COMMAND ${HOLLOW_BIN} precompute ${PROJECT_SOURCE_DIR}/scenes/corridor-1/corridor-1.json
  --grid-max 64 --json --no-cache)
set_tests_properties(cli.precompute_json PROPERTIES LABELS cli TIMEOUT 120
  PASS_REGULAR_EXPRESSION "\"independent_cycles\": 0")
add_test(NAME cli.skeleton_ply COMMAND ${HOLLOW_BIN} skeleton ${PROJECT_SOURCE_DIR}/scenes/corridor-1/corridor-1.json
  --grid-max 64 --no-cache --out ${CMAKE_CURRENT_BINARY_DIR}/corridor-1.ply --importance ${CMAKE_CURRENT_BINARY_DIR}/corridor-1-imp.ply)
set_tests_properties(cli.skeleton_ply PROPERTIES LABELS cli TIMEOUT 120 PASS_REGULAR_EXPRESSION "wrote .*corridor-1-imp.ply")

# Layers point one way: a lower folder never includes a higher one, and every include names its folder.
add_test(NAME lint.layers COMMAND ${PROJECT_SOURCE_DIR}/tools/check_layers.sh ${PROJECT_SOURCE_DIR})
add_test(NAME lint.layers_catches_upward_includes COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_layers_catches.sh
  ${PROJECT_SOURCE_DIR}/tools/check_layers.sh ${CMAKE_CURRENT_BINARY_DIR}/layers_fixture)
set_tests_properties(lint.layers lint.layers_catches_upward_includes PROPERTIES LABELS lint TIMEOUT 60)
