# Tests of the interactive demo (apps/drape/demo/ and `drape demo`). Included from apps_tests.cmake.
# Unit tests need no window; the window tests run the program under Xvfb (xvfb-run, which CI
# installs: without it they fail rather than skip, so a missing package cannot hide a broken demo).

# Step clock, scene list and input tables: no GL.
drape_add_test(drape_demo_tests SOURCES
  step_clock_test.cpp
  scene_list_test.cpp
  demo_input_test.cpp
  demo_drag_test.cpp
  LIBS drape_demo
)

# Bad input, and the video instead of a window where there is no display.
drape_add_test(drape_demo_cli_tests SOURCES
  demo_cli_test.cpp
)
target_compile_definitions(drape_demo_cli_tests PRIVATE DRAPE_CLI_PATH="$<TARGET_FILE:drape_cli>")
add_dependencies(drape_demo_cli_tests drape_cli)

find_program(XVFB_RUN xvfb-run)
if(NOT XVFB_RUN)
  set(XVFB_RUN xvfb-run-not-found)  # the scripts below then fail with a message naming the package
endif()
# Mesa's GL drivers leak at exit; under AddressSanitizer that would fail every GL test.
set(DEMO_TEST_ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
set(DEMO_TEST_DIR ${CMAKE_CURRENT_BINARY_DIR}/demo_window_tests)

# The window opens, draws 120 frames of the net scene with shots every half second, and exits 0.
add_test(NAME demo_window_runs_net_scene
  COMMAND ${CMAKE_COMMAND} -DXVFB_RUN=${XVFB_RUN} -DDRAPE=$<TARGET_FILE:drape_cli>
    -DWORK_DIR=${DEMO_TEST_DIR}/net -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    "-DARGUMENTS=demo scenes/net.json --frames 120 --autofire 0.5 --report-fps"
    "-DEXPECT=demo: scene=scenes/net.json frames=120 seconds=[0-9.]+ fps=[0-9.]+ sim_ms_per_step=[0-9.]+ renderer=\".+\" size=[0-9]+x[0-9]+"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/demo_run_under_xvfb.cmake)

# A world that becomes non-finite pauses the demo with a message; unattended (--frames) it exits 1.
add_test(NAME demo_non_finite_state_exits_with_one
  COMMAND ${CMAKE_COMMAND} -DXVFB_RUN=${XVFB_RUN} -DDRAPE=$<TARGET_FILE:drape_cli>
    -DWORK_DIR=${DEMO_TEST_DIR}/non_finite -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    "-DARGUMENTS=demo tests/data/non_finite_scene.json --frames 30" -DEXPECT_STATUS=1
    "-DEXPECT=drape: step [0-9]+ \\(t = [0-9.]+ s\\): the simulation state became non-finite"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/demo_run_under_xvfb.cmake)

# Deterministic mode gives exactly the state `drape run` gives: the same dump bytes.
add_test(NAME demo_steps_per_frame_matches_run_dump
  COMMAND ${CMAKE_COMMAND} -DXVFB_RUN=${XVFB_RUN} -DDRAPE=$<TARGET_FILE:drape_cli>
    -DWORK_DIR=${DEMO_TEST_DIR}/determinism -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/demo_determinism.cmake)

# The switches' keys and a drag, pressed in the window by xdotool (which CI installs, like Xvfb).
add_test(NAME demo_window_keys_and_drag
  COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x720x24" sh ${CMAKE_CURRENT_SOURCE_DIR}/demo_window_input_test.sh
    $<TARGET_FILE:drape_cli>
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# One at a time: two `xvfb-run -a` starting together race for the same display number, and the one
# that loses can fail to clean up after itself (exit 5: a clean-clone CI run saw it).
set_tests_properties(demo_window_runs_net_scene demo_non_finite_state_exits_with_one
  demo_steps_per_frame_matches_run_dump demo_window_keys_and_drag PROPERTIES
  ENVIRONMENT "${DEMO_TEST_ENVIRONMENT}" TIMEOUT 300 RESOURCE_LOCK xvfb)
