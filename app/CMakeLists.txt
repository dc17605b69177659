file(GLOB app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(twinmix ${app_sources})
target_link_libraries(twinmix PRIVATE twinmix_solver twinmix_orchestrator)
