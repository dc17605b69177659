# The orchestrator: studies, run identity, the SQLite store, workers and the HTTP service.
# It never computes physics; it knows scenes only as JSON, validates them through
# run::validate_scene and launches `twinmix run` child processes.
file(GLOB orchestrator_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(orchestrator_sources)
  add_library(twinmix_orchestrator STATIC ${orchestrator_sources})
  target_include_directories(twinmix_orchestrator PUBLIC ${CMAKE_SOURCE_DIR})
  target_link_libraries(twinmix_orchestrator PUBLIC twinmix_run SQLite::SQLite3
                        PkgConfig::HTTPLIB OpenSSL::Crypto)
else()
  add_library(twinmix_orchestrator INTERFACE)
endif()
