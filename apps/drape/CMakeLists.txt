# The drape program. The target is drape_cli because the library already owns the name drape; the
# executable is still called drape. One source file per sub-command (see command.h); the interactive
# demo's window, input and panel live in demo/ (library drape_demo).
find_package(CLI11 CONFIG REQUIRED)

add_subdirectory(demo)

# The sub-commands and the parser that picks one (program.h), as a library so that the argument
# fuzzer (fuzz/) parses command lines in-process; main.cpp only runs what it chose.
add_library(drape_cli_program STATIC
  program.cpp
  command.cpp
  run_command.cpp
  export_command.cpp
  validate_command.cpp
  render_command.cpp
  render_job.cpp
  image_size.cpp
  number_options.cpp
  demo_command.cpp
)
target_include_directories(drape_cli_program PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(drape_cli_program PUBLIC drape_scene drape_mesh drape_render drape_demo CLI11::CLI11
                      PRIVATE drape_warnings)
# Where `drape demo` finds its default scene and the scene list when run from outside the repository.
target_compile_definitions(drape_cli_program PRIVATE DRAPE_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")

add_executable(drape_cli main.cpp)
set_target_properties(drape_cli PROPERTIES OUTPUT_NAME drape)
target_link_libraries(drape_cli PRIVATE drape_cli_program drape_warnings)
install(TARGETS drape_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
