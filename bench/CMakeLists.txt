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

# CI runs every benchmark once at its smallest size and asserts only that it runs (label bench):
# speed is measured by hand (docs/performance.md), never by a test.
add_test(NAME bench_kernels_once
         COMMAND twinmix_bench "--benchmark_filter=^BM_(NeighbourGrid|NeighbourList|FluidRates|Step)/10(/|$)|^BM_MomentumPairs|^BM_[A-Za-z]+(Output|Step|Window|Finish|Write)/40(/|$)"
                 --benchmark_min_time=0.001)
add_test(NAME bench_command_once
         COMMAND twinmix bench --dp 4 --steps 1 --repeats 1 --threads 1)
add_test(NAME bench_http_load_once
         COMMAND twinmix_http_load $<TARGET_FILE:twinmix> --clients 4 --interval-ms 200 --dp 4 --end-s 0.5)
set_tests_properties(bench_kernels_once bench_command_once bench_http_load_once
                     PROPERTIES LABELS bench TIMEOUT 600 ENVIRONMENT OMP_WAIT_POLICY=PASSIVE)
