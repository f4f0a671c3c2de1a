# Warnings and sanitizers as target properties, applied to demcp's own targets only.
function(demcp_target_options target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  if(DEMCP_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=${DEMCP_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
    target_link_options(${target} PRIVATE -fsanitize=${DEMCP_SANITIZE})
  endif()
endfunction()
