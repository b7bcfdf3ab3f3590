# cmake -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK_DIR=... [-DCONSUMER_CXX_FLAGS=...]
#       [-DCONSUMER_LINKER_FLAGS=...] -P consumer_test.cmake
# Installs the build into WORK_DIR/prefix, then configures, builds and tests tests/consumer
# against that prefix alone.
foreach(var BUILD_DIR SOURCE_DIR WORK_DIR)
  if(NOT ${var})
    message(FATAL_ERROR "consumer_test.cmake: -D${var}= is required")
  endif()
endforeach()
file(REMOVE_RECURSE ${WORK_DIR})

function(step)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  set(step_output "${out}${err}" PARENT_SCOPE)
endfunction()

step(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK_DIR}/prefix)
foreach(installed bin/shadecheck lib/cmake/shadecheck/shadecheckConfig.cmake
                  lib/cmake/shadecheck/ShadecheckShaderCheck.cmake include/shadecheck/report/diagnostic.h)
  if(NOT EXISTS ${WORK_DIR}/prefix/${installed})
    message(FATAL_ERROR "cmake --install did not install ${installed}")
  endif()
endforeach()

# CMAKE_FIND_USE_PACKAGE_REGISTRY=OFF: the prefix, and nothing a developer registered, must do.
step(${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/consumer -B ${WORK_DIR}/build
     -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF
     -DCHAPTER_SHADERS=${SOURCE_DIR}/shaders "-DCMAKE_CXX_FLAGS=${CONSUMER_CXX_FLAGS}"
     "-DCMAKE_EXE_LINKER_FLAGS=${CONSUMER_LINKER_FLAGS}")
if(NOT step_output MATCHES "shadecheck from ${WORK_DIR}/prefix/")
  message(FATAL_ERROR "the consumer did not find the installed shadecheck:\n${step_output}")
endif()
step(${CMAKE_COMMAND} --build ${WORK_DIR}/build -j2)
step(${CMAKE_CTEST_COMMAND} --test-dir ${WORK_DIR}/build --output-on-failure)
message("${step_output}")
foreach(test lighted_cube.lint lighted_cube.check.scenes errata.lint render_diagnostic)
  if(NOT step_output MATCHES "Test +#[0-9]+: ${test} [.]+ +Passed")
    message(FATAL_ERROR "the consumer's test ${test} did not pass")
  endif()
endforeach()

# A project(x NONE) that only runs the CLI: configured, and its lint test run, with no compiler.
step(${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/consumer/cli_only -B ${WORK_DIR}/cli_only
     -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF
     -DCHAPTER_SHADERS=${SOURCE_DIR}/shaders)
step(${CMAKE_CTEST_COMMAND} --test-dir ${WORK_DIR}/cli_only --output-on-failure)
if(NOT step_output MATCHES "Test +#[0-9]+: lighted_cube.lint [.]+ +Passed")
  message(FATAL_ERROR "the project that enables no language did not pass its lint:\n${step_output}")
endif()
