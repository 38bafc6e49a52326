# The drape program. The target is drape_cli because the library already owns the name drape; the
# executable is still called drape. One source file per sub-command (see command.h).
find_package(CLI11 CONFIG REQUIRED)

add_executable(drape_cli
  main.cpp
  run_command.cpp
  validate_command.cpp
)
set_target_properties(drape_cli PROPERTIES OUTPUT_NAME drape)
target_link_libraries(drape_cli PRIVATE drape_scene CLI11::CLI11 drape_warnings)
install(TARGETS drape_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
