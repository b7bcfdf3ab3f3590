# One process per Gallium driver: Mesa fixes OSMesa's driver at the first context
# (see runner/backend.h), so softpipe and EGL get binaries of their own.
shadecheck_add_unit_test(runner_tests SOURCES llvmpipe_test.cpp host_inputs_test.cpp support.cpp
                         LIBS shadecheck_runner)
shadecheck_add_unit_test(runner_softpipe_tests SOURCES softpipe_test.cpp support.cpp LIBS shadecheck_runner)
# Under AddressSanitizer the EGL tests keep every module mapped (keep_modules_loaded.cpp says
# why); the ASan runtime stays first in LD_PRELOAD, as it requires.
set(egl_test_environment "")
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize=address")
  add_library(keep_modules_loaded SHARED keep_modules_loaded.cpp)
  set_target_properties(keep_modules_loaded PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
                  OUTPUT_VARIABLE asan_runtime OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(egl_test_environment "LD_PRELOAD=${asan_runtime}:${CMAKE_BINARY_DIR}/lib/libkeep_modules_loaded.so")
endif()
shadecheck_add_unit_test(runner_egl_tests SOURCES egl_test.cpp support.cpp LIBS shadecheck_runner
                         ENVIRONMENT ${egl_test_environment})
if(TARGET keep_modules_loaded)
  add_dependencies(runner_egl_tests keep_modules_loaded)
endif()
# run_isolated forks children that must not inherit a GL context, so its tests get a binary
# whose process makes none until its last test.
shadecheck_add_unit_test(runner_isolation_tests SOURCES isolated_run_test.cpp support.cpp LIBS shadecheck_runner)
