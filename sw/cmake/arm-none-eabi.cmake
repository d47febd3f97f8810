# Toolchain for the bare-metal firmware: arm-none-eabi-gcc for the Zynq-7020's
# Cortex-A9 with NEON and hard float (the thumb/v7-a+simd/hard multilib).
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)
set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
set(CMAKE_ASM_COMPILER arm-none-eabi-gcc)
set(CMAKE_OBJCOPY arm-none-eabi-objcopy)
# Linking a test executable needs our startup and linker script: build libraries only.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)
set(SLAMVP_CPU_FLAGS "-mcpu=cortex-a9 -mfpu=neon -mfloat-abi=hard -marm")
set(CMAKE_C_FLAGS_INIT "${SLAMVP_CPU_FLAGS} -ffunction-sections -fdata-sections")
set(CMAKE_ASM_FLAGS_INIT "${SLAMVP_CPU_FLAGS}")
# C++ firmware: no exceptions, no RTTI (newlib's libstdc++).
set(CMAKE_CXX_FLAGS_INIT "${SLAMVP_CPU_FLAGS} -ffunction-sections -fdata-sections -fno-exceptions -fno-rtti")
set(CMAKE_EXE_LINKER_FLAGS_INIT "${SLAMVP_CPU_FLAGS} -nostartfiles -specs=nano.specs -Wl,--gc-sections")
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
