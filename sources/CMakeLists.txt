# Finding the GLSL that JavaScript, TypeScript and HTML files carry (docs/sources.md). No GL and
# no glslang: the parsers are tree-sitter (Debian's runtime) with the JavaScript and TypeScript
# grammars, and gumbo for HTML.
pkg_check_modules(TREE_SITTER REQUIRED tree-sitter)
pkg_check_modules(GUMBO REQUIRED gumbo)

# The grammars come from the npm registry, pinned by version and by the SHA-256 of the package,
# into the build folder: Debian 12 packages no tree-sitter grammar. Versions before 0.25 are
# generated for grammar ABI 14, which Debian's runtime (0.20.7) reads.
set(SHADECHECK_GRAMMARS_DIR ${CMAKE_BINARY_DIR}/_deps/grammars)
function(shadecheck_npm_grammar package version sha256)
  set(tarball ${SHADECHECK_GRAMMARS_DIR}/${package}-${version}.tgz)
  set(unpacked ${SHADECHECK_GRAMMARS_DIR}/${package}-${version})
  if(NOT EXISTS ${unpacked}/package/package.json)
    if(NOT EXISTS ${tarball})
      find_program(SHADECHECK_NPM npm)
      if(NOT SHADECHECK_NPM)
        message(FATAL_ERROR "sources/ needs ${package}@${version} from the npm registry, and npm is "
                            "not installed: run scripts/setup.sh")
      endif()
      file(MAKE_DIRECTORY ${SHADECHECK_GRAMMARS_DIR})
      execute_process(COMMAND ${SHADECHECK_NPM} pack --silent ${package}@${version}
                      --pack-destination ${SHADECHECK_GRAMMARS_DIR}
                      RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE npm_error)
      if(NOT rc EQUAL 0)
        message(FATAL_ERROR "npm pack ${package}@${version} failed: ${npm_error}")
      endif()
    endif()
    file(SHA256 ${tarball} actual)
    if(NOT actual STREQUAL sha256)
      file(REMOVE ${tarball})
      message(FATAL_ERROR "${package}-${version}.tgz has SHA-256 ${actual}, not the pinned ${sha256}")
    endif()
    file(ARCHIVE_EXTRACT INPUT ${tarball} DESTINATION ${unpacked})
  endif()
  set(${package}_DIR ${unpacked}/package PARENT_SCOPE)
endfunction()
shadecheck_npm_grammar(tree-sitter-javascript 0.23.1
                       90e80b25a67517a4daf6ad751557bee21efbda7b7a5a554897933245d1734398)
shadecheck_npm_grammar(tree-sitter-typescript 0.23.2
                       0fdf63c35930a75885145d75ee63cb879da2d49db9bfe454bd8e60b08ba778a1)

# The generated parsers are C, built as they come, without the project's warning set.
add_library(shadecheck_grammars STATIC
  ${tree-sitter-javascript_DIR}/src/parser.c
  ${tree-sitter-javascript_DIR}/src/scanner.c
  ${tree-sitter-typescript_DIR}/typescript/src/parser.c
  ${tree-sitter-typescript_DIR}/typescript/src/scanner.c
  ${tree-sitter-typescript_DIR}/tsx/src/parser.c
  ${tree-sitter-typescript_DIR}/tsx/src/scanner.c
)
set_source_files_properties(${tree-sitter-javascript_DIR}/src/parser.c ${tree-sitter-javascript_DIR}/src/scanner.c
                            PROPERTIES INCLUDE_DIRECTORIES ${tree-sitter-javascript_DIR}/src)
set_source_files_properties(${tree-sitter-typescript_DIR}/typescript/src/parser.c ${tree-sitter-typescript_DIR}/typescript/src/scanner.c
                            PROPERTIES INCLUDE_DIRECTORIES ${tree-sitter-typescript_DIR}/typescript/src)
set_source_files_properties(${tree-sitter-typescript_DIR}/tsx/src/parser.c ${tree-sitter-typescript_DIR}/tsx/src/scanner.c
                            PROPERTIES INCLUDE_DIRECTORIES ${tree-sitter-typescript_DIR}/tsx/src)
set_target_properties(shadecheck_grammars PROPERTIES C_STANDARD 11 POSITION_INDEPENDENT_CODE ON)
target_compile_options(shadecheck_grammars PRIVATE -w)

add_library(shadecheck_sources
  host_file.cpp
  literal.cpp
  javascript.cpp
  html.cpp
  stage.cpp
  programs.cpp
)
target_include_directories(shadecheck_sources PUBLIC ${PROJECT_SOURCE_DIR})
# The libraries by path, so that the installed package names no pkg-config target.
target_include_directories(shadecheck_sources PRIVATE ${TREE_SITTER_INCLUDE_DIRS} ${GUMBO_INCLUDE_DIRS})
target_link_libraries(shadecheck_sources PRIVATE shadecheck_grammars ${TREE_SITTER_LINK_LIBRARIES} ${GUMBO_LINK_LIBRARIES})
shadecheck_target_warnings(shadecheck_sources)
