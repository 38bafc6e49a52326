find_package(benchmark REQUIRED)

# Where NvCloth's and Jolt's sources are (a folder holding NvCloth/ and JoltPhysics/, for this project
# ../shared/peers): drape_peers then builds both from it (bench/peers/). Empty: they are skipped.
set(DRAPE_PEERS_DIR "" CACHE PATH "Folder of the peer engines' sources (NvCloth/, JoltPhysics/) for drape_peers")

# The bench meshes (a 50,311-vertex irregular disc and the 256 x 256 curtain as an OBJ file), written
# at build time by scripts/make_meshes.py into the build tree, so that drape_curtain_bench and
# drape_peers read the same files.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND AND DRAPE_BUILD_APPS)
  set(DRAPE_BENCH_MESH_DIR ${CMAKE_CURRENT_BINARY_DIR}/meshes)
  set(bench_meshes ${DRAPE_BENCH_MESH_DIR}/disc_50k.obj ${DRAPE_BENCH_MESH_DIR}/grid_256.obj)
  add_custom_command(OUTPUT ${bench_meshes}
                     COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/scripts/make_meshes.py --bench ${DRAPE_BENCH_MESH_DIR}
                     DEPENDS ${PROJECT_SOURCE_DIR}/scripts/make_meshes.py
                     COMMENT "Writing the bench meshes (scripts/make_meshes.py --bench)")
  add_custom_target(drape_bench_meshes DEPENDS ${bench_meshes})
else()
  set(DRAPE_BENCH_MESH_DIR "")
  message(STATUS "No Python 3 or no drape_mesh (DRAPE_BUILD_APPS): the benchmarks' mesh-file cases are skipped")
endif()
# One program: N x N cloths (solver_bench.cpp) and, with the scene loader, the seed scenes.
add_executable(drape_bench solver_bench.cpp $<$<BOOL:${DRAPE_BUILD_APPS}>:scene_bench.cpp>)
target_link_libraries(drape_bench PRIVATE drape benchmark::benchmark drape_warnings)
if(DRAPE_BUILD_APPS)
  target_link_libraries(drape_bench PRIVATE drape_scene)
endif()
target_compile_definitions(drape_bench PRIVATE DRAPE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Frames of the seed scenes rendered offscreen (1280x720, with and without MSAA).
if(DRAPE_BUILD_APPS)
  add_executable(drape_render_bench render_bench.cpp)
  target_link_libraries(drape_render_bench PRIVATE drape_render drape_scene benchmark::benchmark drape_warnings)
  target_compile_definitions(drape_render_bench PRIVATE DRAPE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# The curtain of issue 4 at N = 30 .. 1024 on 1 and 2 threads (curtain_bench.cpp) and, with the scene
# loader, the net scene catching 500 projectiles (net_bench.cpp).
add_executable(drape_curtain_bench curtain_bench.cpp resting_bench.cpp collider_bench.cpp sleeping_bench.cpp tearing_bench.cpp self_collision_bench.cpp $<$<BOOL:${DRAPE_BUILD_APPS}>:net_bench.cpp>)
target_link_libraries(drape_curtain_bench PRIVATE drape benchmark::benchmark drape_warnings)
if(DRAPE_BUILD_APPS)
  target_link_libraries(drape_curtain_bench PRIVATE drape_scene)
endif()
target_compile_definitions(drape_curtain_bench PRIVATE DRAPE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The mesh cloths of the mesh benchmarks are the tests' (tests/mesh_shapes.h) and, where they are
# written, the bench meshes' OBJ files (read with drape_mesh).
target_include_directories(drape_curtain_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
if(DRAPE_BENCH_MESH_DIR)
  target_link_libraries(drape_curtain_bench PRIVATE drape_mesh)
  target_compile_definitions(drape_curtain_bench PRIVATE DRAPE_BENCH_MESH_DIR="${DRAPE_BENCH_MESH_DIR}")
  add_dependencies(drape_curtain_bench drape_bench_meshes)
endif()

# drape and Bullet's btSoftBody on the same curtain, side by side: only where Bullet is installed
# (Debian: libbullet-dev, from scripts/setup.sh). CMake's FindBullet module is asked for explicitly:
# Debian's BulletConfig.cmake gives include and library paths relative to the prefix.
find_package(Bullet MODULE QUIET)
if(BULLET_FOUND)
  add_executable(drape_bullet_peer bullet_peer.cpp)
  # SYSTEM: Bullet's own headers are not clean under our warning flags.
  target_include_directories(drape_bullet_peer SYSTEM PRIVATE ${BULLET_INCLUDE_DIRS})
  target_link_libraries(drape_bullet_peer PRIVATE drape ${BULLET_LIBRARIES} drape_warnings)
else()
  message(STATUS "Bullet not found: drape_bullet_peer is not built (scripts/setup.sh installs libbullet-dev)")
endif()

# Issue 9, "cloth that holds": the curtain's stretch, a ball shot into it, heavy balls dropped on the
# net and very fast shots, with physical figures (stretch, went through, ball height) as counters.
add_executable(drape_holding_bench holding_bench.cpp)
target_link_libraries(drape_holding_bench PRIVATE drape benchmark::benchmark drape_warnings)
# Decides "through" the way the tests do (tests/cloth_side.h).
target_include_directories(drape_holding_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)

# Issue 11: drape, Bullet, NvCloth and Jolt on the same cloths in one run (bench/peers/).
add_subdirectory(peers)
