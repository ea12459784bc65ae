# firmware_c/target - the RAC controller core (firmware_c/src/core: the same sources, by the
# same glob, as the Linux process) built for the microcontroller. One project, three kinds
# of build (RAC_TARGET), each in its own build directory (mk/firmware.mk):
#   stm32h743  the flight image build/firmware/stm32h743/rac_controller.{elf,bin,hex}
#              (toolchain cmake/arm-none-eabi-m7.cmake), single precision by default (the
#              double image does not fit DESIGN.md's 64 KiB / 32 KiB: docs/firmware.md),
#              size budgets and the no-heap rule checked at link time and after it;
#   mps2       the QEMU test images, semihosted, run by ctest in qemu-system-arm:
#              m7   -M mps2-an500, double: the core's unit tests, the shared vectors bit
#                   for bit against the host, the step budget;
#              m7f  -M mps2-an500, RAC_FLOAT (the flight configuration): the vectors by SNR
#                   against the host's double, the step budget, the flight image's
#                   application and its stack (app_replay.c);
#              m4f  -M mps2-an386, RAC_FLOAT: the vectors by SNR, the step budget, no
#                   soft-float double in the image;
#   host       the replay on the build machine (native compiler), whose results the mps2
#              images are compared with; built by the mps2 builds themselves
#              (ExternalProject), not by hand.
cmake_minimum_required(VERSION 3.20)
project(ase_hil_target LANGUAGES C)

set(RAC_TARGET "mps2" CACHE STRING "stm32h743 | mps2 | host")
set_property(CACHE RAC_TARGET PROPERTY STRINGS stm32h743 mps2 host)
# the flight image flies the single-precision core; the test lanes choose
if(RAC_TARGET STREQUAL "stm32h743")
  set(_rac_float_default ON)
else()
  set(_rac_float_default OFF)
endif()
option(RAC_FLOAT "Build the core in single precision (RAC_USE_FLOAT)" ${_rac_float_default})
# The flight image's stack: what the deepest main-loop path needs (measured on the M7 by
# the m7f lane's fw_app replay, which must stay within RAC_FW_MAIN_STACK_MAX) plus two
# nested exception frames with the FPU context (TIM6 over USART3: 2 x (104 + handler)).
set(RAC_FW_STACK_BYTES 2048 CACHE STRING "flight image stack, bytes")
set(RAC_FW_ISR_STACK_RESERVE 320)
math(EXPR RAC_FW_MAIN_STACK_MAX "${RAC_FW_STACK_BYTES} - ${RAC_FW_ISR_STACK_RESERVE}")

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  # -O2: the budgets (and DESIGN.md's step times) are stated for -O2
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

get_filename_component(FW ${CMAKE_CURRENT_SOURCE_DIR}/.. ABSOLUTE)
get_filename_component(REPO ${FW}/.. ABSOLUTE)
set(GEN ${FW}/generated)

# DESIGN.md section 7, as in firmware_c/CMakeLists.txt, for our code only.
set(RAC_WARNINGS
    -Wall -Wextra -Werror -pedantic -Wconversion -Wdouble-promotion -Wshadow -Wvla
    -Wmissing-prototypes -Wstrict-prototypes)

