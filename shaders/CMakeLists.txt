# Every kernel of shared/kernel_list.h, the one list the host's Kernel enum is made from too.
file(STRINGS shared/kernel_list.h kernel_lines REGEX "^HOLLOW_KERNEL\\(")
set(kernel_sources "")
foreach(line IN LISTS kernel_lines)
  string(REGEX REPLACE "^HOLLOW_KERNEL\\([A-Za-z]+, ([a-z_]+)\\).*$" "\\1.comp" source "${line}")
  list(APPEND kernel_sources ${source})
endforeach()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS shared/kernel_list.h)
hollow_add_shaders(TARGET hollow_shaders SOURCES ${kernel_sources})
