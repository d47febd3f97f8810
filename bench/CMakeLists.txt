find_package(benchmark REQUIRED)
add_executable(slamvp_bench bench_platform.cpp bench_main.cpp)
target_link_libraries(slamvp_bench PRIVATE slamvp_core benchmark::benchmark slamvp_warnings)
target_compile_definitions(slamvp_bench PRIVATE SLAMVP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(slamvp_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# The floor under any model of SystemC processes: one activation's cost.
add_executable(slamvp_bench_kernel bench_kernel.cpp bench_main.cpp)
target_link_libraries(slamvp_bench_kernel PRIVATE slamvp_core benchmark::benchmark slamvp_warnings)
set_target_properties(slamvp_bench_kernel PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

add_executable(slamvp_bench_iss bench_iss.cpp bench_main.cpp)
target_link_libraries(slamvp_bench_iss PRIVATE slamvp_core benchmark::benchmark slamvp_warnings)
target_compile_definitions(slamvp_bench_iss PRIVATE SLAMVP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(slamvp_bench_iss PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
add_dependencies(slamvp_bench_iss firmware)

add_executable(slamvp_bench_camera bench_camera.cpp bench_main.cpp)
target_link_libraries(slamvp_bench_camera PRIVATE slamvp_core benchmark::benchmark slamvp_warnings)
set_target_properties(slamvp_bench_camera PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

add_executable(slamvp_bench_fast_brief bench_fast_brief.cpp bench_main.cpp)
target_link_libraries(slamvp_bench_fast_brief PRIVATE slamvp_core fast_brief_core benchmark::benchmark ${OpenCV_LIBS} slamvp_warnings)
set_target_properties(slamvp_bench_fast_brief PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

add_executable(slamvp_bench_correlator bench_correlator.cpp bench_main.cpp)
target_link_libraries(slamvp_bench_correlator PRIVATE slamvp_core correlator_core benchmark::benchmark slamvp_warnings)
set_target_properties(slamvp_bench_correlator PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

add_executable(slamvp_bench_hoofr bench_hoofr.cpp bench_main.cpp)
target_link_libraries(slamvp_bench_hoofr PRIVATE slamvp_core hoofr_extract_core hoofr_match_core benchmark::benchmark slamvp_warnings)
set_target_properties(slamvp_bench_hoofr PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# No SystemC in the pose code: Google Benchmark's own main.
add_executable(slamvp_bench_slam bench_slam.cpp)
target_link_libraries(slamvp_bench_slam PRIVATE slamvp_slam_host benchmark::benchmark_main slamvp_warnings)
set_target_properties(slamvp_bench_slam PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# The scenario benchmark: slamvp run as a user runs it, figures from metrics.json and wait4.
add_executable(slamvp_bench_scenarios bench_scenarios.cpp)
target_link_libraries(slamvp_bench_scenarios PRIVATE nlohmann_json::nlohmann_json slamvp_warnings)
target_compile_definitions(slamvp_bench_scenarios PRIVATE SLAMVP_BINARY="$<TARGET_FILE:slamvp>"
                                                          SLAMVP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(slamvp_bench_scenarios PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
add_dependencies(slamvp_bench_scenarios slamvp firmware)

add_executable(slamvp_bench_render bench_render.cpp bench_main.cpp)
target_link_libraries(slamvp_bench_render PRIVATE slamvp_core benchmark::benchmark slamvp_warnings)
set_target_properties(slamvp_bench_render PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
