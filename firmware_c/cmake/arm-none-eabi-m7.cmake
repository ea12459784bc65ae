# Cortex-M7 with the double-precision FPU (FPv5-D16): the STM32H743, and QEMU's
# mps2-an500, whose cortex-m7 model has it too (MVFR0 double-precision field = 2).
set(RAC_ARM_CPU cortex-m7)
set(RAC_ARM_CPU_FLAGS "-mcpu=cortex-m7 -mfpu=fpv5-d16 -mfloat-abi=hard")
include(${CMAKE_CURRENT_LIST_DIR}/arm-none-eabi.cmake)
