# hollow_add_shaders(TARGET name SOURCES a.comp b.comp ...)
# Compiles each compute shader to SPIR-V with glslangValidator (a shader error fails the build), validates it
# with spirv-val, and embeds it as a C array header so the binaries do not depend on the working directory.
function(hollow_add_shaders)
  cmake_parse_arguments(ARG "" "TARGET" "SOURCES" ${ARGN})
  set(include_dir ${CMAKE_CURRENT_BINARY_DIR}/include)
  set(out_dir ${include_dir}/spirv)
  file(MAKE_DIRECTORY ${out_dir})
  set(debug_flag "")
  if(HOLLOW_SHADER_DEBUG)
    set(debug_flag -g)
  endif()
  set(headers "")
  foreach(src IN LISTS ARG_SOURCES)
    get_filename_component(name ${src} NAME_WE)
    set(spv ${out_dir}/${name}.spv)
    set(hdr ${out_dir}/${name}_spv.h)
    set(validate_cmd "")
    if(SPIRV_VAL)
      set(validate_cmd COMMAND ${SPIRV_VAL} --target-env vulkan1.2 --scalar-block-layout ${spv})
    endif()
    add_custom_command(
      OUTPUT ${hdr}
      COMMAND ${GLSLANG_VALIDATOR} --quiet -V --target-env vulkan1.2 ${debug_flag}
              -I${CMAKE_CURRENT_SOURCE_DIR}
              --depfile ${spv}.d -o ${spv} ${CMAKE_CURRENT_SOURCE_DIR}/${src}
      ${validate_cmd}
      COMMAND ${GLSLANG_VALIDATOR} --quiet -V --target-env vulkan1.2 ${debug_flag}
              -I${CMAKE_CURRENT_SOURCE_DIR}
              --vn ${name}_spv -o ${hdr} ${CMAKE_CURRENT_SOURCE_DIR}/${src}
      DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${src}
      DEPFILE ${spv}.d
      COMMENT "glslang ${src}"
      VERBATIM)
    list(APPEND headers ${hdr})
  endforeach()
  add_custom_target(${ARG_TARGET}_spirv DEPENDS ${headers})
  add_library(${ARG_TARGET} INTERFACE)
  target_include_directories(${ARG_TARGET} INTERFACE ${include_dir})
  add_dependencies(${ARG_TARGET} ${ARG_TARGET}_spirv)
endfunction()
