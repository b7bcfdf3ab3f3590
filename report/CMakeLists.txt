# The HTML report's page, its HTML, CSS and JavaScript embedded into the library.
set(SHADECHECK_PAGE_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/html/page.html
    ${CMAKE_CURRENT_SOURCE_DIR}/html/page.css ${CMAKE_CURRENT_SOURCE_DIR}/html/page.js)
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/html_assets.cpp
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/html
          -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/html_assets.cpp -P ${CMAKE_CURRENT_SOURCE_DIR}/html/embed.cmake
  DEPENDS ${SHADECHECK_PAGE_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/html/embed.cmake
  COMMENT "Embedding the HTML report's page")

# zlib packs the pixel planes of the HTML report (report/html_page.h).
find_package(ZLIB REQUIRED)

add_library(shadecheck_report
  diagnostic.cpp
  utf8.cpp
  file_kind.cpp
  render.cpp
  atomic_file.cpp
  output_dir.cpp
  png.cpp
  sarif.cpp
  codequality.cpp
  github_annotations.cpp
  diagnostic_wire.cpp
  html_page.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/html_assets.cpp
)
target_include_directories(shadecheck_report PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(shadecheck_report PUBLIC nlohmann_json::nlohmann_json fmt::fmt PRIVATE PNG::PNG ZLIB::ZLIB)
shadecheck_target_warnings(shadecheck_report)
