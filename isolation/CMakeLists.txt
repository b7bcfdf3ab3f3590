# Worker processes that take a library's crash, hang or runaway allocation for one job.
add_library(shadecheck_isolation worker_pool.cpp worker_process.cpp worker_protocol.cpp
  fault_diagnostic.cpp)
target_include_directories(shadecheck_isolation PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(shadecheck_isolation PUBLIC shadecheck_report PRIVATE fmt::fmt)
shadecheck_target_warnings(shadecheck_isolation)
