# drape_demo: the interactive demo's window (GLFW, OpenGL 3.3 core), input, ImGui panel and step clock.
# The step clock, the scene list and the input tables need no window, so they are unit-tested.
find_package(PkgConfig REQUIRED)
find_package(glfw3 REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

add_library(drape_demo STATIC
  cloth_surfaces.cpp
  collider_shapes.cpp
  demo_app.cpp
  demo_input.cpp
  demo_panel.cpp
  particle_drag.cpp
  scene_list.cpp
  simulation_switches.cpp
  step_clock.cpp
)
target_include_directories(drape_demo PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# libimgui.a holds the GLFW backend, so glfw comes after it on the link line.
target_link_libraries(drape_demo
  PUBLIC drape drape_scene drape_render
  PRIVATE PkgConfig::IMGUI glfw drape_warnings)
