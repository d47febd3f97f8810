include(GoogleTest)

#Scenario layer and units : plain GoogleTest, no SystemC.
add_executable(slamvp_config_tests
  unit/test_units.cpp
  unit/test_scenario.cpp
  unit/test_sweep_spec.cpp
  unit/test_fpga.cpp
  unit/test_simctrl_parameters.cpp
)
target_link_libraries(slamvp_config_tests PRIVATE slamvp_scenario GTest::gtest_main slamvp_warnings)
target_compile_definitions(slamvp_config_tests PRIVATE SLAMVP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(slamvp_config_tests TEST_PREFIX "config." DISCOVERY_TIMEOUT 30)

#A test binary that runs the command line or builds models : it knows where
#the slamvp binary, the sources and its scratch space are, and waits for the
#platform and the firmware to be built. `prefix` names its tests under ctest.
function(slamvp_test_binary name prefix)
  add_executable(${name} ${ARGN})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    SLAMVP_FIRMWARE_DIR="${SLAMVP_FIRMWARE_DIR}"
    SLAMVP_BINARY="$<TARGET_FILE:slamvp>"
    SLAMVP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SLAMVP_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp")
  add_dependencies(${name} firmware slamvp)
  gtest_discover_tests(${name} TEST_PREFIX "${prefix}." DISCOVERY_TIMEOUT 30
                       PROPERTIES ENVIRONMENT "SYSTEMC_DISABLE_COPYRIGHT_MESSAGE=1")
endfunction()

#Component models : libsystemc provides main() and calls sc_main, which runs
#the tests.SystemC allows one elaboration per process, so every test runs
#in a process of its own(gtest_discover_tests does that under ctest).
slamvp_test_binary(slamvp_model_tests model
  support/sc_main.cpp
  unit/test_clock.cpp
  unit/test_stats.cpp
  unit/test_trace.cpp
  unit/test_memory.cpp
  unit/test_router.cpp
  unit/test_traffic.cpp
  unit/test_camera.cpp
  unit/test_ddr3_timing.cpp
  unit/test_protocol_checker.cpp
  unit/test_interconnect.cpp
  unit/test_arbitration.cpp
  unit/test_ddr3_controller.cpp
  unit/test_elf_image.cpp
  unit/test_cache_model.cpp
  unit/test_cpu_debug.cpp
  unit/test_gdb_stub.cpp
  unit/test_synthetic_scene.cpp
  unit/test_image_sources.cpp
  unit/test_prefetch.cpp
  unit/test_pool.cpp
  unit/test_vdma.cpp
  unit/test_vdma_mm2s.cpp
  unit/test_fast_brief_core.cpp
  unit/test_hoofr_extract_core.cpp
  unit/test_hoofr_extract_model.cpp
  unit/test_hoofr_match_core.cpp
  unit/test_hoofr_match_model.cpp
  unit/test_hoofr_sw.cpp
  unit/test_trajectory_error.cpp
  unit/test_fast_brief_model.cpp
  unit/test_record_stream.cpp
  unit/test_correlator_core.cpp
  unit/test_correlator_model.cpp
  unit/test_axi_dma.cpp
  unit/test_register_bank.cpp
  unit/test_register_tables.cpp
  unit/test_uart.cpp
  unit/test_gic.cpp
  unit/test_global_timer.cpp
  unit/test_simctrl.cpp
  unit/test_tracemark.cpp
  support/process.cpp
)
# The firmware's software twins built for the host (plain C, as on the ARM),
# so their tests compare them with the IP cores directly.
add_library(slamvp_vision_host STATIC ${PROJECT_SOURCE_DIR}/sw/vision/fast_brief_sw.c
            ${PROJECT_SOURCE_DIR}/sw/vision/hoofr_extract_sw.c
            ${PROJECT_SOURCE_DIR}/sw/vision/hoofr_match_sw.c)
target_include_directories(slamvp_vision_host PUBLIC ${PROJECT_SOURCE_DIR}/sw/vision
                           ${PROJECT_SOURCE_DIR}/sw/drivers ${PROJECT_SOURCE_DIR}/ip)
target_compile_options(slamvp_vision_host PRIVATE -Wall -Wextra -O2)
target_link_libraries(slamvp_model_tests PRIVATE slamvp_core hoofr_extract_core hoofr_match_core GTest::gtest
                                                 slamvp_vision_host ${OpenCV_LIBS} slamvp_warnings)

#The command line, run as a user runs it : exit codes, messages, run directories.
slamvp_test_binary(slamvp_cli_tests cli
  support/process.cpp
  integration/test_bad_scenarios.cpp
  integration/test_run_outputs.cpp
  integration/test_run_summary.cpp
  integration/test_sweep.cpp
  integration/test_cpu.cpp
  integration/test_cpu_eigen.cpp
  integration/test_gdb.cpp
  integration/test_waves.cpp
)
# The debugger the gdb tests drive (scripts/setup.sh installs it).
find_program(SLAMVP_GDB_MULTIARCH gdb-multiarch)
if(NOT SLAMVP_GDB_MULTIARCH)
  set(SLAMVP_GDB_MULTIARCH /usr/bin/gdb-multiarch)
endif()
target_compile_definitions(slamvp_cli_tests PRIVATE SLAMVP_GDB="${SLAMVP_GDB_MULTIARCH}")
target_link_libraries(slamvp_cli_tests PRIVATE slamvp_scenario GTest::gtest_main nlohmann_json::nlohmann_json ZLIB::ZLIB slamvp_warnings
                                               Eigen3::Eigen)

#The named scenarios run through the CLI, expected figures derived from
#their parameters(needs the kernel's clock domains).
add_subdirectory(example_ip)

slamvp_test_binary(slamvp_contention_tests contention
  support/sc_main.cpp
  support/process.cpp
  integration/test_contention.cpp
  integration/test_cpu_timing.cpp
  integration/test_cpu_selftest.cpp
  integration/test_cpu_memstress.cpp
  integration/test_camera_timing.cpp
  integration/test_vdma.cpp
  integration/test_dma.cpp
  integration/test_features.cpp
  integration/test_tracking.cpp
  integration/test_hoofr.cpp
  integration/test_frontend.cpp
  integration/test_slam_ekf.cpp
  integration/test_metrics.cpp
)
target_link_libraries(slamvp_contention_tests PRIVATE slamvp_core slamvp_slam_host GTest::gtest ${OpenCV_LIBS}
                                                      slamvp_warnings)

#Golden outputs : every scenario for a few frames, every output file(but
#metrics.json's host) equal to tests/golden/<scenario>/ (tests/golden/README.md).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
file(GLOB SLAMVP_SCENARIOS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenarios/*.yaml)
foreach(scenario_file ${SLAMVP_SCENARIOS})
  get_filename_component(scenario ${scenario_file} NAME_WE)
  add_test(NAME golden.${scenario}
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/golden/golden.py check
                   --slamvp $<TARGET_FILE:slamvp> ${scenario})
  set_tests_properties(golden.${scenario} PROPERTIES SKIP_RETURN_CODE 77)
endforeach()

# Fuzz targets (tests/fuzz/README.md). Each harness is replayed on its
# committed corpus (seeds and every crash the fuzzer found) by the ordinary
# build; configured with clang and SLAMVP_FUZZ=ON, it is also a libFuzzer
# binary (scripts/fuzz.sh runs each for a bounded time, as CI does).
foreach(target elf scenario)
  add_executable(slamvp_fuzz_replay_${target} fuzz/fuzz_${target}.cpp fuzz/replay_main.cpp)
  target_include_directories(slamvp_fuzz_replay_${target} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(slamvp_fuzz_replay_${target} PRIVATE slamvp_scenario slamvp_warnings)
  set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/${target})
  if(target STREQUAL "scenario")
    list(APPEND corpus ${PROJECT_SOURCE_DIR}/scenarios)  # every shipped scenario seeds it too
  endif()
  add_test(NAME fuzz.replay_${target} COMMAND slamvp_fuzz_replay_${target} ${corpus})
  if(SLAMVP_FUZZ)
    add_executable(slamvp_fuzz_${target} fuzz/fuzz_${target}.cpp)
    target_include_directories(slamvp_fuzz_${target} PRIVATE ${PROJECT_SOURCE_DIR})
    target_link_libraries(slamvp_fuzz_${target} PRIVATE slamvp_scenario slamvp_warnings)
    target_compile_options(slamvp_fuzz_${target} PRIVATE -fsanitize=fuzzer)
    target_link_options(slamvp_fuzz_${target} PRIVATE -fsanitize=fuzzer)
  endif()
endforeach()

# The SLAM firmware's pose code (sw/slam, C++ and fixed-size Eigen as on the
# ARM) built for the host, and its tests: plain GoogleTest, no SystemC.
add_library(slamvp_slam_host STATIC ${PROJECT_SOURCE_DIR}/sw/slam/geometry.cpp
            ${PROJECT_SOURCE_DIR}/sw/slam/pose.cpp ${PROJECT_SOURCE_DIR}/sw/slam/tracker.cpp
            ${PROJECT_SOURCE_DIR}/sw/slam/ekf.cpp ${PROJECT_SOURCE_DIR}/sw/slam/active_search.cpp
            ${PROJECT_SOURCE_DIR}/sw/slam/mono_slam.cpp)
target_include_directories(slamvp_slam_host PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(slamvp_slam_host PUBLIC EIGEN_DONT_VECTORIZE EIGEN_NO_MALLOC)
target_link_libraries(slamvp_slam_host PUBLIC Eigen3::Eigen PRIVATE slamvp_warnings)
add_executable(slamvp_slam_tests slam/test_slam_pose.cpp slam/test_slam_ekf.cpp
               slam/test_slam_active_search.cpp slam/test_slam_mono.cpp)
target_link_libraries(slamvp_slam_tests PRIVATE slamvp_slam_host GTest::gtest_main slamvp_warnings)
gtest_discover_tests(slamvp_slam_tests TEST_PREFIX "slam." DISCOVERY_TIMEOUT 30)