# --- the core, exactly the host's file set ------------------------------------------------
file(GLOB RAC_CORE_SOURCES CONFIGURE_DEPENDS ${FW}/src/core/*.c)
file(GLOB RAC_DESIGN_SOURCES CONFIGURE_DEPENDS ${GEN}/design/*.c)
add_library(rac_core_t STATIC ${RAC_CORE_SOURCES} ${RAC_DESIGN_SOURCES})
target_include_directories(rac_core_t PUBLIC ${FW}/include ${GEN}/design)
# -ffp-contract=off: no fused multiply-add (the M7's FPv5 has VFMA), so the target's results
# are the host's bit for bit. -fno-math-errno: sqrt inline without the errno path (the core
# never takes the root of a negative number); no result changes.
target_compile_options(rac_core_t PRIVATE ${RAC_WARNINGS} -ffp-contract=off
                       $<$<NOT:$<STREQUAL:${RAC_TARGET},host>>:-fno-math-errno>)
if(RAC_FLOAT)
  target_compile_definitions(rac_core_t PUBLIC RAC_USE_FLOAT)
endif()
# generated: built as is; in float every double literal of the table warns
set_source_files_properties(${RAC_DESIGN_SOURCES} PROPERTIES
                            COMPILE_OPTIONS "-Wno-error;-Wno-float-conversion")
target_link_libraries(rac_core_t PUBLIC m)

find_package(Python3 REQUIRED COMPONENTS Interpreter)

# --- the shared vectors as C arrays (build artefact, tools/vectors_to_c.py) -----------------
file(GLOB RAC_VECTOR_JSON CONFIGURE_DEPENDS ${REPO}/tests/vectors/rac_*.json)
set(RAC_VEC_DIR ${CMAKE_BINARY_DIR}/vectors)
add_custom_command(
  OUTPUT ${RAC_VEC_DIR}/rac_vectors.c ${RAC_VEC_DIR}/rac_vectors.h
  COMMAND ${Python3_EXECUTABLE} ${REPO}/tools/vectors_to_c.py --out ${RAC_VEC_DIR} ${RAC_VECTOR_JSON}
  DEPENDS ${REPO}/tools/vectors_to_c.py ${RAC_VECTOR_JSON}
  COMMENT "tests/vectors/*.json -> C arrays"
  VERBATIM)
add_library(rac_vectors STATIC ${RAC_VEC_DIR}/rac_vectors.c)
target_include_directories(rac_vectors PUBLIC ${RAC_VEC_DIR})
target_link_libraries(rac_vectors PUBLIC rac_core_t)
target_compile_options(rac_vectors PRIVATE ${RAC_WARNINGS})

# ==== host: the reference run ==============================================================
if(RAC_TARGET STREQUAL "host")
  add_executable(rac_replay_host replay.c)
  target_compile_definitions(rac_replay_host PRIVATE RAC_REPLAY_HOST)
  target_compile_options(rac_replay_host PRIVATE ${RAC_WARNINGS} -ffp-contract=off)
  target_link_libraries(rac_replay_host PRIVATE rac_vectors rac_core_t)
  return()
endif()

# ==== the link layer and the generated codecs (flight image, fw_app replay) ===============
add_library(rac_link_t STATIC EXCLUDE_FROM_ALL
    ${FW}/src/link/crc8.c ${FW}/src/link/frame_guard.c ${FW}/src/link/cmd_encode.c
    ${FW}/src/link/control_step.c ${FW}/src/link/status_fill.c ${GEN}/can/ase_hil_can.c)
target_include_directories(rac_link_t PUBLIC ${FW}/src/link)
# status_fill.h: the generated MAVLink struct it fills
target_include_directories(rac_link_t SYSTEM PUBLIC ${GEN}/can ${GEN}/mavlink)
target_compile_options(rac_link_t PRIVATE ${RAC_WARNINGS} -fno-math-errno)
set_source_files_properties(${GEN}/can/ase_hil_can.c PROPERTIES COMPILE_OPTIONS "-Wno-error")
# control_step.c steps the core: its rac_real (RAC_USE_FLOAT) and its symbols
target_link_libraries(rac_link_t PUBLIC rac_core_t m)

set(H7 ${FW}/port/stm32h743)
# the portable part of the flight image: application glue and MAVLink endpoint
add_library(rac_fw_app STATIC EXCLUDE_FROM_ALL ${H7}/fw_app.c ${H7}/fw_mav.c)
target_include_directories(rac_fw_app PUBLIC ${H7})
target_include_directories(rac_fw_app SYSTEM PUBLIC ${GEN}/mavlink)
target_compile_options(rac_fw_app PRIVATE ${RAC_WARNINGS})
target_link_libraries(rac_fw_app PUBLIC rac_link_t rac_core_t)

# ==== stm32h743: the flight image ==========================================================
if(RAC_TARGET STREQUAL "stm32h743")
  if(NOT RAC_ARM_CPU STREQUAL "cortex-m7")
    message(FATAL_ERROR "the STM32H743 image needs -DCMAKE_TOOLCHAIN_FILE=.../arm-none-eabi-m7.cmake")
  endif()
  set(OUT ${CMAKE_BINARY_DIR}/stm32h743)
  # The ground-station link's MAVLink signing key (port/stm32h743/fw_config.h): from a key
  # file (64 hex digits, mode 0600: the file ase_rac --mav-key and hil --mav-key read), or a
  # fresh random one kept in the build tree, in a folder only its owner can open. Both land
  # in the generated fw_mav_key.h, with the configure time as the image's first signing
  # timestamp. The image, its .bin and .hex hold the key: keep them as private as the key.
  set(RAC_FW_MAV_KEY_FILE "" CACHE FILEPATH
      "MAVLink signing key file of the flight image (empty: a random key in the build tree)")
  set(KEYDIR ${OUT}/key)
  execute_process(COMMAND sh -c "umask 077 && mkdir -p \"$0\" && chmod 700 \"$0\"" ${KEYDIR}
                  RESULT_VARIABLE _rc)
  if(NOT _rc EQUAL 0)
    message(FATAL_ERROR "cannot make ${KEYDIR}")
  endif()
  if(RAC_FW_MAV_KEY_FILE)
    set(_keyfile ${RAC_FW_MAV_KEY_FILE})
    execute_process(COMMAND stat -c %a ${_keyfile} OUTPUT_VARIABLE _mode
                    OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE _rc)
    if(NOT _rc EQUAL 0 OR NOT _mode MATCHES "^[4-7]00$")
      message(FATAL_ERROR "RAC_FW_MAV_KEY_FILE ${_keyfile}: missing, or readable by others "
                          "(mode ${_mode}; chmod 600 it)")
    endif()
  else()
    set(_keyfile ${KEYDIR}/fw_mav_key.hex)
    if(NOT EXISTS ${_keyfile})
      execute_process(
          COMMAND sh -c "umask 077 && od -An -tx1 -N32 /dev/urandom | tr -d ' \\n' > \"$0\" && echo >> \"$0\"" ${_keyfile}
          RESULT_VARIABLE _rc)
      if(NOT _rc EQUAL 0)
        message(FATAL_ERROR "cannot write a random key to ${_keyfile}")
      endif()
    endif()
  endif()
  file(READ ${_keyfile} _hex)
  string(STRIP "${_hex}" _hex)
  if(NOT _hex MATCHES "^[0-9a-fA-F]+$")
    message(FATAL_ERROR "${_keyfile}: not 64 hex digits")
  endif()
  string(LENGTH "${_hex}" _len)
  if(NOT _len EQUAL 64)
    message(FATAL_ERROR "${_keyfile}: not 64 hex digits")
  endif()
  string(REGEX REPLACE "([0-9a-fA-F][0-9a-fA-F])" "0x\\1, " _bytes "${_hex}")
  string(REGEX REPLACE ", $" "" _bytes "${_bytes}")
  string(TIMESTAMP _now "%s" UTC)
  math(EXPR _t0 "(${_now} - 1420070400) * 100000")
  file(WRITE ${KEYDIR}/fw_mav_key.h.new
       "/* generated by firmware_c/target/CMakeLists.txt from ${_keyfile}: do not commit */\n"
       "#define FW_MAV_KEY {${_bytes}}\n#define FW_MAV_SIGN_TIME0 ${_t0}ull\n")
  file(COPY_FILE ${KEYDIR}/fw_mav_key.h.new ${KEYDIR}/fw_mav_key.h ONLY_IF_DIFFERENT)
  file(REMOVE ${KEYDIR}/fw_mav_key.h.new)
  target_compile_definitions(rac_fw_app PRIVATE FW_MAV_KEY_GENERATED)
  target_include_directories(rac_fw_app PRIVATE ${KEYDIR})
  message(STATUS "flight image MAVLink signing key: ${_keyfile}")
  add_executable(rac_controller
      ${H7}/startup_stm32h743.c ${H7}/main.c ${H7}/board.c
      ${H7}/h7_clock.c ${H7}/h7_fdcan.c ${H7}/h7_tim.c ${H7}/h7_uart.c)
  set_target_properties(rac_controller PROPERTIES SUFFIX ".elf" RUNTIME_OUTPUT_DIRECTORY ${OUT})
  target_compile_options(rac_controller PRIVATE ${RAC_WARNINGS})
  target_link_libraries(rac_controller PRIVATE rac_fw_app)
  target_link_options(rac_controller PRIVATE
      -T${H7}/stm32h743.ld -Wl,--defsym=FW_STACK_SIZE=${RAC_FW_STACK_BYTES}
      -Wl,--print-memory-usage -Wl,-Map=${OUT}/rac_controller.map)
  set_target_properties(rac_controller PROPERTIES LINK_DEPENDS ${H7}/stm32h743.ld)
  add_custom_command(TARGET rac_controller POST_BUILD
      COMMAND ${CMAKE_OBJCOPY} -O binary $<TARGET_FILE:rac_controller> ${OUT}/rac_controller.bin
      COMMAND ${CMAKE_OBJCOPY} -O ihex $<TARGET_FILE:rac_controller> ${OUT}/rac_controller.hex
      # they hold the signing key
      COMMAND chmod go-rwx $<TARGET_FILE:rac_controller> ${OUT}/rac_controller.bin
              ${OUT}/rac_controller.hex
      COMMAND ${CMAKE_COMMAND} -DELF=$<TARGET_FILE:rac_controller> -DSIZE=${CMAKE_SIZE}
              -DNM=${CMAKE_NM} -DFLASH_BUDGET=65536 -DRAM_BUDGET=32768
              -DSTACK=${RAC_FW_STACK_BYTES} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_image.cmake
      COMMENT "rac_controller: .bin, .hex, budgets and the no-heap check"
      VERBATIM)
  return()
