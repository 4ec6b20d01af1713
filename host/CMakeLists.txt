# The host: Vulkan device and resources (vk/), the wavefront renderer (render/), the CPU reference backend
# (cpu/), and the hollow CLI.
add_library(hollow_vk STATIC
  vk/check.cpp
  vk/context.cpp
  vk/buffer.cpp
  vk/pipelines.cpp
  vk/timestamps.cpp)
target_include_directories(hollow_vk PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hollow_vk PUBLIC Vulkan::Vulkan PRIVATE hollow_warnings)

# Film, output and settings shared by both backends; no Vulkan.
add_library(hollow_film STATIC
  render/film.cpp
  render/film_io.cpp
  render/integrator_settings.cpp
  render/progress.cpp
  render/skeleton_overlay.cpp
  render/adaptive_guide.cpp
  render/skeleton_ply.cpp
  render/render_key.cpp
  render/film_file.cpp
  render/interrupt.cpp)
target_include_directories(hollow_film PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/render)
target_link_libraries(hollow_film PUBLIC hollow_scene PRIVATE hollow_warnings OpenEXR::OpenEXR PkgConfig::STB)

add_library(hollow_cpu STATIC cpu/cpu_integrator.cpp cpu/guide_aov.cpp)
target_include_directories(hollow_cpu PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/cpu)
target_link_libraries(hollow_cpu PUBLIC hollow_film PRIVATE hollow_warnings TBB::tbb)

add_library(hollow_render STATIC
  render/kernels.cpp
  render/gpu_scene.cpp
  render/wavefront.cpp
  render/render_job.cpp)
target_include_directories(hollow_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/render)
target_link_libraries(hollow_render
  PUBLIC hollow_vk hollow_film hollow_cpu
  PRIVATE hollow_warnings hollow_shaders)

# The per-scene benchmark: references, convergence runs, metrics and reports.
add_library(hollow_bench STATIC
  bench/image_metrics.cpp
  bench/reference.cpp
  bench/convergence.cpp
  bench/bench_report.cpp)
target_include_directories(hollow_bench PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/bench)
target_link_libraries(hollow_bench PUBLIC hollow_render PRIVATE hollow_warnings nlohmann_json::nlohmann_json)

add_executable(hollow
  main.cpp
  commands/bench_command.cpp
  commands/merge_command.cpp
  commands/render_command.cpp
  commands/devices_command.cpp
  commands/throughput_command.cpp
  commands/skeleton_commands.cpp)
target_compile_definitions(hollow PRIVATE HOLLOW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(hollow PRIVATE hollow_bench hollow_render hollow_warnings CLI11::CLI11 nlohmann_json::nlohmann_json)
