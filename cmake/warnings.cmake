# Warnings and sanitizers as target properties, applied to demcp's own targets only.
function(demcp_target_options target)
  # No errno from math functions: sqrt then compiles to one instruction, with no branch to a libm call.
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -fno-math-errno)
  if(DEMCP_ARCH)
    target_compile_options(${target} PRIVATE -march=${DEMCP_ARCH})
  endif()
  if(DEMCP_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=${DEMCP_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
    target_link_options(${target} PRIVATE -fsanitize=${DEMCP_SANITIZE})
  endif()
endfunction()
