# The CI formats, the merge command, --version and the installed CMake package, each against its
# consumer's format: SARIF 2.1.0, GitLab Code Quality, JUnit XML, GitHub workflow commands.
set(ci_sources ../e2e/run_cli.cpp sarif_test.cpp codequality_test.cpp annotations_test.cpp merge_test.cpp
               version_test.cpp program_set.cpp jobs_test.cpp shard_cli_test.cpp)
set(ci_libs shadecheck_report nlohmann_json::nlohmann_json)
# JUnit XML is checked by parsing it as a consumer would (Debian: libpugixml-dev).
find_package(pugixml CONFIG QUIET)
if(pugixml_FOUND)
  list(APPEND ci_sources junit_test.cpp)
  list(APPEND ci_libs shadecheck_check pugixml::pugixml)
else()
  message(STATUS "tests/ci: pugixml not found (libpugixml-dev), the JUnit XML tests are left out")
endif()
shadecheck_add_unit_test(ci_tests SOURCES ${ci_sources} LIBS ${ci_libs})
target_include_directories(ci_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../e2e)
target_compile_definitions(ci_tests PRIVATE SHADECHECK_CLI="$<TARGET_FILE:shadecheck>")
add_dependencies(ci_tests shadecheck)

# --shard and --jobs' partitions, the workers' wire record, the progress line's decision.
shadecheck_add_unit_test(ci_unit_tests
  SOURCES shard_test.cpp outcome_wire_test.cpp progress_test.cpp ${PROJECT_SOURCE_DIR}/cli/progress.cpp
  LIBS shadecheck_check fmt::fmt)
target_include_directories(ci_unit_tests PRIVATE ${PROJECT_SOURCE_DIR})

# Installs this build into a temporary prefix and builds tests/consumer against it, with this
# build's compiler and linker flags (a sanitizer build's libraries need its runtime to link).
add_test(NAME ci.installed_package_consumer
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer "-DCONSUMER_CXX_FLAGS=${CMAKE_CXX_FLAGS}"
                 "-DCONSUMER_LINKER_FLAGS=${CMAKE_EXE_LINKER_FLAGS}" -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer_test.cmake)
set_tests_properties(ci.installed_package_consumer PROPERTIES TIMEOUT 120 LABELS "ci")

# Under -fsanitize GCC 12 reports maybe-uninitialized inside libstdc++'s <regex> (std::function's
# move in regex_automaton.h, a false positive of the instrumented code): a warning there, not an error.
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize=")
  set_source_files_properties(sarif_test.cpp PROPERTIES COMPILE_OPTIONS "-Wno-error=maybe-uninitialized")
endif()
