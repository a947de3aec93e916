# Warnings as errors for the project's own code (g++ 12 and clang++ 14 must both be clean).
# Applied per target so that users of the installed package never inherit -Werror.
function(ezskiros_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Werror)
endfunction()
