# arm-none-eabi.cmake - GNU Arm Embedded toolchain (Debian: gcc-arm-none-eabi,
# libnewlib-arm-none-eabi) for bare-metal Cortex-M. Included by the per-core files
# (arm-none-eabi-m7.cmake, arm-none-eabi-m4f.cmake), which set RAC_ARM_CPU_FLAGS first.
#   cmake -S firmware_c/target -B build/X -DCMAKE_TOOLCHAIN_FILE=firmware_c/cmake/arm-none-eabi-m7.cmake
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)

find_program(RAC_ARM_GCC arm-none-eabi-gcc REQUIRED)
set(CMAKE_C_COMPILER ${RAC_ARM_GCC})
set(CMAKE_ASM_COMPILER ${RAC_ARM_GCC})
get_filename_component(_rac_arm_bin ${RAC_ARM_GCC} DIRECTORY)
find_program(CMAKE_OBJCOPY arm-none-eabi-objcopy HINTS ${_rac_arm_bin} REQUIRED)
find_program(CMAKE_SIZE arm-none-eabi-size HINTS ${_rac_arm_bin} REQUIRED)
find_program(CMAKE_NM arm-none-eabi-nm HINTS ${_rac_arm_bin} REQUIRED)

# No host executables can be linked without a linker script: test-compile a library.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

# The CPU flags go everywhere (compile and link), so the linker picks the matching newlib
# and libgcc multilib (thumb/v7e-m+dp/hard, thumb/v7e-m+fp/hard).
set(CMAKE_C_FLAGS_INIT "${RAC_ARM_CPU_FLAGS} -mthumb -ffunction-sections -fdata-sections")
set(CMAKE_EXE_LINKER_FLAGS_INIT "${RAC_ARM_CPU_FLAGS} -mthumb -nostartfiles --specs=nano.specs -Wl,--gc-sections")

# Only the cross tools' own headers and libraries.
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
