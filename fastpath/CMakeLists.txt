# The fast path's machinery: batches of eight doubles, the lanes and the thread team (README.md).
# No part of the oracle and no project library below it: reference/ and check/ compile their
# kernels with it.
add_library(shadecheck_fastpath
  thread_team.cpp
)
target_include_directories(shadecheck_fastpath PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(shadecheck_fastpath PUBLIC Threads::Threads)
shadecheck_target_warnings(shadecheck_fastpath)