endif()

# ==== mps2: the QEMU test images ===========================================================
if(NOT RAC_ARM_CPU)
  message(FATAL_ERROR "use -DCMAKE_TOOLCHAIN_FILE=firmware_c/cmake/arm-none-eabi-m7.cmake (or -m4f)")
endif()
if(RAC_ARM_CPU STREQUAL "cortex-m7")
  set(RAC_QEMU_MACHINE mps2-an500)
  if(RAC_FLOAT)
    set(TAG m7f)
  else()
    set(TAG m7)
  endif()
else()
  set(RAC_QEMU_MACHINE mps2-an386)
  set(TAG m4f)
  if(NOT RAC_FLOAT)
    message(FATAL_ERROR "the M4F lane is the single-precision one: -DRAC_FLOAT=ON")
  endif()
endif()
find_program(RAC_QEMU qemu-system-arm REQUIRED)

add_library(rac_mps2 STATIC mps2/startup_mps2.c mps2/semihost.c mps2/insn_count.c)
target_include_directories(rac_mps2 PUBLIC mps2)
target_compile_options(rac_mps2 PRIVATE ${RAC_WARNINGS})
target_link_options(rac_mps2 INTERFACE -T${CMAKE_CURRENT_SOURCE_DIR}/mps2/mps2.ld)

