# cmake -DCLI=path/to/shadecheck -DOUT=folder -P write_pages.cmake
# Writes the man page and the completions the CLI renders from its own definition, and
# compresses the man page and the Debian changelog (OUT/changelog) with gzip -9n.
foreach(var CLI OUT)
  if(NOT ${var})
    message(FATAL_ERROR "write_pages.cmake: -D${var}= is required")
  endif()
endforeach()
find_program(GZIP gzip REQUIRED)

function(write_page file)
  execute_process(COMMAND ${CLI} help ${ARGN} OUTPUT_VARIABLE text RESULT_VARIABLE rc
                  ERROR_VARIABLE err)
  if(NOT rc EQUAL 0 OR text STREQUAL "")
    message(FATAL_ERROR "'shadecheck help ${ARGN}' failed (${rc}): ${err}")
  endif()
  file(WRITE ${OUT}/${file}.part "${text}")
  file(RENAME ${OUT}/${file}.part ${OUT}/${file})
endfunction()

function(compress file)
  execute_process(COMMAND ${GZIP} -9n -c ${OUT}/${file} OUTPUT_FILE ${OUT}/${file}.gz.part
                  RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "gzip -9n ${OUT}/${file} failed (${rc})")
  endif()
  file(RENAME ${OUT}/${file}.gz.part ${OUT}/${file}.gz)
endfunction()

write_page(shadecheck.1 --man)
write_page(shadecheck.bash --completion bash)
write_page(_shadecheck --completion zsh)
compress(shadecheck.1)
compress(changelog)
