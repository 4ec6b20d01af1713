# Vulkan host: device and resources (vk/), the wavefront renderer (render/), and the hollow CLI.
add_library(hollow_vk STATIC
  vk/check.cpp
  vk/context.cpp
  vk/buffer.cpp
  vk/pipelines.cpp
  vk/timestamps.cpp)
target_include_directories(hollow_vk PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hollow_vk PUBLIC Vulkan::Vulkan PRIVATE hollow_warnings)

add_library(hollow_render STATIC
  render/kernels.cpp
  render/gpu_scene.cpp
  render/wavefront.cpp
  render/film_io.cpp
  render/progress.cpp
  render/render_job.cpp)
target_include_directories(hollow_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/render)
target_link_libraries(hollow_render
  PUBLIC hollow_vk hollow_scene
  PRIVATE hollow_warnings hollow_shaders OpenEXR::OpenEXR PkgConfig::STB)

add_executable(hollow
  main.cpp
  commands/render_command.cpp
  commands/devices_command.cpp)
target_link_libraries(hollow PRIVATE hollow_render hollow_warnings CLI11::CLI11)
