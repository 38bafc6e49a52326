# libFuzzer targets (clang only): the scene loader on any bytes, load-then-step, and the program's
# command line (cli_arguments: any argument list parsed in-process), and mesh files (mesh_file). Built by the
# `fuzz` preset, which compiles everything with address and undefined-behaviour sanitizers and
# libFuzzer's coverage; scripts/fuzz.sh TARGET SECONDS runs one on a copy of its seed corpus.
foreach(target scene_loader load_and_step)
  add_executable(${target}_fuzz ${target}_fuzz.cpp)
  target_link_libraries(${target}_fuzz PRIVATE drape_scene drape drape_warnings)
  target_link_options(${target}_fuzz PRIVATE -fsanitize=fuzzer)
endforeach()
# Mesh files in memory (OBJ, glTF, GLB), then the mesh as a cloth.
add_executable(mesh_file_fuzz mesh_file_fuzz.cpp)
target_link_libraries(mesh_file_fuzz PRIVATE drape_mesh drape drape_warnings)
target_link_options(mesh_file_fuzz PRIVATE -fsanitize=fuzzer)
add_executable(cli_arguments_fuzz cli_arguments_fuzz.cpp)
target_link_libraries(cli_arguments_fuzz PRIVATE drape_cli_program drape_warnings)
target_link_options(cli_arguments_fuzz PRIVATE -fsanitize=fuzzer)
