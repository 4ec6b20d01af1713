# libFuzzer targets (HOLLOW_FUZZ=ON, with clang): not part of the test suite or CI. See tests/fuzz/README.md.
foreach(target fuzz_scene_loader fuzz_skeleton_cache)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE hollow_skeleton hollow_warnings)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
