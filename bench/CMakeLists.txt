file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
if(bench_sources)
  add_executable(twinmix_bench ${bench_sources})
  target_link_libraries(twinmix_bench PRIVATE twinmix_solver benchmark::benchmark)
  target_include_directories(twinmix_bench PRIVATE ${CMAKE_SOURCE_DIR})
endif()

# The HTTP load benchmark (bench/http_load.cpp, docs/api.md): a program of its own, since it
# drives the service and real `twinmix run` children rather than timing a kernel.
add_executable(twinmix_http_load ${CMAKE_CURRENT_SOURCE_DIR}/http_load.cpp)
target_link_libraries(twinmix_http_load PRIVATE twinmix_orchestrator)
