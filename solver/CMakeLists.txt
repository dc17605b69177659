# The solver: physics, geometry, analysis and I/O. It links no HTTP or SQL library.
# One static library per sub-area so that each can be built and tested on its own.
function(twinmix_solver_library name dir)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  if(sources)
    add_library(${name} STATIC ${sources})
    target_include_directories(${name} PUBLIC ${CMAKE_SOURCE_DIR})
    target_link_libraries(${name} PUBLIC ${ARGN})
  else()
    add_library(${name} INTERFACE)
    target_include_directories(${name} INTERFACE ${CMAKE_SOURCE_DIR})
    target_link_libraries(${name} INTERFACE ${ARGN})
  endif()
endfunction()

twinmix_solver_library(twinmix_scene scene nlohmann_json::nlohmann_json)
twinmix_solver_library(twinmix_sph sph twinmix_scene Eigen3::Eigen OpenMP::OpenMP_CXX)
twinmix_solver_library(twinmix_geometry geometry twinmix_sph)
twinmix_solver_library(twinmix_analysis analysis twinmix_sph twinmix_geometry twinmix_io)
twinmix_solver_library(twinmix_validation validation twinmix_sph)
twinmix_solver_library(twinmix_io io twinmix_sph HDF5::HDF5)
twinmix_solver_library(twinmix_run run twinmix_geometry twinmix_analysis twinmix_validation twinmix_io)
add_dependencies(twinmix_run twinmix_build_info)
target_include_directories(twinmix_run PUBLIC ${CMAKE_BINARY_DIR}/generated)
# The packing cache keys its files by the build's commit (solver/geometry/packing_cache.cpp).
add_dependencies(twinmix_geometry twinmix_build_info)
target_include_directories(twinmix_geometry PRIVATE ${CMAKE_BINARY_DIR}/generated)
target_compile_definitions(twinmix_scene PUBLIC TWINMIX_MODEL_VERSION="${TWINMIX_MODEL_VERSION}")

add_library(twinmix_solver INTERFACE)
target_link_libraries(twinmix_solver INTERFACE twinmix_run)

# The pair loops (solver/sph/pair_loops.cpp) vectorise only when the compiler may evaluate both
# pieces of the kernel's branch-free select (a division in the unused one) and call sqrt without
# errno: neither flag changes a value the loops compute (docs/performance.md). No contraction of
# a * b + c into one fused multiply-add: the AVX2 and AVX-512 clones would round differently from
# the baseline one, and a run would give other bits on a node without them (and in the sanitizer
# build, which has only the baseline).
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/sph/pair_loops.cpp PROPERTIES
  COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math;-ffp-contract=off")
