# GCC 12's AVX-512 headers set off -Wuninitialized and -Wmaybe-uninitialized inside their own
# _mm512_undefined_* (GCC bug 105593, fixed in GCC 13), dozens of times per file that Eigen or the
# bond lanes vectorise. Those two warnings are switched off only where that bug bites: GCC below 13
# building for a target with AVX-512.
include(CheckCXXSourceCompiles)
unset(DEMCP_ARCH_HAS_AVX512 CACHE)  # the target may have changed since the last configure
set(CMAKE_REQUIRED_FLAGS "-march=${DEMCP_ARCH}")
check_cxx_source_compiles("#ifndef __AVX512F__\n#error no AVX-512\n#endif\nint main() { return 0; }" DEMCP_ARCH_HAS_AVX512)
unset(CMAKE_REQUIRED_FLAGS)
set(DEMCP_GCC_AVX512_HEADER_BUG OFF)
if(DEMCP_ARCH AND DEMCP_ARCH_HAS_AVX512 AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  set(DEMCP_GCC_AVX512_HEADER_BUG ON)
endif()

# Warnings and sanitizers as target properties, applied to demcp's own targets only.
function(demcp_target_options target)
  # No errno from math functions: sqrt then compiles to one instruction, with no branch to a libm call.
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -fno-math-errno)
  if(DEMCP_ARCH)
    target_compile_options(${target} PRIVATE -march=${DEMCP_ARCH})
  endif()
  if(DEMCP_GCC_AVX512_HEADER_BUG)
    target_compile_options(${target} PRIVATE -Wno-uninitialized -Wno-maybe-uninitialized)
  endif()
  if(NOT DEMCP_OPENMP)
    # The loops' `#pragma omp` lines are meant to be ignored then: the serial build.
    target_compile_options(${target} PRIVATE -Wno-unknown-pragmas)
  endif()
  if(DEMCP_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=${DEMCP_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
    target_link_options(${target} PRIVATE -fsanitize=${DEMCP_SANITIZE})
  endif()
endfunction()
