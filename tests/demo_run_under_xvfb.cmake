# Runs `drape ARGUMENTS...` under Xvfb from the source directory (so scenes/ is found) and fails
# unless it exits with EXPECT_STATUS (default 0) and, when EXPECT is given, what it prints (standard
# output, then standard error) matches that regular expression.
# -DXVFB_RUN=... -DDRAPE=... -DSOURCE_DIR=... -DWORK_DIR=... "-DARGUMENTS=a b c" [-DEXPECT_STATUS=n]
# [-DEXPECT=regex]
if(NOT EXISTS "${XVFB_RUN}")
  message(FATAL_ERROR "xvfb-run not found (${XVFB_RUN}): install the xvfb package (scripts/setup.sh does)")
endif()
file(MAKE_DIRECTORY "${WORK_DIR}")
separate_arguments(arguments UNIX_COMMAND "${ARGUMENTS}")
execute_process(
  COMMAND "${XVFB_RUN}" -a -s "-screen 0 1280x720x24" "${DRAPE}" ${arguments}
  WORKING_DIRECTORY "${SOURCE_DIR}"
  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT DEFINED EXPECT_STATUS)
  set(EXPECT_STATUS 0)
endif()
if(NOT status EQUAL EXPECT_STATUS)
  message(FATAL_ERROR "drape ${ARGUMENTS} under xvfb-run exited with ${status}, expected ${EXPECT_STATUS}")
endif()
if(DEFINED EXPECT AND NOT "${out}${err}" MATCHES "${EXPECT}")
  message(FATAL_ERROR "the output does not match '${EXPECT}'")
endif()
