# drape_peers: drape, Bullet, NvCloth and Jolt on the same cloths in one process run (issue 11).
#
# NvCloth (CPU solver) and Jolt (soft bodies) are built from their sources, from the folder named by
# DRAPE_PEERS_DIR (for this project ../shared/peers: see the `peers` preset), into this build tree:
# never copied into drape, and never part of the default build or CI (Jolt alone takes about eight
# minutes on two cores). Without DRAPE_PEERS_DIR, drape_peers still exists as a target outside `all`
# (drape and Bullet only): `cmake --build build/release --target drape_peers`.

include(ExternalProject)

set(peer_sources peer_driver.cpp peer_cloths.cpp drape_engine.cpp)
set(peer_definitions "")
set(peer_libraries drape)

# Bullet, as drape_bullet_peer finds it (Debian's libbullet-dev).
find_package(Bullet MODULE QUIET)
if(BULLET_FOUND)
  add_library(drape_peers_bullet OBJECT bullet_engine.cpp)
  target_include_directories(drape_peers_bullet SYSTEM PRIVATE ${BULLET_INCLUDE_DIRS})
  target_link_libraries(drape_peers_bullet PRIVATE drape drape_warnings)
  target_include_directories(drape_peers_bullet PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
  list(APPEND peer_libraries drape_peers_bullet ${BULLET_LIBRARIES})
  list(APPEND peer_definitions DRAPE_PEER_BULLET)
endif()

if(DRAPE_PEERS_DIR)
  if(NOT EXISTS "${DRAPE_PEERS_DIR}/NvCloth/NvCloth/compiler/cmake/linux/CMakeLists.txt"
     OR NOT EXISTS "${DRAPE_PEERS_DIR}/JoltPhysics/Build/CMakeLists.txt")
    message(FATAL_ERROR "DRAPE_PEERS_DIR=${DRAPE_PEERS_DIR} holds no NvCloth/ and JoltPhysics/ sources")
  endif()
  get_filename_component(peers_root "${DRAPE_PEERS_DIR}" REALPATH)

  # --- Jolt: the static library in Distribution (no profiler, no debug renderer: its fastest build).
  # Every option that sets a public define or an instruction-set flag is given explicitly, because
  # the same defines and flags must be used below where jolt_engine.cpp includes Jolt's headers: a
  # mismatch breaks the ABI silently (jolt_engine.cpp also checks JPH::VerifyJoltVersionID()).
  # Compute (hair only) and the GPU back ends are off: they add sources and defines a cloth never uses.
  set(jolt_binary ${CMAKE_BINARY_DIR}/jolt)
  ExternalProject_Add(jolt_build
    SOURCE_DIR ${peers_root}/JoltPhysics/Build
    BINARY_DIR ${jolt_binary}
    CMAKE_GENERATOR Ninja
    CMAKE_ARGS -DCMAKE_BUILD_TYPE=Distribution -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
               -DTARGET_UNIT_TESTS=OFF -DTARGET_HELLO_WORLD=OFF -DTARGET_PERFORMANCE_TEST=OFF
               -DTARGET_SAMPLES=OFF -DTARGET_VIEWER=OFF -DENABLE_OBJECT_STREAM=OFF
               -DINTERPROCEDURAL_OPTIMIZATION=OFF -DGENERATE_DEBUG_SYMBOLS=OFF -DENABLE_INSTALL=OFF
               -DDOUBLE_PRECISION=OFF -DCROSS_PLATFORM_DETERMINISTIC=OFF -DUSE_ASSERTS=OFF
               -DOBJECT_LAYER_BITS=16 -DUSE_SSE4_1=ON -DUSE_SSE4_2=ON -DUSE_AVX=ON -DUSE_AVX2=ON
               -DUSE_AVX512=OFF -DUSE_LZCNT=ON -DUSE_TZCNT=ON -DUSE_F16C=ON -DUSE_FMADD=ON
               -DJPH_USE_DX12=OFF -DJPH_USE_VK=OFF -DJPH_USE_MTL=OFF -DJPH_USE_CPU_COMPUTE=OFF
    # Two jobs at most: the reference machine has two cores.
    BUILD_COMMAND ${CMAKE_COMMAND} --build <BINARY_DIR> -j 2
    BUILD_BYPRODUCTS ${jolt_binary}/libJolt.a
    INSTALL_COMMAND ""
    USES_TERMINAL_BUILD ON)
  add_library(peer_jolt STATIC IMPORTED GLOBAL)
  set_target_properties(peer_jolt PROPERTIES IMPORTED_LOCATION ${jolt_binary}/libJolt.a)
  # What Jolt.cmake makes PUBLIC for the options above (checked against build/peers/jolt/build.ninja).
  target_include_directories(peer_jolt SYSTEM INTERFACE ${peers_root}/JoltPhysics)
  target_compile_definitions(peer_jolt INTERFACE NDEBUG JPH_OBJECT_LAYER_BITS=16 JPH_USE_AVX2 JPH_USE_AVX
                             JPH_USE_SSE4_1 JPH_USE_SSE4_2 JPH_USE_LZCNT JPH_USE_TZCNT JPH_USE_F16C JPH_USE_FMADD)
  target_compile_options(peer_jolt INTERFACE -mavx2 -mbmi -mpopcnt -mlzcnt -mf16c -mfma -mfpmath=sse -pthread)
  target_link_options(peer_jolt INTERFACE -pthread)
  add_dependencies(peer_jolt jolt_build)

  # --- NvCloth 1.1.6: its shared library, CPU solver only (no CUDA, no DX11). Its CMake reads
  # GW_DEPS_ROOT (the folder above NvCloth/ and PxShared/, with a trailing slash) from the environment.
  set(nvcloth_binary ${CMAKE_BINARY_DIR}/nvcloth)
  set(nvcloth_env ${CMAKE_COMMAND} -E env GW_DEPS_ROOT=${peers_root}/NvCloth/)
  ExternalProject_Add(nvcloth_build
    SOURCE_DIR ${peers_root}/NvCloth/NvCloth/compiler/cmake/linux
    BINARY_DIR ${nvcloth_binary}
    CONFIGURE_COMMAND ${nvcloth_env} ${CMAKE_COMMAND} -S <SOURCE_DIR> -B <BINARY_DIR> -G Ninja
                      -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER} -DTARGET_BUILD_PLATFORM=linux
                      -DCMAKE_BUILD_TYPE=release -DNV_CLOTH_ENABLE_CUDA=0 -DPX_GENERATE_GPU_PROJECTS=0
                      -DPX_OUTPUT_DLL_DIR=${nvcloth_binary}/out -DPX_OUTPUT_LIB_DIR=${nvcloth_binary}/out
                      -DPX_OUTPUT_EXE_DIR=${nvcloth_binary}/out
    BUILD_COMMAND ${nvcloth_env} ${CMAKE_COMMAND} --build <BINARY_DIR> -j 2
    BUILD_BYPRODUCTS ${nvcloth_binary}/out/libNvCloth.so
    INSTALL_COMMAND ""
    USES_TERMINAL_BUILD ON)
  add_library(peer_nvcloth SHARED IMPORTED GLOBAL)
  set_target_properties(peer_nvcloth PROPERTIES IMPORTED_LOCATION ${nvcloth_binary}/out/libNvCloth.so
                                                IMPORTED_NO_SONAME ON)
  target_include_directories(peer_nvcloth SYSTEM INTERFACE ${peers_root}/NvCloth/NvCloth/include
                             ${peers_root}/NvCloth/NvCloth/extensions/include ${peers_root}/NvCloth/PxShared/include)
  # The release build's defines that its public headers read.
  target_compile_definitions(peer_nvcloth INTERFACE NDEBUG NV_CLOTH_ENABLE_CUDA=0 NV_CLOTH_ENABLE_DX11=0)
  add_dependencies(peer_nvcloth nvcloth_build)

  # One object library per peer, so that only its own file sees its headers and flags.
  add_library(drape_peers_jolt OBJECT jolt_engine.cpp)
  target_link_libraries(drape_peers_jolt PRIVATE peer_jolt drape drape_warnings)
  # Jolt is built without RTTI: classes derived from its interfaces here must not ask for its typeinfo.
  target_compile_options(drape_peers_jolt PRIVATE -fno-rtti)
  add_library(drape_peers_nvcloth OBJECT nvcloth_engine.cpp)
  target_link_libraries(drape_peers_nvcloth PRIVATE peer_nvcloth drape drape_warnings)
  target_include_directories(drape_peers_jolt PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
  target_include_directories(drape_peers_nvcloth PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
  list(APPEND peer_libraries drape_peers_jolt peer_jolt drape_peers_nvcloth peer_nvcloth)
  list(APPEND peer_definitions DRAPE_PEER_JOLT DRAPE_PEER_NVCLOTH)
  set(peers_in_all "")
  message(STATUS "drape_peers: NvCloth and Jolt from ${peers_root}")
else()
  set(peers_in_all EXCLUDE_FROM_ALL)
  message(STATUS "DRAPE_PEERS_DIR not set: drape_peers is built on request only, without NvCloth and Jolt "
                 "(the `peers` preset sets it)")
endif()

add_executable(drape_peers ${peers_in_all} ${peer_sources})
target_link_libraries(drape_peers PRIVATE ${peer_libraries} drape_warnings)
target_compile_definitions(drape_peers PRIVATE ${peer_definitions})
target_include_directories(drape_peers PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
# The mesh cloths come from OBJ files (drape_mesh reads them) written by scripts/make_meshes.py.
if(TARGET drape_mesh AND DRAPE_BENCH_MESH_DIR)
  target_link_libraries(drape_peers PRIVATE drape_mesh)
  target_compile_definitions(drape_peers PRIVATE DRAPE_PEER_MESHES DRAPE_BENCH_MESH_DIR="${DRAPE_BENCH_MESH_DIR}")
  add_dependencies(drape_peers drape_bench_meshes)
endif()
