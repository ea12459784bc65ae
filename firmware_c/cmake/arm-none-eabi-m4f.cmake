# Cortex-M4F: single-precision FPU only (FPv4-SP-D16); QEMU's mps2-an386. Built with
# RAC_USE_FLOAT, so no double arithmetic (no __aeabi_d* soft-float helpers) is needed.
set(RAC_ARM_CPU cortex-m4)
set(RAC_ARM_CPU_FLAGS "-mcpu=cortex-m4 -mfpu=fpv4-sp-d16 -mfloat-abi=hard")
include(${CMAKE_CURRENT_LIST_DIR}/arm-none-eabi.cmake)
