# drape_scene: JSON scene files -> world definitions (with validation and field-path messages), building a
# World from them, and the run dump writer. nlohmann-json stays private: no JSON type is in a public header.
find_package(nlohmann_json 3 REQUIRED)

add_library(drape_scene STATIC
  src/scene_file.cpp
  src/scene_world.cpp
  src/scene_motion.cpp
  src/dump.cpp
  src/output_file.cpp
)
target_include_directories(drape_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(drape_scene
  PUBLIC drape
  PRIVATE drape_mesh nlohmann_json::nlohmann_json drape_warnings)
