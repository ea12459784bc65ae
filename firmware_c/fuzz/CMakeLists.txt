# libFuzzer harnesses (RAC_FUZZ=ON, clang; `make test-fuzz` builds and runs them; each, what
# it covers and its executions: docs/quality.md "Fuzzing").
# Each harness is one file fuzz_<name>.c with its seed corpus in corpus/<name>/ (written by
# gen_corpus.py from the real encoders). The libraries they link are the production ones,
# instrumented by the top-level RAC_FUZZ flags; the harnesses get the project's warnings.
function(rac_fuzzer name)
  add_executable(fuzz_${name} fuzz_${name}.c)
  target_compile_options(fuzz_${name} PRIVATE ${RAC_WARNINGS})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_${name} PRIVATE ${ARGN})
  list(APPEND RAC_FUZZERS fuzz_${name})
  set(RAC_FUZZERS ${RAC_FUZZERS} PARENT_SCOPE)
endfunction()

set(RAC_FUZZERS)
rac_fuzzer(frame_guard rac_link)
if(RAC_HAVE_CORE)
  # the table with the real core's rac_params_check (the cross-field rules)
  rac_fuzzer(param_table rac_link rac_core)
  # the real core behind the control step and the Linux port's application
  rac_fuzzer(control_step rac_link rac_core)
  rac_fuzzer(mav_udp rac_port_linux rac_core)
endif()
# the flight image's byte-stream parser (fw_mav.h sets its own mavlink configuration)
set(H7 ${CMAKE_SOURCE_DIR}/port/stm32h743)
rac_fuzzer(fw_mav rac_link rac_mavlink)
target_sources(fuzz_fw_mav PRIVATE ${H7}/fw_mav.c)
target_include_directories(fuzz_fw_mav PRIVATE ${H7})
add_custom_target(fuzzers DEPENDS ${RAC_FUZZERS})
