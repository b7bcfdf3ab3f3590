# README.md's and the guides' commands, run and compared with the outputs the pages show.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME docs.guides_show_what_their_commands_print
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/guides_test.py
                 --source ${PROJECT_SOURCE_DIR} --cli $<TARGET_FILE:shadecheck>
                 --work ${CMAKE_CURRENT_BINARY_DIR}/pages)
set_tests_properties(docs.guides_show_what_their_commands_print PROPERTIES TIMEOUT 600 LABELS "docs")
