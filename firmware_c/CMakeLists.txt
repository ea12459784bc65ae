# firmware_c - the RAC controller: portable core + link layer, Linux port (ase_rac), tests.
#   cmake -S firmware_c -B build/firmware_c && cmake --build build/firmware_c
#   ctest --test-dir build/firmware_c
# Options: -DRAC_SANITIZE=ON (ASan+UBSan), -DRAC_WERROR=OFF (warnings not fatal),
#          -DRAC_COVERAGE=ON (gcc --coverage, for `make test-c-cov`),
#          -DRAC_BENCH=OFF (no rac_bench, the core's step-time benchmark: bench/README.md),
#          -DRAC_FUZZ=ON (clang only: libFuzzer harnesses of fuzz/, every library instrumented
#          for coverage with ASan+UBSan; `make test-fuzz`, docs/quality.md "Fuzzing").
# The quality lanes (clang, ASan+UBSan, 32 bit, coverage, lint) are in the Makefile and
# docs/quality.md.
cmake_minimum_required(VERSION 3.20)
project(ase_hil_firmware LANGUAGES C)

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  # -O2: the step-time budget is stated for -O2
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(RAC_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(RAC_WERROR "Treat warnings in our own code as errors" ON)
option(RAC_COVERAGE "Instrument for gcov line coverage (use with CMAKE_BUILD_TYPE=Debug)" OFF)
# compile_commands.json for clang-tidy and cppcheck (`make lint-c`)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# The project's warning set (DESIGN.md section 7), for our code only.
set(RAC_WARNINGS
    -Wall -Wextra -pedantic -Wconversion -Wdouble-promotion -Wshadow -Wvla
    -Wmissing-prototypes -Wstrict-prototypes)
if(RAC_WERROR)
  list(APPEND RAC_WARNINGS -Werror)
endif()

if(RAC_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# libFuzzer (fuzz/): the libraries get coverage instrumentation (fuzzer-no-link) and the
# sanitizers; only the harnesses link the fuzzer's main. Not with gcc, not in the default build.
option(RAC_FUZZ "Build the libFuzzer harnesses of fuzz/ (clang)" OFF)
if(RAC_FUZZ)
  if(NOT CMAKE_C_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "RAC_FUZZ needs clang (-DCMAKE_C_COMPILER=clang)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

if(RAC_COVERAGE)
  add_compile_options(--coverage)
  add_link_options(--coverage)
endif()

set(GEN ${CMAKE_CURRENT_SOURCE_DIR}/generated)

# --- generated code: built as is, never edited; its warnings are not fatal -------------
# mavgen headers: SYSTEM include, so their (many) pedantic warnings stay out of our build.
add_library(rac_mavlink INTERFACE)
target_include_directories(rac_mavlink SYSTEM INTERFACE ${GEN}/mavlink)

# --- link layer: CRC, frame guard, encoders, parameter table, the ports' control step and
# status fill (+ cantools codec). control_step.c and status_fill.c call the core's API:
# whoever links rac_link links a core too (rac_core, or tests/fakes' stand-in).
add_library(rac_link STATIC
    src/link/crc8.c
    src/link/frame_guard.c
    src/link/cmd_encode.c
    src/link/param_table.c
    src/link/control_step.c
    src/link/status_fill.c
    ${GEN}/can/ase_hil_can.c)
target_include_directories(rac_link PUBLIC src/link include)
target_include_directories(rac_link SYSTEM PUBLIC ${GEN}/can)
target_compile_options(rac_link PRIVATE ${RAC_WARNINGS})
set_source_files_properties(${GEN}/can/ase_hil_can.c PROPERTIES COMPILE_OPTIONS "-Wno-error")
# status_fill.h fills the generated ASE_CTRL_STATUS struct
target_link_libraries(rac_link PUBLIC m rac_mavlink)

# --- algorithm core (lead) + generated design table ------------------------------------
file(GLOB RAC_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/core/*.c)
file(GLOB RAC_DESIGN_SOURCES CONFIGURE_DEPENDS ${GEN}/design/*.c)
if(RAC_CORE_SOURCES AND RAC_DESIGN_SOURCES)
  add_library(rac_core STATIC ${RAC_CORE_SOURCES} ${RAC_DESIGN_SOURCES})
  target_include_directories(rac_core PUBLIC include ${GEN}/design)
  # same floating-point results on host and target: no fused multiply-add contraction
  target_compile_options(rac_core PRIVATE ${RAC_WARNINGS} -ffp-contract=off)
  set_source_files_properties(${RAC_DESIGN_SOURCES} PROPERTIES COMPILE_OPTIONS "-Wno-error")
  target_link_libraries(rac_core PUBLIC m)
  set(RAC_HAVE_CORE ON)
else()
  set(RAC_HAVE_CORE OFF)
  message(STATUS "rac_core and ase_rac NOT built: src/core/*.c or generated/design/*.c "
                 "missing (the port is still built and tested against tests/fakes)")
endif()

# --- Python binding (rac/binding.py loads it with ctypes): core + design table + flat shim ---
if(RAC_HAVE_CORE)
  add_library(librac_py SHARED bindings/rac_py.c ${RAC_CORE_SOURCES} ${RAC_DESIGN_SOURCES})
  set_target_properties(librac_py PROPERTIES OUTPUT_NAME rac_py)
  target_include_directories(librac_py PRIVATE include ${GEN}/design)
  # the same floating-point results as rac_core: no fused multiply-add contraction
  target_compile_options(librac_py PRIVATE ${RAC_WARNINGS} -ffp-contract=off)
  target_link_libraries(librac_py PRIVATE m)
endif()

# --- Linux port: sockets, loop, CLI, application glue (main.c is per executable) -------
add_library(rac_port_linux STATIC
    port/linux/hist.c
    port/linux/rt_loop.c
    port/linux/can_socket.c
    port/linux/mav_udp.c
    port/linux/args.c
    port/linux/app.c)
target_include_directories(rac_port_linux PUBLIC port/linux)
target_compile_definitions(rac_port_linux PUBLIC _GNU_SOURCE) # ppoll, clock_nanosleep, net/if.h
target_compile_options(rac_port_linux PRIVATE ${RAC_WARNINGS})
target_link_libraries(rac_port_linux PUBLIC rac_link rac_mavlink)

if(RAC_HAVE_CORE)
  add_executable(ase_rac port/linux/main.c)
  target_compile_options(ase_rac PRIVATE ${RAC_WARNINGS})
  target_link_libraries(ase_rac PRIVATE rac_port_linux rac_core)
endif()

# --- rac_bench: the core's step time without Python (firmware_c/bench, `make bench`) -------
option(RAC_BENCH "Build rac_bench (bench/c/rac_bench.c; needs Python 3 for the vectors)" ON)
if(RAC_BENCH AND RAC_HAVE_CORE)
  find_package(Python3 COMPONENTS Interpreter)
  if(Python3_FOUND)
    add_subdirectory(bench)
  else()
    message(STATUS "rac_bench NOT built: no Python 3 for tools/vectors_to_c.py")
  endif()
endif()

if(RAC_FUZZ)
  add_subdirectory(fuzz)
endif()

# --- tests ------------------------------------------------------------------------------
include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
