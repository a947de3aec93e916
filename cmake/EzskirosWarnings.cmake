# Warnings as errors for the project's own code (g++ 12 and clang++ 14 must both be clean).
# Applied per target so that users of the installed package never inherit -Werror.
function(ezskiros_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Werror)
  # g++ 12 at -O3 (Release) reports -Wrestrict inside std::string's operator+ (GCC bug 105329, a false
  # positive in libstdc++ itself).
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(${target} PRIVATE -Wno-restrict)
  endif()
endfunction()

# EZS_SANITIZE: AddressSanitizer + UndefinedBehaviorSanitizer on every project target (the test suite's
# sanitizer run; any report fails the test that triggered it).
option(EZS_SANITIZE "Build with ASan and UBSan" OFF)
if(EZS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
