# Run by cpack once it has installed the build into its staging folder (CPACK_PRE_BUILD_SCRIPTS).
# The package carries the CLI and what runs it, not the static libraries: those, their headers
# and their CMake targets are taken out here, and the CMake package then offers the CLI alone
# (cmake/shadecheckConfig.cmake.in).
set(staged "${CPACK_TEMPORARY_DIRECTORY}${CPACK_PACKAGING_INSTALL_PREFIX}")
if(NOT EXISTS "${staged}/bin/shadecheck")
  message(FATAL_ERROR "cli_only.cmake: no staged CLI at ${staged}/bin/shadecheck")
endif()
file(GLOB_RECURSE libraries "${staged}/lib/libshadecheck_*.a")
file(GLOB_RECURSE library_targets "${staged}/lib/cmake/shadecheck/shadecheckLibraryTargets*.cmake")
file(REMOVE ${libraries} ${library_targets})
file(REMOVE_RECURSE "${staged}/include/shadecheck")
file(GLOB leftover LIST_DIRECTORIES true "${staged}/include/*")
if(leftover STREQUAL "")
  file(REMOVE_RECURSE "${staged}/include")
endif()
