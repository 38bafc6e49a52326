# The drape program. The target is drape_cli because the library already owns the name drape; the
# executable is still called drape. One source file per sub-command (see command.h); the interactive
# demo's window, input and panel live in demo/ (library drape_demo).
find_package(CLI11 CONFIG REQUIRED)

add_subdirectory(demo)

add_executable(drape_cli
  main.cpp
  command.cpp
  run_command.cpp
  validate_command.cpp
  render_command.cpp
  render_job.cpp
  image_size.cpp
  number_options.cpp
  demo_command.cpp
)
set_target_properties(drape_cli PROPERTIES OUTPUT_NAME drape)
target_link_libraries(drape_cli PRIVATE drape_scene drape_render drape_demo CLI11::CLI11 drape_warnings)
# Where `drape demo` finds its default scene and the scene list when run from outside the repository.
target_compile_definitions(drape_cli PRIVATE DRAPE_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
install(TARGETS drape_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
