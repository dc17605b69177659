# The orchestrator: studies, run identity, the SQLite store, workers and the HTTP service.
# It never computes physics; it knows scenes as JSON, and asks the solver only through
# solver/run (run::validate_scene, run::estimate, run::cross_section_svg) before it launches
# `twinmix run` child processes.
#
# One static library per folder. The link dependencies below are the layering, lowest first: a
# folder may include its own headers and those of the folders it links, nothing above
# (tests/architecture_test.cpp checks every include against these lines, and docs/architecture.md
# draws them).
function(twinmix_orchestrator_library name dir)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  add_library(${name} STATIC ${sources})
  target_include_directories(${name} PUBLIC ${CMAKE_SOURCE_DIR})
  target_link_libraries(${name} PUBLIC ${ARGN})
endfunction()

twinmix_orchestrator_library(twinmix_orchestrator_study study twinmix_run OpenSSL::Crypto)
twinmix_orchestrator_library(twinmix_orchestrator_store store twinmix_orchestrator_study SQLite::SQLite3)
twinmix_orchestrator_library(twinmix_orchestrator_run run twinmix_orchestrator_store)
twinmix_orchestrator_library(twinmix_orchestrator_slurm slurm twinmix_orchestrator_run)
twinmix_orchestrator_library(twinmix_orchestrator_trends trends twinmix_orchestrator_store)
twinmix_orchestrator_library(twinmix_orchestrator_report report twinmix_orchestrator_store)
twinmix_orchestrator_library(twinmix_orchestrator_http http twinmix_orchestrator_run
                             twinmix_orchestrator_trends PkgConfig::HTTPLIB)

# The whole orchestrator, for the program, the tests and the benchmarks.
add_library(twinmix_orchestrator INTERFACE)
target_link_libraries(twinmix_orchestrator INTERFACE twinmix_orchestrator_slurm
                      twinmix_orchestrator_report twinmix_orchestrator_http)
