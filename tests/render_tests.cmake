# Tests of the renderer (render/): camera math and picking, and images of the seed scenes rendered
# offscreen through EGL (Mesa's surfaceless platform, so no display is needed). Included from
# apps_tests.cmake.
# drape_demo gives the scene's cloth surfaces (cloth_surfaces.h), as the demo and drape render use them.
drape_add_test(drape_render_tests SOURCES
  render_test.cpp
  LIBS drape_render drape_scene drape_demo
)

# `drape render` run as a program.
drape_add_test(drape_render_cli_tests SOURCES
  render_cli_test.cpp
  LIBS drape_render
)
target_compile_definitions(drape_render_cli_tests PRIVATE DRAPE_CLI_PATH="$<TARGET_FILE:drape_cli>")
add_dependencies(drape_render_cli_tests drape_cli)

# Renderer::draw allocates nothing per frame (a counting operator new of its own).
drape_add_test(drape_render_allocation_tests SOURCES
  render_allocation_test.cpp
  LIBS drape_render drape_scene
)
