# `drape demo --steps-per-frame 1 --frames 200 --dump A` (under Xvfb) and `drape run --steps 200
# --dump B` must write byte-identical dumps: the window, the renderer and ImGui never change the
# simulation. -DXVFB_RUN=... -DDRAPE=... -DSOURCE_DIR=... -DWORK_DIR=...
if(NOT EXISTS "${XVFB_RUN}")
  message(FATAL_ERROR "xvfb-run not found (${XVFB_RUN}): install the xvfb package (scripts/setup.sh does)")
endif()
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
# hanging.json for the cloths and cannons, rail.json for a collider the scene moves (stepScene).
foreach(name hanging rail)
  set(scene "${SOURCE_DIR}/scenes/${name}.json")

  execute_process(
    COMMAND "${XVFB_RUN}" -a -s "-screen 0 1280x720x24"
      "${DRAPE}" demo "${scene}" --frames 200 --steps-per-frame 1 --dump "${WORK_DIR}/${name}_demo.json"
    RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "drape demo exited with ${status}:\n${out}${err}")
  endif()

  execute_process(
    COMMAND "${DRAPE}" run "${scene}" --steps 200 --dump "${WORK_DIR}/${name}_run.json"
    RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "drape run exited with ${status}:\n${out}${err}")
  endif()

  execute_process(COMMAND "${CMAKE_COMMAND}" -E compare_files "${WORK_DIR}/${name}_demo.json" "${WORK_DIR}/${name}_run.json"
                  RESULT_VARIABLE different)
  if(different)
    message(FATAL_ERROR "the demo's dump differs from drape run's: ${WORK_DIR}/${name}_demo.json vs ${WORK_DIR}/${name}_run.json")
  endif()
  message("dumps identical: ${WORK_DIR}/${name}_demo.json")
endforeach()
