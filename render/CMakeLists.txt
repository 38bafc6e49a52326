# drape_render: the OpenGL 3.3 core renderer of a World, offscreen EGL targets and PNG images.
# The core library never depends on it. GL is loaded through libepoxy (GLEW fails under EGL).
find_package(PkgConfig REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
set(OpenGL_GL_PREFERENCE GLVND)
find_package(OpenGL REQUIRED COMPONENTS OpenGL)
find_library(STB_LIBRARY stb REQUIRED)

add_library(drape_render STATIC
  src/camera.cpp
  src/picking.cpp
  src/image.cpp
  src/offscreen.cpp
  src/render_target.cpp
  src/gl_program.cpp
  src/meshes.cpp
  src/cloth_drawing.cpp
  src/shaders.cpp
  src/renderer.cpp
)
target_include_directories(drape_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(drape_render
  PUBLIC drape
  PRIVATE PkgConfig::EPOXY ${STB_LIBRARY} drape_warnings)
