# firmware_c/bench - rac_bench, the controller core's step time on the host without Python
# (bench/c/rac_bench.c; run by bench/bench_core.py, `make bench`; bench/README.md).
# Included from firmware_c/CMakeLists.txt when the core is built (RAC_HAVE_CORE) and
# RAC_BENCH is on. Host only: the firmware lanes (firmware_c/target) are another project.
# It links the very rac_core ase_rac links (its build type, its flags, -ffp-contract=off),
# and the shared vectors tests/vectors/rac_*.json as C arrays (tools/vectors_to_c.py, a build
# artefact, as in the firmware lanes). Not a ctest: a measurement, run on demand.
get_filename_component(RAC_REPO ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)

file(GLOB RAC_BENCH_VECTOR_JSON CONFIGURE_DEPENDS ${RAC_REPO}/tests/vectors/rac_*.json)
set(RAC_BENCH_VEC_DIR ${CMAKE_CURRENT_BINARY_DIR}/vectors)
add_custom_command(
  OUTPUT ${RAC_BENCH_VEC_DIR}/rac_vectors.c ${RAC_BENCH_VEC_DIR}/rac_vectors.h
  COMMAND ${Python3_EXECUTABLE} ${RAC_REPO}/tools/vectors_to_c.py --out ${RAC_BENCH_VEC_DIR}
          ${RAC_BENCH_VECTOR_JSON}
  DEPENDS ${RAC_REPO}/tools/vectors_to_c.py ${RAC_BENCH_VECTOR_JSON}
  COMMENT "rac_bench: tests/vectors/*.json -> C arrays"
  VERBATIM)
add_library(rac_bench_vectors STATIC ${RAC_BENCH_VEC_DIR}/rac_vectors.c)
target_include_directories(rac_bench_vectors PUBLIC ${RAC_BENCH_VEC_DIR})
target_link_libraries(rac_bench_vectors PUBLIC rac_core)
# generated: built as is, its warnings not fatal
target_compile_options(rac_bench_vectors PRIVATE ${RAC_WARNINGS} -Wno-error)

add_executable(rac_bench ${RAC_REPO}/bench/c/rac_bench.c)
target_compile_options(rac_bench PRIVATE ${RAC_WARNINGS})
# what the JSON reports of the build it timed
string(TOUPPER "${CMAKE_BUILD_TYPE}" _rac_bench_bt)
string(STRIP "${CMAKE_C_FLAGS} ${CMAKE_C_FLAGS_${_rac_bench_bt}}" _rac_bench_flags)
if(RAC_SANITIZE)
  string(APPEND _rac_bench_flags " -fsanitize=address,undefined")
endif()
if(RAC_COVERAGE)
  string(APPEND _rac_bench_flags " --coverage")
endif()
target_compile_definitions(rac_bench PRIVATE _POSIX_C_SOURCE=200809L # clock_gettime
    "RAC_BENCH_COMPILER=\"${CMAKE_C_COMPILER_ID} ${CMAKE_C_COMPILER_VERSION}\""
    "RAC_BENCH_BUILD_TYPE=\"${CMAKE_BUILD_TYPE}\""
    "RAC_BENCH_FLAGS=\"${_rac_bench_flags} (rac_core: -ffp-contract=off)\"")
target_link_libraries(rac_bench PRIVATE rac_bench_vectors rac_core m)
