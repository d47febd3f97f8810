# The configuration layer: keys, units, the YAML loader; no component in it.
add_library(slamvp_config STATIC
  config/units.cpp
  config/binder.cpp
  config/document.cpp
  config/loader.cpp
  config/yaml_text.cpp
  config/messages.cpp
  config/writers.cpp
  config/sweep.cpp
)
target_include_directories(slamvp_config PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(slamvp_config PUBLIC yaml-cpp PRIVATE slamvp_warnings)

# The scenario: each component's config struct and keys (from its own folder;
# the IPs' folders add theirs, ip/CMakeLists.txt),
# the registered components' sections, the cross-key rules. No SystemC.
add_library(slamvp_scenario STATIC
  scenario/scenario.cpp
  scenario/components.cpp
  scenario/validate.cpp
  scenario/summary.cpp
  kernel/trace_categories.cpp
  bus/bus_config.cpp
  mem/ddr_config.cpp
  cpu/cpu_config.cpp
  camera/camera_config.cpp
  camera/standard_timing.cpp
  camera/frame_store.cpp
  cpu/elf_image.cpp
  bus/register_info.cpp
  traffic/traffic_config.cpp
  periph/vdma/vdma_config.cpp
  periph/axi_dma/dma_config.cpp
  periph/simctrl/parameters.cpp
  fpga/fpga.cpp
)
target_link_libraries(slamvp_scenario PUBLIC slamvp_config PRIVATE slamvp_warnings)
# Where `software.firmware: NAME` finds NAME.elf.
target_compile_definitions(slamvp_scenario PUBLIC SLAMVP_FIRMWARE_DIR="${SLAMVP_FIRMWARE_DIR}")

# The platform: kernel helpers and component models (SystemC/TLM).
add_library(slamvp_core STATIC
  kernel/clock.cpp
  kernel/stats.cpp
  kernel/trace.cpp
  kernel/windowed.cpp
  kernel/waves.cpp
  kernel/report.cpp
  bus/router.cpp
  bus/register_bank.cpp
  bus/device.cpp
  bus/stream_fifo.cpp
  mem/host_memory.cpp
  mem/payload_access.cpp
  mem/fixed_latency_memory.cpp
  mem/ddr3_timing.cpp
  mem/ddr3_controller.cpp
  bus/axi.cpp
  bus/master_stats.cpp
  bus/axi_master.cpp
  bus/interconnect.cpp
  bus/protocol_checker.cpp
  traffic/traffic_generator.cpp
  camera/video_timing.cpp
  camera/geometry.cpp
  camera/synthetic_scene.cpp
  camera/image_source.cpp
  camera/image_codecs.cpp
  camera/png_writer.cpp
  camera/ground_truth.cpp
  camera/prefetch.cpp
  eval/trajectory.cpp
  cpu/cache_model.cpp
  cpu/cortex_a9.cpp
  periph/platform_map.cpp
  periph/component.cpp
  periph/uart/uart.cpp
  periph/simctrl/simctrl.cpp
  periph/tracemark/tracemark.cpp
  periph/gic/gic.cpp
  periph/timer/global_timer.cpp
  periph/vdma/vdma.cpp
  periph/vdma/vdma_mm2s.cpp
  periph/axi_dma/axi_dma.cpp
  camera/camera.cpp
  kernel/frame_table.cpp
  kernel/files.cpp
  top/firmware_reports.cpp
  top/gdb_server.cpp
  debug/rsp.cpp
  debug/gdb_stub.cpp
  debug/tcp_connection.cpp
  top/platform.cpp
  top/run_directory.cpp
  top/run.cpp
  top/run_summary.cpp
  top/sweep.cpp
)
pkg_check_modules(Unicorn REQUIRED IMPORTED_TARGET unicorn)
find_package(PNG REQUIRED)
target_link_libraries(slamvp_core PUBLIC slamvp_scenario slamvp_systemc nlohmann_json::nlohmann_json PkgConfig::Unicorn opencv_core opencv_imgproc Eigen3::Eigen ZLIB::ZLIB
                                  PNG::PNG ${CMAKE_DL_LIBS} PRIVATE slamvp_warnings)
target_include_directories(slamvp_core SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})

# Image files: OpenCV's imgcodecs in a module loaded at the first image read
# or written (vp/camera/image_codecs.h), not linked into every executable.
add_library(slamvp_image_codecs MODULE camera/image_codecs_module.cpp)
target_link_libraries(slamvp_image_codecs PRIVATE opencv_core opencv_imgcodecs slamvp_warnings)
target_include_directories(slamvp_image_codecs SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
set_target_properties(slamvp_image_codecs PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
install(TARGETS slamvp_image_codecs LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/slamvp)
add_dependencies(slamvp_core slamvp_image_codecs)
target_compile_definitions(slamvp_core PRIVATE
  SLAMVP_IMAGE_CODECS_BUILD_PATH="$<TARGET_FILE:slamvp_image_codecs>"
  SLAMVP_INSTALL_LIBDIR="${CMAKE_INSTALL_LIBDIR}")

add_executable(slamvp cli/main.cpp)
target_link_libraries(slamvp PRIVATE slamvp_core CLI11::CLI11 slamvp_warnings)
set_target_properties(slamvp PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
install(TARGETS slamvp RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
