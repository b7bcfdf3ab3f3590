# The GL engine: OSMesa (llvmpipe/softpipe) and, where libEGL is found, surfaceless EGL.
# Public headers (runner/*.h) are plain C++. GL and EGL headers are included only by
# runner/*.cpp and by the private runner/gl/ folder, which nothing outside runner/ includes.
add_library(shadecheck_runner
  backend.cpp
  draw_request.cpp
  egl_backend.cpp
  frame_codec.cpp
  isolated_child.cpp
  isolated_run.cpp
  osmesa_backend.cpp
  program_check.cpp
  gl/gl_api.cpp
  gl/gl_bind.cpp
  gl/gl_draw.cpp
  gl/gl_info.cpp
  gl/gl_program.cpp
  gl/gl_texture.cpp
  gl/shared_library.cpp
)
target_include_directories(shadecheck_runner PUBLIC ${PROJECT_SOURCE_DIR})
# OSMesa and libEGL are opened at run time (runner/gl/shared_library.h): only their headers
# are used at build time, so that a process that never draws never loads Mesa.
target_link_libraries(shadecheck_runner
  PUBLIC shadecheck_report shadecheck_scene shadecheck_isolation glm::glm
  PRIVATE ${CMAKE_DL_LIBS})
target_include_directories(shadecheck_runner PRIVATE ${OSMESA_INCLUDE_DIRS})
shadecheck_target_warnings(shadecheck_runner)
# gl_api.h takes each entry point's type from its prototype; whichever file includes GL/gl.h
# first (osmesa.h does), the prototypes must be declared.
target_compile_definitions(shadecheck_runner PRIVATE GL_GLEXT_PROTOTYPES=1)

# The EGL backend is optional (Debian: libegl-dev); without it make_backend(Egl) reports so.
pkg_check_modules(SHADECHECK_EGL IMPORTED_TARGET egl)
if(SHADECHECK_EGL_FOUND)
  target_include_directories(shadecheck_runner PRIVATE ${SHADECHECK_EGL_INCLUDE_DIRS})
  target_compile_definitions(shadecheck_runner PRIVATE SHADECHECK_HAVE_EGL=1)
else()
  target_compile_definitions(shadecheck_runner PRIVATE SHADECHECK_HAVE_EGL=0)
  message(STATUS "shadecheck_runner: libEGL not found, building without the EGL backend")
endif()
