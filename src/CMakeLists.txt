# The simulation library: standard C++ only.
add_library(drape
  assert.cpp
  definitions.cpp
  cloth_topology.cpp
  cloth.cpp
  sphere_pool.cpp
  integrate.cpp
  distance_solver.cpp
  sphere_grid.cpp
  contacts.cpp
  world.cpp
)
add_library(drape::drape ALIAS drape)
target_include_directories(drape PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(drape PUBLIC cxx_std_20)
target_link_libraries(drape PRIVATE $<BUILD_INTERFACE:drape_warnings>)
# The solver never reads errno, so sqrt may compile to one instruction with no error branch.
target_compile_options(drape PRIVATE -fno-math-errno)
set_target_properties(drape PROPERTIES POSITION_INDEPENDENT_CODE ON)
