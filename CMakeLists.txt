cmake_minimum_required(VERSION 3.22)
project(slamvp VERSION 0.1.0 LANGUAGES C CXX)
include(GNUInstallDirs)

# SystemC 2.3.4 on Debian is built as C++17; other standards fail to link.
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SLAMVP_WERROR "Treat warnings as errors" OFF)
set(SLAMVP_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined")

find_package(PkgConfig REQUIRED)
pkg_check_modules(SystemC REQUIRED IMPORTED_TARGET systemc)
pkg_check_modules(TLM REQUIRED IMPORTED_TARGET tlm)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs features2d)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(GTest REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(ZLIB REQUIRED)

add_library(slamvp_warnings INTERFACE)
target_compile_options(slamvp_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                                                 -Wnon-virtual-dtor -Wconversion -Wno-sign-conversion)
if(SLAMVP_WERROR)
  target_compile_options(slamvp_warnings INTERFACE -Werror)
endif()
if(SLAMVP_SANITIZE)
  target_compile_options(slamvp_warnings INTERFACE -fsanitize=${SLAMVP_SANITIZE} -fno-omit-frame-pointer
                                                   -fno-sanitize-recover=undefined)
  target_link_options(slamvp_warnings INTERFACE -fsanitize=${SLAMVP_SANITIZE})
endif()
# The fuzz targets (tests/fuzz): our code carries libFuzzer's coverage
# instrumentation; the targets themselves link the fuzzer's main.
option(SLAMVP_FUZZ "Build the libFuzzer targets in tests/fuzz (needs clang)" OFF)
if(SLAMVP_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SLAMVP_FUZZ needs clang (-DCMAKE_CXX_COMPILER=clang++), not ${CMAKE_CXX_COMPILER_ID}")
  endif()
  target_compile_options(slamvp_warnings INTERFACE -fsanitize=fuzzer-no-link)
endif()

# SystemC and TLM headers are third-party: include them as system headers so
# their warnings do not drown ours.
add_library(slamvp_systemc INTERFACE)
target_link_libraries(slamvp_systemc INTERFACE PkgConfig::SystemC)
target_include_directories(slamvp_systemc SYSTEM INTERFACE ${SystemC_INCLUDE_DIRS} ${TLM_INCLUDE_DIRS})

# The firmware: an ExternalProject with the arm-none-eabi toolchain, so one
# build makes the host platform and the ELFs scenarios run (build/firmware/).
find_program(SLAMVP_ARM_GCC arm-none-eabi-gcc)
if(NOT SLAMVP_ARM_GCC)
  message(FATAL_ERROR "arm-none-eabi-gcc not found: run scripts/setup.sh (installs gcc-arm-none-eabi)")
endif()
set(SLAMVP_FIRMWARE_DIR ${PROJECT_BINARY_DIR}/firmware)
include(ExternalProject)
ExternalProject_Add(firmware
  SOURCE_DIR ${PROJECT_SOURCE_DIR}/sw
  BINARY_DIR ${PROJECT_BINARY_DIR}/sw-build
  CMAKE_ARGS -DCMAKE_TOOLCHAIN_FILE=${PROJECT_SOURCE_DIR}/sw/cmake/arm-none-eabi.cmake
             -DCMAKE_BUILD_TYPE=Release
             -DSLAMVP_FIRMWARE_DIR=${SLAMVP_FIRMWARE_DIR}
  BUILD_ALWAYS ON
  INSTALL_COMMAND "")

add_subdirectory(vp)
add_subdirectory(ip)  # after vp: each IP adds its sources to vp's libraries

enable_testing()
add_subdirectory(tests)
add_subdirectory(traces)

add_subdirectory(bench)
