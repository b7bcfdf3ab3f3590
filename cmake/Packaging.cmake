# ---- The Debian package: `cpack -G DEB` in the build folder ---------------------------------------
# Makes shadecheck_<version>_amd64.deb of what `cmake --install` installs, less the static
# libraries and their headers (packaging/cli_only.cmake): the CLI, the CMake package, the man
# page, the bash and zsh completions, the docs and the Debian files lintian asks for. The
# version is project()'s, the one place it is set. docs/install.md says how to build, check and
# install it.

# The pages are rendered by the CLI from its own definition (cli/pages.cpp).

# The man page and the completions are written by the built CLI; the man page and the changelog
# are compressed as Debian policy wants (gzip -9n: no name or time stamp, so builds are the same).
set(SHADECHECK_PAGES_DIR ${PROJECT_BINARY_DIR}/packaging)
# CHANGES.md says what each version holds, newest first: its first entry must be this version,
# so that a version is not raised without saying what it adds.
file(STRINGS ${PROJECT_SOURCE_DIR}/CHANGES.md SHADECHECK_CHANGES_TOP REGEX "^## " LIMIT_COUNT 1)
if(NOT SHADECHECK_CHANGES_TOP MATCHES "^## ${PROJECT_VERSION}( |$)")
  message(FATAL_ERROR "CHANGES.md: the first entry is '${SHADECHECK_CHANGES_TOP}', not "
                      "'## ${PROJECT_VERSION}', the version project() sets: say what it holds")
endif()
# The Debian changelog's date; string(TIMESTAMP) takes SOURCE_DATE_EPOCH when it is set.
string(TIMESTAMP SHADECHECK_CHANGELOG_DATE "%a, %d %b %Y %H:%M:%S +0000" UTC)
configure_file(${PROJECT_SOURCE_DIR}/packaging/changelog.in ${SHADECHECK_PAGES_DIR}/changelog @ONLY)
add_custom_command(
  OUTPUT ${SHADECHECK_PAGES_DIR}/shadecheck.1.gz ${SHADECHECK_PAGES_DIR}/shadecheck.bash
         ${SHADECHECK_PAGES_DIR}/_shadecheck ${SHADECHECK_PAGES_DIR}/changelog.gz
  COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:shadecheck> -DOUT=${SHADECHECK_PAGES_DIR}
          -P ${PROJECT_SOURCE_DIR}/packaging/write_pages.cmake
  DEPENDS shadecheck ${PROJECT_SOURCE_DIR}/packaging/write_pages.cmake ${SHADECHECK_PAGES_DIR}/changelog
  COMMENT "Writing the man page and the shell completions of shadecheck"
  VERBATIM)
add_custom_target(shadecheck_pages ALL DEPENDS ${SHADECHECK_PAGES_DIR}/shadecheck.1.gz)

install(FILES ${SHADECHECK_PAGES_DIR}/shadecheck.1.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(FILES ${SHADECHECK_PAGES_DIR}/shadecheck.bash DESTINATION share/bash-completion/completions
        RENAME shadecheck)
install(FILES ${SHADECHECK_PAGES_DIR}/_shadecheck DESTINATION share/zsh/vendor-completions)
set(SHADECHECK_DOC_DIR share/doc/shadecheck)
install(FILES README.md CHANGES.md ${PROJECT_SOURCE_DIR}/packaging/copyright
              ${SHADECHECK_PAGES_DIR}/changelog.gz
        DESTINATION ${SHADECHECK_DOC_DIR})
install(DIRECTORY docs/ DESTINATION ${SHADECHECK_DOC_DIR}/docs
        FILES_MATCHING PATTERN "*.md" PATTERN "*.yml")

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME shadecheck)
set(CPACK_PACKAGE_VENDOR "shadecheck")
set(CPACK_PACKAGE_CONTACT "shadecheck maintainers <shadecheck@example.org>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "lint, compile, port and numerically check GLSL ES shaders")
# The synopsis is the summary above; the extended description, in lines of at most 80 columns.
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
    "shadecheck lints GLSL ES 1.00 shaders under the WebGL 1 rules with glslang,
makes and validates SPIR-V with SPIRV-Tools, ports shaders to desktop GLSL and
GLSL ES 3.00 with SPIRV-Cross, and runs each program on Mesa (llvmpipe,
softpipe) to judge its pixels against a CPU reference of the lighting
equations. It writes text, JSON, SARIF, GitLab Code Quality, JUnit and
Markdown reports for CI.")
set(CPACK_PACKAGE_HOMEPAGE_URL "https://example.org/shadecheck")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # shadecheck_0.1.0_amd64.deb
set(CPACK_DEBIAN_PACKAGE_SECTION devel)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_COMPRESSION_TYPE xz)
# The run-time libraries the binary links are found by dpkg-shlibdeps. Mesa is opened with
# dlopen (runner/osmesa_backend.cpp, runner/egl_backend.cpp), where dpkg-shlibdeps cannot see it:
# those packages are named here. The -dev packages a project needs to link the static
# libraries are only suggested.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libosmesa6, libegl1, libegl-mesa0, libgl1-mesa-dri")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "cmake, glslang-dev, spirv-tools, libspirv-cross-c-shared-dev, libglm-dev, nlohmann-json3-dev, libfmt-dev, libtomlplusplus-dev, libpng-dev")
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
set(CPACK_SOURCE_IGNORE_FILES "/build.*/;/out/;/\\\\.git/")
set(CPACK_PRE_BUILD_SCRIPTS ${PROJECT_SOURCE_DIR}/packaging/cli_only.cmake)
include(CPack)

if(SHADECHECK_TESTS)
  add_subdirectory(tests/package)
  add_subdirectory(tests/docs)  # the commands README.md and the guides show
endif()
