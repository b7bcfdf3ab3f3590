# The pages the package installs, and the package itself.
find_package(Python3 REQUIRED COMPONENTS Interpreter)

# The man page and the completions name every command and option the CLI's help lists.
add_test(NAME package.pages_list_every_command_and_option
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/pages_test.py
                 --cli $<TARGET_FILE:shadecheck> --pages ${PROJECT_BINARY_DIR}/packaging)
set_tests_properties(package.pages_list_every_command_and_option PROPERTIES TIMEOUT 60 LABELS "package")

# cpack builds the .deb, dpkg-deb and lintian check it, and the CLI unpacked from it lints and
# checks the chapter. cpack installs the whole build first, so this runs after the others.
add_test(NAME package.deb_builds_installs_and_checks_the_chapter
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/deb_test.py
                 --build ${PROJECT_BINARY_DIR} --source ${PROJECT_SOURCE_DIR}
                 --version ${PROJECT_VERSION} --work ${CMAKE_CURRENT_BINARY_DIR}/deb)
set_tests_properties(package.deb_builds_installs_and_checks_the_chapter PROPERTIES
                     TIMEOUT 600 LABELS "package" RUN_SERIAL ON)

# The GitHub Action's steps, run with bash on the chapter and on a broken copy of it.
add_test(NAME package.action_steps_validate_check_and_fail_on_findings
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/action_test.py
                 --source ${PROJECT_SOURCE_DIR} --cli $<TARGET_FILE:shadecheck>
                 --work ${CMAKE_CURRENT_BINARY_DIR}/action)
set_tests_properties(package.action_steps_validate_check_and_fail_on_findings PROPERTIES
                     TIMEOUT 300 LABELS "package")
