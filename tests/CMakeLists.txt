find_package(GTest REQUIRED)
include(GoogleTest)

# drape_add_test(NAME SOURCES... [LIBS libs...]): one GoogleTest program, registered with ctest.
function(drape_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE drape ${ARG_LIBS} GTest::gtest_main drape_warnings)
  target_compile_definitions(${name} PRIVATE DRAPE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

# Library tests (one file per module). The allocation tests replace the global operator new, which
# the thread sanitizer's runtime defines itself: the tsan preset leaves them out.
option(DRAPE_COUNT_ALLOCATIONS "Build the tests that count heap allocations (replace operator new)" ON)
set(library_test_sources
  integration_test.cpp
  relaxation_test.cpp
  ground_test.cpp
  sphere_collision_test.cpp
  sphere_cloth_test.cpp
  taut_net_test.cpp
  cloth_friction_test.cpp
  holding_test.cpp
  world_test.cpp
  extreme_parameters_test.cpp
  library_boundary_test.cpp
  mesh_cloth_test.cpp
  collider_test.cpp
  attachment_test.cpp
  restitution_test.cpp
  aerodynamics_test.cpp
  sleeping_test.cpp
  self_collision_test.cpp
  layered_cloth_impact_test.cpp
  tearing_test.cpp
)
if(DRAPE_COUNT_ALLOCATIONS)
  list(APPEND library_test_sources allocation_test.cpp)
endif()
drape_add_test(drape_library_tests SOURCES ${library_test_sources})

# White-box tests of internal parts (src/ headers).
drape_add_test(drape_internal_tests SOURCES wavefront_test.cpp tether_lens_test.cpp closest_point_test.cpp
  sphere_grid_test.cpp split_governor_test.cpp interleaved_sweep_test.cpp dihedral_bend_test.cpp
  collider_geometry_test.cpp tearing_split_test.cpp nearby_filter_test.cpp particle_hash_test.cpp
  quiet_patches_test.cpp tether_layers_test.cpp segment_distance_test.cpp triangle_normals_test.cpp
  self_search_repair_test.cpp)
target_include_directories(drape_internal_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)

# --- scene loader and CLI tests (scene/, apps/) ---
if(DRAPE_BUILD_APPS)
  include(${CMAKE_CURRENT_SOURCE_DIR}/apps_tests.cmake)
endif()
# --- end scene loader and CLI tests ---

# The example program runs and prints positions.
if(DRAPE_BUILD_EXAMPLES)
  add_test(NAME example_hanging_cloth COMMAND hanging_cloth_example)
  set_tests_properties(example_hanging_cloth PROPERTIES PASS_REGULAR_EXPRESSION "sphere")
endif()

# cmake --install, then build a tiny consumer project with find_package(drape).
add_test(NAME install_and_consume
  COMMAND ${CMAKE_COMMAND}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBINARY_DIR=${PROJECT_BINARY_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_consumer -DGENERATOR=${CMAKE_GENERATOR}
    "-DCXX_FLAGS=${CMAKE_CXX_FLAGS}"

    -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer_test.cmake)
set_tests_properties(install_and_consume PROPERTIES TIMEOUT 300)
