include(GoogleTest)
# One test binary per area: tests/<area>/*_test.cpp.
function(twinmix_test_binary area)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/*_test.cpp)
  # Registered on its own below (label slow).
  list(FILTER sources EXCLUDE REGEX "/reliability/(extreme_cases|still_pool)_test\\.cpp$")
  if(sources)
    add_executable(${area}_tests ${sources})
    target_link_libraries(${area}_tests PRIVATE ${ARGN} GTest::gtest_main)
    target_compile_definitions(${area}_tests PRIVATE TWINMIX_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                               TWINMIX_BINARY="$<TARGET_FILE:twinmix>")
    # Passive OpenMP waits: ctest runs tests side by side, and spinning threads would starve each other.
    gtest_discover_tests(${area}_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${area}
                         ENVIRONMENT OMP_WAIT_POLICY=PASSIVE)
  endif()
endfunction()

twinmix_test_binary(scene twinmix_scene)
twinmix_test_binary(sph twinmix_sph twinmix_validation)
twinmix_test_binary(validation twinmix_validation)
twinmix_test_binary(geometry twinmix_geometry twinmix_io twinmix_analysis)
twinmix_test_binary(analysis twinmix_analysis)
twinmix_test_binary(orchestrator twinmix_orchestrator)
# Golden results of a few small runs (tests/golden/cases/, docs/validation.md).
twinmix_test_binary(golden twinmix_run)

# The smoke tier of shipped studies through the real solver (minutes on 2 cores): labelled slow,
# so the sanitizer pass (scripts/test.sh) leaves it out; the Release pass runs it.
file(GLOB studies_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/studies/*_test.cpp)
add_executable(studies_tests ${studies_test_sources})
target_link_libraries(studies_tests PRIVATE twinmix_orchestrator GTest::gtest_main)
target_compile_definitions(studies_tests PRIVATE TWINMIX_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                           TWINMIX_BINARY="$<TARGET_FILE:twinmix>")
add_dependencies(studies_tests twinmix)
gtest_discover_tests(studies_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS slow TIMEOUT 1200)

# The dashboard end to end in headless Chromium (tests/e2e/dashboard.mjs); skipped (exit 77) when
# chromium or the npm packages of web/ are missing.
find_program(TWINMIX_NODE node)
if(TWINMIX_NODE)
  add_test(NAME e2e_dashboard
           COMMAND ${TWINMIX_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/e2e/dashboard.mjs
                   $<TARGET_FILE:twinmix> ${CMAKE_SOURCE_DIR})
  set_tests_properties(e2e_dashboard PROPERTIES LABELS e2e SKIP_RETURN_CODE 77 TIMEOUT 240)
endif()

# Fuzz targets (tests/fuzz/<name>_fuzzer.cpp) and the replay of their corpus
# (tests/fuzz/corpus/<name>/, label fuzz). With clang and TWINMIX_FUZZ the target is a libFuzzer
# binary that the test runs over the corpus (-runs=0); otherwise a plain main feeds every corpus
# file to the same LLVMFuzzerTestOneInput, so the GCC and sanitizer builds replay it too.
file(GLOB fuzz_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/*_fuzzer.cpp)
foreach(source ${fuzz_sources})
  get_filename_component(fuzzer ${source} NAME_WE)
  set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/${fuzzer})
  if(TWINMIX_LIBFUZZER)
    add_executable(${fuzzer} ${source})
    target_link_options(${fuzzer} PRIVATE -fsanitize=fuzzer)
    add_test(NAME fuzz_${fuzzer} COMMAND ${fuzzer} -runs=0 ${corpus})
  else()
    add_executable(${fuzzer} ${source} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/replay_main.cpp)
    add_test(NAME fuzz_${fuzzer} COMMAND ${fuzzer} ${corpus})
  endif()
  target_link_libraries(${fuzzer} PRIVATE twinmix_orchestrator)
  target_compile_definitions(${fuzzer} PRIVATE TWINMIX_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  set_tests_properties(fuzz_${fuzzer} PROPERTIES LABELS fuzz TIMEOUT 300)
endforeach()

# Bad input and faults through the real program and the real store (docs/reliability.md).
twinmix_test_binary(reliability twinmix_orchestrator)

# The stiff and extreme cases of the extruder through the real solver (about a minute of one core
# each; docs/reliability.md, "Stiff and extreme cases"), labelled slow: the sanitizer pass leaves
# them out.
# The still pool of water (issue 20, docs/reliability.md) is one more such run, 5 s at dp 3 mm.
add_executable(extreme_cases_tests reliability/extreme_cases_test.cpp
                                   reliability/still_pool_test.cpp)
target_link_libraries(extreme_cases_tests PRIVATE twinmix_run GTest::gtest_main)
gtest_discover_tests(extreme_cases_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS slow TIMEOUT 900 ENVIRONMENT OMP_WAIT_POLICY=PASSIVE)
