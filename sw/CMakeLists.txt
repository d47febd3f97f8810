# The firmware, built with sw/cmake/arm-none-eabi.cmake as an ExternalProject
# of the top-level build. Each app becomes <app>.elf in the firmware output
# directory, where scenarios find it by name (software.firmware: hello).
cmake_minimum_required(VERSION 3.22)
project(slamvp_firmware C CXX ASM)

set(CMAKE_C_STANDARD 11)
set(CMAKE_CXX_STANDARD 17)
# Eigen (fixed-size only: no heap) for the SLAM firmware's math. Its NEON
# packet math does not compile for arm-none-eabi (int32_t is long there), and
# the math is in double, which the Cortex-A9's NEON does not vectorise:
# scalar VFP code.
find_path(SLAMVP_EIGEN_INCLUDE Eigen/Dense PATHS /usr/include/eigen3 NO_CMAKE_FIND_ROOT_PATH REQUIRED)
add_library(eigen_fixed INTERFACE)
target_include_directories(eigen_fixed SYSTEM INTERFACE ${SLAMVP_EIGEN_INCLUDE})
target_compile_definitions(eigen_fixed INTERFACE EIGEN_DONT_VECTORIZE EIGEN_NO_MALLOC)
add_compile_options(-Wall -Wextra -O2 -g)

set(SLAMVP_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/..)
add_library(bsp STATIC bsp/startup.S bsp/uart.c bsp/syscalls.c bsp/trace.c bsp/gic.c bsp/timer.c
            bsp/platform.c)
target_include_directories(bsp PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/bsp ${SLAMVP_ROOT}/vp/periph)
# Drivers for the platform's DMA engines and IPs (register maps from vp/periph and ip/).
add_library(drivers STATIC drivers/vdma.c drivers/dma.c drivers/fast_brief.c drivers/correlator.c
            drivers/hoofr_extract.c drivers/hoofr_match.c)
target_include_directories(drivers PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/drivers ${SLAMVP_ROOT}/ip)
target_link_libraries(drivers PUBLIC bsp)
# The vision algorithms on the CPU, the IPs' software twins (tables from ip/).
add_library(vision STATIC vision/fast_brief_sw.c vision/correlator_sw.c vision/hoofr_extract_sw.c
            vision/hoofr_match_sw.c)
target_include_directories(vision PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/vision)
target_link_libraries(vision PUBLIC drivers)

# The HOOFR front end's extraction and matching, shared by the hoofr and
# frontend apps.
add_library(hoofr_pipeline STATIC pipeline/hoofr_pipeline.c)
target_include_directories(hoofr_pipeline PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/pipeline)
target_link_libraries(hoofr_pipeline PUBLIC vision drivers bsp)

# The SLAM front end's pose code (C++, fixed-size Eigen): also built for the
# host by tests/, where its unit tests run.
add_library(slam STATIC slam/geometry.cpp slam/pose.cpp slam/tracker.cpp slam/ekf.cpp
            slam/active_search.cpp slam/mono_slam.cpp)
target_include_directories(slam PUBLIC ${SLAMVP_ROOT})
target_link_libraries(slam PUBLIC eigen_fixed)

function(slamvp_app name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE vision drivers bsp)
  # Startup first, so the vectors lead the image; the BSP's syscalls resolve newlib.
  target_link_options(${name} PRIVATE -T${CMAKE_CURRENT_SOURCE_DIR}/bsp/link.ld -Wl,--whole-archive
                      $<TARGET_FILE:bsp> -Wl,--no-whole-archive)
  # LINK_DEPENDS: a changed memory layout relinks every image.
  set_target_properties(${name} PROPERTIES SUFFIX ".elf" RUNTIME_OUTPUT_DIRECTORY ${SLAMVP_FIRMWARE_DIR}
                                           LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bsp/link.ld)
endfunction()

# Each app is apps/NAME/main.c.
foreach(app hello fault_unmapped timer_irq compute selftest exit_code memstress camera_frames
            dma_test features bad_report track vga_capture hoofr)
  slamvp_app(${app} apps/${app}/main.c)
endforeach()
target_link_libraries(hoofr PRIVATE hoofr_pipeline)

# C++ apps (apps/NAME/main.cpp).
slamvp_app(eigen_check apps/eigen_check/main.cpp)
target_link_libraries(eigen_check PRIVATE eigen_fixed)
target_link_options(eigen_check PRIVATE -u _printf_float)  # nano printf with %g
slamvp_app(frontend apps/frontend/main.cpp)
target_link_libraries(frontend PRIVATE slam hoofr_pipeline)
slamvp_app(slam_ekf apps/slam_ekf/main.cpp)
target_link_libraries(slam_ekf PRIVATE slam)
target_link_options(slam_ekf PRIVATE -u _printf_float)  # %g in its settings line
