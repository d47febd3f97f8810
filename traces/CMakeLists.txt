# slamvp-trace: the trace-analysis tool (slamvp_trace.py), put beside slamvp in
# the build directory and installed with it, and its tests on traces/golden.
# Debian's python3 first: python3-matplotlib (scripts/setup.sh) is installed
# for it, not for another python3 earlier on PATH.
find_program(SLAMVP_TRACE_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT SLAMVP_TRACE_PYTHON)
  find_program(SLAMVP_TRACE_PYTHON NAMES python3 REQUIRED)
endif()

set(SLAMVP_TRACE_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/slamvp_trace.py)
configure_file(slamvp-trace.in ${PROJECT_BINARY_DIR}/slamvp-trace @ONLY
               FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE
                                WORLD_READ WORLD_EXECUTE)

set(SLAMVP_TRACE_SCRIPT ${CMAKE_INSTALL_FULL_DATADIR}/slamvp/slamvp_trace.py)
configure_file(slamvp-trace.in ${CMAKE_CURRENT_BINARY_DIR}/install/slamvp-trace @ONLY)
install(FILES slamvp_trace.py DESTINATION ${CMAKE_INSTALL_DATADIR}/slamvp)
install(PROGRAMS ${CMAKE_CURRENT_BINARY_DIR}/install/slamvp-trace DESTINATION ${CMAKE_INSTALL_BINDIR})

foreach(suite Summary Latency CriticalPath Compare Plot BadInput CriticalPathLive)
  add_test(NAME trace.${suite}
           COMMAND ${SLAMVP_TRACE_PYTHON} -m unittest -v test_slamvp_trace.${suite}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(trace.${suite} PROPERTIES
    ENVIRONMENT "SLAMVP_TRACE=${PROJECT_BINARY_DIR}/slamvp-trace;SLAMVP_BINARY=$<TARGET_FILE:slamvp>;PYTHONDONTWRITEBYTECODE=1")
endforeach()
