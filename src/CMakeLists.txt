# The simulation library: standard C++ only (and its threads).
add_library(drape
  assert.cpp
  definitions.cpp
  cloth_topology.cpp
  mesh_topology.cpp
  tearing.cpp
  cloth.cpp
  sleeping.cpp
  segment_distance.cpp
  self_collision.cpp
  self_search.cpp
  particle_hash.cpp
  nearby_filter.cpp
  quiet_patches.cpp
  sphere_pool.cpp
  integrate.cpp
  aerodynamics.cpp
  gust_noise.cpp
  distance_solver.cpp
  distance_simd.cpp
  interleaved_simd.cpp
  dihedral_bend.cpp
  tether_lens.cpp
  triangle_normals.cpp
  sphere_grid.cpp
  contacts.cpp
  sphere_cloth.cpp
  world.cpp
  thread_pool.cpp
  split_governor.cpp
  restitution.cpp
  colliders/collider.cpp
  colliders/collider_contacts.cpp
  colliders/triangle_bvh.cpp
  # One file per collider shape (collider_geometry.h says what a shape answers).
  colliders/plane_shape.cpp
  colliders/sphere_shape.cpp
  colliders/capsule_shape.cpp
  colliders/box_shape.cpp
  colliders/triangle_mesh_shape.cpp
)
add_library(drape::drape ALIAS drape)
target_include_directories(drape PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(drape PUBLIC cxx_std_20)
find_package(Threads REQUIRED)
target_link_libraries(drape PUBLIC Threads::Threads PRIVATE $<BUILD_INTERFACE:drape_warnings>)
# The solver never reads errno, so sqrt may compile to one instruction with no error branch.
# No contraction of a * b + c into fused multiply-adds: kernels built for different instruction sets
# (scalar, AVX2, AVX-512) must round identically, so results are the same bytes on every machine.
target_compile_options(drape PRIVATE -fno-math-errno -ffp-contract=off)
set_target_properties(drape PROPERTIES POSITION_INDEPENDENT_CODE ON)
# GCC 12 reports its own AVX-512 intrinsics (_mm512_undefined_ps inside gathers and reductions) as
# "(maybe) uninitialized"; a known false positive of the compiler's headers, not of our code.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(distance_simd.cpp interleaved_simd.cpp tether_lens.cpp nearby_filter.cpp triangle_normals.cpp
                              PROPERTIES COMPILE_OPTIONS
                              "-Wno-maybe-uninitialized;-Wno-uninitialized")
endif()
# Bounds are min / max reductions over positions; letting the compiler reorder them vectorises the
# loops (min and max are exact, so the result is the same in any order for finite values).
set_source_files_properties(cloth.cpp PROPERTIES COMPILE_OPTIONS "-ffinite-math-only;-fno-signed-zeros")
