# drape_mesh: triangle meshes from OBJ (tinyobjloader) and glTF 2.0 (tinygltf) files, for cloth, and
# cloth animation out to OBJ sequences and PC2 point caches. Both
# libraries are Debian's (libtinyobjloader-dev, libtinygltf-dev; Debian builds tinygltf as a shared
# library) and stay private to this target: no header of theirs is in a public one.
find_package(tinyobjloader REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_library(drape_mesh STATIC
  src/mesh_file.cpp
  src/obj_file.cpp
  src/gltf_file.cpp
  src/animation_export.cpp
  src/gltf_export.cpp
)
target_include_directories(drape_mesh PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(drape_mesh
  PUBLIC drape
  PRIVATE tinyobjloader::tinyobjloader TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json drape_warnings)
