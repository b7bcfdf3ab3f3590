# A project that enables no language and only runs the installed CLI, as a repository of
# shaders' CI would: find_package and shadecheck_add_shader_check must work without a compiler.
cmake_minimum_required(VERSION 3.25)
project(shadecheck_cli_consumer NONE)

set(CHAPTER_SHADERS "" CACHE PATH "The shadecheck source tree's shaders/ folder")

find_package(shadecheck 0.1 REQUIRED)
message(STATUS "shadecheck from ${shadecheck_DIR}")
if(shadecheck_libraries_FOUND)
  message(FATAL_ERROR "the libraries were loaded into a project that enables no language")
endif()

enable_testing()
shadecheck_add_shader_check(TARGET lighted_cube
  SHADERS ${CHAPTER_SHADERS}/LightedCube.vert ${CHAPTER_SHADERS}/LightedCube.frag)
