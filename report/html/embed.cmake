# Writes OUTPUT, a C++ file that holds each of the page's files in SOURCE_DIR (HTML, CSS and
# JavaScript) as a raw string literal, so that the binary carries its page and the sources stay
# plain files that an editor and a linter read as what they are.
set(text "// Generated from report/html/ by embed.cmake; edit those files instead.\n")
string(APPEND text "#include \"report/html_assets.h\"\n\nnamespace shadecheck::html_assets {\n\n")
foreach(name page.html page.css page.js)
  set(input ${SOURCE_DIR}/${name})
  file(READ ${input} content)
  string(MAKE_C_IDENTIFIER ${name} id)
  if(content MATCHES "\\)shadecheck_page\"")
    message(FATAL_ERROR "${input} holds the raw string's closing delimiter")
  endif()
  string(APPEND text "const char* const k_${id} = R\"shadecheck_page(${content})shadecheck_page\";\n\n")
endforeach()
string(APPEND text "}  // namespace shadecheck::html_assets\n")
file(WRITE ${OUTPUT}.tmp "${text}")
file(COPY_FILE ${OUTPUT}.tmp ${OUTPUT} ONLY_IF_DIFFERENT)
