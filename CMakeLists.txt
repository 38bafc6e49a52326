cmake_minimum_required(VERSION 3.22)
project(drape VERSION 0.1.0 LANGUAGES CXX)

# drape: real-time cloth and projectile physics.
# Targets: drape (library, no GL / window / file formats), drape_scene (JSON scene files),
# drape_render (OpenGL renderer), drape_demo (the window),
# drape (program), tests, benchmarks, examples.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(DRAPE_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(DRAPE_BUILD_TESTS "Build the unit tests" ON)
option(DRAPE_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(DRAPE_BUILD_APPS "Build the drape program and scene loader" ON)
option(DRAPE_BUILD_EXAMPLES "Build the examples" ON)
option(DRAPE_BUILD_FUZZERS "Build the libFuzzer targets (clang; the fuzz preset)" OFF)

include(GNUInstallDirs)

# Warnings for every target of ours.
add_library(drape_warnings INTERFACE)
target_compile_options(drape_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                       -Wno-sign-conversion)
if(DRAPE_WARNINGS_AS_ERRORS)
  target_compile_options(drape_warnings INTERFACE -Werror)
endif()

add_subdirectory(src)
if(DRAPE_BUILD_APPS)
  add_subdirectory(mesh)
  add_subdirectory(scene)
  add_subdirectory(render)
  add_subdirectory(apps/drape)
endif()
if(DRAPE_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(DRAPE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(DRAPE_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(DRAPE_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

# Install: library, headers and a CMake package so that find_package(drape) gives drape::drape.
include(CMakePackageConfigHelpers)
install(TARGETS drape EXPORT drapeTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/drape DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT drapeTargets NAMESPACE drape:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/drape)
configure_package_config_file(cmake/drapeConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/drapeConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/drape)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/drapeConfigVersion.cmake
                                 COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/drapeConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/drapeConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/drape)
