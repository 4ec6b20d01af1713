# The host, a stack of layers; each folder includes only from the ones below it (tools/check_layers.sh):
#   vk/    the Vulkan layer (device, buffers, pipelines, timestamps)
#   film/  film, film files, integrator settings, render key and the guide learner; no Vulkan
#   guide/ the learned guide field: quadtrees, priors, the field's passes (on film/)
#   gpu/   the wavefront integrator, its kernels and the GPU scene   (on vk/, guide/ and film/)
#   cpu/   the Embree + TBB reference integrator                     (on guide/ and film/)
#   app/   render jobs, progress, the benchmark, commands and main   (on everything)
# Headers are included by folder: "film/film.h", "gpu/wavefront.h".
add_library(hollow_vk STATIC
  vk/check.cpp
  vk/context.cpp
  vk/buffer.cpp
  vk/pipelines.cpp
  vk/timestamps.cpp)
target_include_directories(hollow_vk PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hollow_vk PUBLIC Vulkan::Vulkan PRIVATE hollow_warnings)

add_library(hollow_film STATIC
  film/film.cpp
  film/film_io.cpp
  film/sampler_spec.cpp
  film/integrator_settings.cpp
  film/adaptive_guide.cpp
  film/render_key.cpp
  film/film_file.cpp)
target_include_directories(hollow_film PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hollow_film PUBLIC hollow_skeleton PRIVATE hollow_warnings OpenEXR::OpenEXR PkgConfig::STB)

add_library(hollow_guide STATIC
  guide/directional_quadtree.cpp
  guide/field_prior.cpp
  guide/field_roots.cpp
  guide/field_trial.cpp
  guide/guide_field.cpp
  guide/pass_records.cpp
  guide/render_field.cpp
  guide/sun_patch.cpp)
target_include_directories(hollow_guide PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hollow_guide PUBLIC hollow_film PRIVATE hollow_warnings TBB::tbb)

add_library(hollow_cpu STATIC cpu/cpu_integrator.cpp cpu/guide_aov.cpp)
target_link_libraries(hollow_cpu PUBLIC hollow_guide PRIVATE hollow_warnings TBB::tbb)

add_library(hollow_gpu STATIC
  gpu/kernels.cpp
  gpu/gpu_scene.cpp
  gpu/wavefront.cpp)
target_link_libraries(hollow_gpu PUBLIC hollow_vk hollow_guide PRIVATE hollow_warnings hollow_shaders)

add_library(hollow_app STATIC
  app/render_job.cpp
  app/progress.cpp
  app/interrupt.cpp
  app/fault_injection.cpp
  app/skeleton_overlay.cpp
  app/skeleton_ply.cpp
  app/guide_picture.cpp
  app/bench/image_metrics.cpp
  app/bench/reference.cpp
  app/bench/convergence.cpp
  app/bench/bench_report.cpp)
target_link_libraries(hollow_app PUBLIC hollow_gpu hollow_cpu PRIVATE hollow_warnings nlohmann_json::nlohmann_json)

add_executable(hollow
  app/main.cpp
  app/commands/bench_command.cpp
  app/commands/merge_command.cpp
  app/commands/compare_command.cpp
  app/commands/render_command.cpp
  app/commands/devices_command.cpp
  app/commands/throughput_command.cpp
  app/commands/skeleton_commands.cpp)
target_compile_definitions(hollow PRIVATE HOLLOW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(hollow PRIVATE hollow_app hollow_warnings CLI11::CLI11 nlohmann_json::nlohmann_json)