# qemu-system-arm as the test command: semihosting carries stdout/stderr and the exit code
# (SYS_EXIT_EXTENDED); -icount shift=0: one virtual nanosecond per instruction.
function(rac_qemu_test name elf)
  set(semi "enable=on,target=native,arg=${name}")
  foreach(a ${ARGN})
    string(APPEND semi ",arg=${a}")
  endforeach()
  add_test(NAME ${TAG}_${name}
           COMMAND ${RAC_QEMU} -M ${RAC_QEMU_MACHINE} -nographic -monitor none
                   -semihosting-config ${semi} -icount shift=0 -kernel $<TARGET_FILE:${elf}>)
  set_tests_properties(${TAG}_${name} PROPERTIES TIMEOUT 120)
endfunction()

function(rac_target_exe name)
  add_executable(${name} ${ARGN})
  set_target_properties(${name} PROPERTIES SUFFIX ".elf")
  target_compile_options(${name} PRIVATE ${RAC_WARNINGS})
  target_link_libraries(${name} PRIVATE rac_mps2)
endfunction()

include(CTest)

# --- the core's unit tests, unchanged, on the M7 (they are written for double) -------------
if(NOT RAC_FLOAT)
  file(GLOB RAC_CORE_TESTS CONFIGURE_DEPENDS ${FW}/tests/test_core_*.c)
  foreach(src ${RAC_CORE_TESTS})
    get_filename_component(t ${src} NAME_WE)
    rac_target_exe(${t} ${src})
    target_include_directories(${t} PRIVATE ${FW}/src/core ${FW}/tests)
    target_link_libraries(${t} PRIVATE rac_core_t)
    target_link_options(${t} PRIVATE -u _printf_float) # the tests print a few %f
    rac_qemu_test(${t} ${t})
  endforeach()
