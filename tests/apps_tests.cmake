# Tests of the scene loader (scene/) and the drape program (apps/drape/). Included from
# tests/CMakeLists.txt, which defines drape_add_test.
find_package(nlohmann_json 3 REQUIRED)

drape_add_test(drape_scene_tests SOURCES
  scene_file_test.cpp
  scene_collider_test.cpp
  scene_attachment_test.cpp
  scene_self_collision_test.cpp
  output_file_test.cpp
  scene_mutation_test.cpp
  seed_shots_test.cpp
  determinism_hash_test.cpp
  soak_test.cpp
  mesh_file_test.cpp
  LIBS drape_scene drape_mesh nlohmann_json::nlohmann_json
)

# Runs the built program, so it needs its path and must be built after it.
drape_add_test(drape_cli_tests SOURCES
  cli_test.cpp
  export_cli_test.cpp
  LIBS drape_mesh nlohmann_json::nlohmann_json
)
find_package(TinyGLTF REQUIRED)
target_link_libraries(drape_cli_tests PRIVATE TinyGLTF::TinyGLTF)  # reads the glTF export back
target_compile_definitions(drape_cli_tests PRIVATE DRAPE_CLI_PATH="$<TARGET_FILE:drape_cli>")
add_dependencies(drape_cli_tests drape_cli)
include(${CMAKE_CURRENT_SOURCE_DIR}/demo_tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/render_tests.cmake)

# The glTF export against the Khronos validator (a shell script: it runs the program and node).
add_test(NAME GltfExport.KhronosValidatorFindsNoError
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/gltf_validator_test.sh $<TARGET_FILE:drape_cli> ${PROJECT_SOURCE_DIR})
set_tests_properties(GltfExport.KhronosValidatorFindsNoError PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
