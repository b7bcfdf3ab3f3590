cmake_minimum_required(VERSION 3.25)
project(shadecheck VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
# The reference models each IEEE operation of the shaders it checks: a fused multiply-add rounds
# once where the equations round twice. GCC contracts by default in C++, wherever the target has
# FMA (a build for -march=native, say; fastpath/batch.h).
add_compile_options(-ffp-contract=off)

option(SHADECHECK_WERROR "Treat warnings as errors (the project's CI turns it on)" OFF)
option(SHADECHECK_TESTS "Build the tests" ON)
option(SHADECHECK_BENCH "Build the benchmarks" ON)

include(cmake/Dependencies.cmake)
include(cmake/Warnings.cmake)
include(cmake/Optimise.cmake)

add_subdirectory(report)
add_subdirectory(fastpath)
add_subdirectory(isolation)
add_subdirectory(scene)
add_subdirectory(validator)
add_subdirectory(sources)
add_subdirectory(runner)
add_subdirectory(reference)
add_subdirectory(check)
foreach(dir tradeoff extremes)  # the studies built on the check
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
add_subdirectory(cli)

if(SHADECHECK_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
option(SHADECHECK_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
if(SHADECHECK_FUZZ AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/CMakeLists.txt)
  enable_testing()  # the fuzz smoke tests (fuzz/CMakeLists.txt), also when SHADECHECK_TESTS is off
  add_subdirectory(fuzz)
endif()
if(SHADECHECK_BENCH)
  add_subdirectory(bench)
endif()

# ---- Versions for `shadecheck --version` ------------------------------------------------------
# SPIRV-Tools, SPIRV-Cross and Mesa have no version macro shadecheck can compile in: the Debian
# packages that provide their headers say it, read once at configure time ("unknown" without
# dpkg). Only cli/version.cpp gets the definitions, so a package update rebuilds one file.
find_program(SHADECHECK_DPKG_QUERY dpkg-query)
function(shadecheck_package_version var package)
  set(version "unknown")
  set(format [=[${Version}]=])
  if(SHADECHECK_DPKG_QUERY)
    execute_process(COMMAND ${SHADECHECK_DPKG_QUERY} -W -f=${format} ${package}
                    OUTPUT_VARIABLE out RESULT_VARIABLE rc ERROR_QUIET OUTPUT_STRIP_TRAILING_WHITESPACE)
    if(rc EQUAL 0 AND NOT out STREQUAL "")
      set(version "${out}")
    endif()
  endif()
  set(${var} "${version}" PARENT_SCOPE)
endfunction()
shadecheck_package_version(SHADECHECK_SPIRV_TOOLS_PACKAGE_VERSION spirv-tools)
shadecheck_package_version(SHADECHECK_SPIRV_CROSS_PACKAGE_VERSION libspirv-cross-c-shared-dev)
shadecheck_package_version(SHADECHECK_MESA_PACKAGE_VERSION libosmesa6)
set_property(SOURCE ${PROJECT_SOURCE_DIR}/cli/version.cpp TARGET_DIRECTORY shadecheck APPEND PROPERTY COMPILE_DEFINITIONS
  SHADECHECK_SPIRV_TOOLS_PACKAGE_VERSION="${SHADECHECK_SPIRV_TOOLS_PACKAGE_VERSION}"
  SHADECHECK_SPIRV_CROSS_PACKAGE_VERSION="${SHADECHECK_SPIRV_CROSS_PACKAGE_VERSION}"
  SHADECHECK_MESA_PACKAGE_VERSION="${SHADECHECK_MESA_PACKAGE_VERSION}"
  SHADECHECK_OSMESA_PKGCONFIG_VERSION="${OSMESA_VERSION}")

# ---- Installation and the CMake package ---------------------------------------------------------
# `cmake --install build --prefix P` installs the CLI, the libraries with their headers, and a
# package config, so that another project can find_package(shadecheck) and call
# shadecheck_add_shader_check() (cmake/ShadecheckShaderCheck.cmake). See docs/ci.md.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(SHADECHECK_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/shadecheck)
# Every static (or header-only) library of the source folders is installed, with the headers of its folder, so
# that a library added later (and linked by one installed here) is exported too.
set(SHADECHECK_LIBRARIES "")
set(SHADECHECK_LIBRARY_DIRS "")
get_property(subdirectories DIRECTORY PROPERTY SUBDIRECTORIES)
foreach(dir IN LISTS subdirectories)
  get_filename_component(folder ${dir} NAME)
  if(folder MATCHES "^(cli|tests|bench|fuzz)$")
    continue()
  endif()
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  foreach(target IN LISTS targets)
    get_target_property(type ${target} TYPE)
    if(type MATCHES "^(STATIC|INTERFACE)_LIBRARY$")
      list(APPEND SHADECHECK_LIBRARIES ${target})
      list(APPEND SHADECHECK_LIBRARY_DIRS ${folder})
    endif()
  endforeach()
endforeach()
list(REMOVE_DUPLICATES SHADECHECK_LIBRARY_DIRS)
foreach(lib IN LISTS SHADECHECK_LIBRARIES)
  # The libraries name the source tree as their include directory; installed, the headers sit
  # under include/shadecheck with the same folders, so "report/diagnostic.h" still resolves.
  string(REPLACE "shadecheck_" "" export_name ${lib})
  set_target_properties(${lib} PROPERTIES EXPORT_NAME ${export_name} INTERFACE_INCLUDE_DIRECTORIES
    "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>;$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/shadecheck>")
endforeach()
install(TARGETS shadecheck EXPORT shadecheckToolTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS ${SHADECHECK_LIBRARIES} EXPORT shadecheckLibraryTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
# runner/gl/ is private to the runner (GL headers); nothing outside includes it.
install(DIRECTORY ${SHADECHECK_LIBRARY_DIRS}
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/shadecheck
        FILES_MATCHING PATTERN "*.h" PATTERN "gl" EXCLUDE)
install(EXPORT shadecheckToolTargets NAMESPACE shadecheck:: DESTINATION ${SHADECHECK_INSTALL_CMAKEDIR})
install(EXPORT shadecheckLibraryTargets NAMESPACE shadecheck:: DESTINATION ${SHADECHECK_INSTALL_CMAKEDIR})
configure_package_config_file(cmake/shadecheckConfig.cmake.in ${PROJECT_BINARY_DIR}/shadecheckConfig.cmake
                              INSTALL_DESTINATION ${SHADECHECK_INSTALL_CMAKEDIR})
# 0.x: a minor version may change the command line.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/shadecheckConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/shadecheckConfig.cmake ${PROJECT_BINARY_DIR}/shadecheckConfigVersion.cmake
              cmake/ShadecheckShaderCheck.cmake
        DESTINATION ${SHADECHECK_INSTALL_CMAKEDIR})
include(cmake/Packaging.cmake)
