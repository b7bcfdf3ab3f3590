# shadecheck_target_warnings(target): the project's warning set, fatal with SHADECHECK_WERROR=ON.
# -Werror is off unless asked for, so that a user's build does not break on the next compiler's
# new warning; the project's own setup and CI turn it on (scripts/setup.sh).
function(shadecheck_target_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
  # GCC 12 at -O2 and above reports -Wrestrict inside libstdc++'s char_traits.h for ordinary
  # std::string appends and inserts (GCC bug 105651), which the project cannot change.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_GREATER_EQUAL 12
     AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(${target} PRIVATE -Wno-restrict)
  endif()
  if(SHADECHECK_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
