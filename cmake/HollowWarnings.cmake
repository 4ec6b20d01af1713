# Warning policy carried by an INTERFACE target so every Hollow target gets the same flags.
add_library(hollow_warnings INTERFACE)
target_compile_options(hollow_warnings INTERFACE
  -Wall -Wextra -Wshadow -Wnon-virtual-dtor -Wno-missing-field-initializers
  # Host arithmetic must not fuse where the GPU result is compared against it.
  -ffp-contract=off)
if(HOLLOW_WERROR)
  target_compile_options(hollow_warnings INTERFACE -Werror)
endif()

# HOLLOW_SANITIZE=ON: AddressSanitizer + UndefinedBehaviorSanitizer on every Hollow target (CI runs the
# malformed-input corpus and the other device-free tests in such a build).
if(HOLLOW_FUZZ)
  # Coverage for libFuzzer on everything the fuzz targets link; the targets add -fsanitize=fuzzer.
  target_compile_options(hollow_warnings INTERFACE -fsanitize=fuzzer-no-link)
  set(HOLLOW_SANITIZE ON)
endif()
if(HOLLOW_SANITIZE)
  target_compile_options(hollow_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
    -fno-sanitize-recover=undefined)
  target_link_options(hollow_warnings INTERFACE -fsanitize=address,undefined)
endif()