endif()

# --- the host's results, from the host build of replay.c (ExternalProject) ----------------
include(ExternalProject)
ExternalProject_Add(host_replay
  SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}
  BINARY_DIR ${CMAKE_BINARY_DIR}/host_replay
  CMAKE_ARGS -DRAC_TARGET=host -DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE}
  BUILD_ALWAYS ON
  INSTALL_COMMAND ""
  BUILD_BYPRODUCTS ${CMAKE_BINARY_DIR}/host_replay/rac_replay_host)
set(RAC_HOST_TRACE ${CMAKE_BINARY_DIR}/rac_host_trace.c)
add_custom_command(
  OUTPUT ${RAC_HOST_TRACE}
  COMMAND ${CMAKE_BINARY_DIR}/host_replay/rac_replay_host ${RAC_HOST_TRACE}
  DEPENDS host_replay ${CMAKE_BINARY_DIR}/host_replay/rac_replay_host
  COMMENT "host replay (the reference for the target)"
  VERBATIM)

rac_target_exe(rac_replay replay.c ${RAC_HOST_TRACE})
target_include_directories(rac_replay PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
set(RAC_CPU_NAME "${RAC_ARM_CPU} (${RAC_QEMU_MACHINE})")
target_compile_definitions(rac_replay PRIVATE RP_STEP_STACK_MAX=${RAC_FW_MAIN_STACK_MAX}u
                           "RP_CPU_NAME=\"${RAC_CPU_NAME}\"")
target_link_libraries(rac_replay PRIVATE rac_vectors rac_core_t)
set_source_files_properties(${RAC_HOST_TRACE} PROPERTIES COMPILE_OPTIONS "-Wno-error")

rac_qemu_test(replay_vectors rac_replay check)
rac_qemu_test(step_budget rac_replay budget)

if(TAG STREQUAL "m4f")
  # single precision must not fall back on soft-float double (no __aeabi_d* helpers); on
  # the M7 the FPU does double in hardware, so the question does not arise there
  add_test(NAME ${TAG}_no_soft_double
           COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM}
                   "-DFILES=$<TARGET_FILE:rac_replay>;$<TARGET_FILE:rac_core_t>"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_no_double.cmake)
elseif(TAG STREQUAL "m7f")
  # the flight image's application in its flight configuration: its stack, its wire output
  rac_target_exe(rac_app_replay app_replay.c ${RAC_HOST_TRACE})
  target_include_directories(rac_app_replay PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${H7}/test)
  target_compile_definitions(rac_app_replay PRIVATE
      RP_MAIN_STACK_MAX=${RAC_FW_MAIN_STACK_MAX}u RP_STACK_BYTES=${RAC_FW_STACK_BYTES}u)
  target_link_libraries(rac_app_replay PRIVATE rac_fw_app rac_vectors rac_core_t)
  target_link_options(rac_app_replay PRIVATE -u _printf_float)
  rac_qemu_test(fw_app_replay rac_app_replay)
endif()
