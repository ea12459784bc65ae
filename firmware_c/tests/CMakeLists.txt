# Unit tests (plain C, nonzero exit on failure) and port tests over loopback UDP.

# A fake core (tests/fakes) lets the whole port, main.c included, be tested without the
# real algorithm; ase_rac_fake is that build of main.c. Never installed or shipped.
add_library(rac_fake_core STATIC fakes/fake_rac_core.c ${CMAKE_SOURCE_DIR}/src/core/rac_access.c)
target_include_directories(rac_fake_core PUBLIC fakes ${CMAKE_SOURCE_DIR}/include)
target_compile_options(rac_fake_core PRIVATE ${RAC_WARNINGS})
target_link_libraries(rac_fake_core PUBLIC m)

add_executable(ase_rac_fake ${CMAKE_SOURCE_DIR}/port/linux/main.c)
target_compile_options(ase_rac_fake PRIVATE ${RAC_WARNINGS})
target_link_libraries(ase_rac_fake PRIVATE rac_port_linux rac_fake_core)

function(rac_test name)
  add_executable(${name} ${name}.c)
  target_compile_options(${name} PRIVATE ${RAC_WARNINGS})
  target_link_libraries(${name} PRIVATE ${ARGN})
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES TIMEOUT 60 SKIP_RETURN_CODE 77)
endfunction()

rac_test(test_crc8 rac_link)
rac_test(test_frame_guard rac_link)
rac_test(test_cmd_encode rac_link)
# the ports' control step against a scripted core of its own (defined in the test)
rac_test(test_control_step rac_link)
# the ports' status and heartbeat fill (src/link/status_fill.c), on the fake core
rac_test(test_status_fill rac_link rac_fake_core)
# the table against the real core's rac_params_check where there is one (else the fake's)
if(RAC_HAVE_CORE)
  rac_test(test_param_table rac_link rac_core)
  target_compile_definitions(test_param_table PRIVATE TEST_REAL_CORE=1)
else()
  rac_test(test_param_table rac_link rac_fake_core)
endif()
rac_test(test_args rac_port_linux rac_fake_core)
rac_test(test_hist rac_port_linux)
find_package(Threads REQUIRED)
rac_test(test_rt_loop rac_port_linux Threads::Threads)
rac_test(test_mav_udp rac_port_linux)
rac_test(test_app rac_port_linux rac_fake_core) # the glue: status fields, parameter when-rules
rac_test(test_can_socket rac_port_linux) # exits 77 (skipped) where the kernel has no CAN

# End to end: ase_rac_fake as a child process, this test as plant and ground station.
add_executable(test_ase_rac_e2e test_ase_rac_e2e.c)
target_compile_options(test_ase_rac_e2e PRIVATE ${RAC_WARNINGS})
target_link_libraries(test_ase_rac_e2e PRIVATE rac_port_linux)
add_test(NAME test_ase_rac_e2e COMMAND test_ase_rac_e2e $<TARGET_FILE:ase_rac_fake>)
set_tests_properties(test_ase_rac_e2e PROPERTIES TIMEOUT 120)

if(RAC_HAVE_CORE)
  # The real binary with the real core: exit codes, then the wire contract over MAVLink
  # (the first case of the design table; control performance is not judged here).
  add_test(NAME ase_rac_help COMMAND ase_rac --help)
  add_test(NAME ase_rac_bad_args
           COMMAND sh -c "\"$1\" --link bogus 2>/dev/null; test $? -eq 2" sh $<TARGET_FILE:ase_rac>)
  add_test(NAME ase_rac_unknown_case
           COMMAND sh -c "\"$1\" --case no_such_case --link mavlink --mode lockstep \
--mav-unsigned --mav-bind 127.0.0.1:0 --gcs-peer 127.0.0.1:9 --plant-peer 127.0.0.1:9 \
2>&1 | grep -q 'unknown case'" sh $<TARGET_FILE:ase_rac>)
  # signing: neither --mav-key nor --mav-unsigned, a key file others can read, a key file
  # that is not 64 hex digits: exit 2 with the reason (docs/linux_port.md)
  set(RAC_ARGS0 "--case lco_case1 --link mavlink --mode lockstep --mav-bind 127.0.0.1:0 \
--gcs-peer 127.0.0.1:9 --plant-peer 127.0.0.1:9")
  add_test(NAME ase_rac_needs_a_key
           COMMAND sh -c "out=$(\"$1\" ${RAC_ARGS0} 2>&1); test $? -eq 2 && \
echo \"$out\" | grep -q -- '--mav-key FILE is required'" sh $<TARGET_FILE:ase_rac>)
  add_test(NAME ase_rac_key_file_refused
           COMMAND sh -c "k=ase_rac_key_test.hex; rm -f $k; printf '%064d\\n' 0 > $k; \
chmod 644 $k; out=$(\"$1\" ${RAC_ARGS0} --mav-key $k 2>&1); rc=$?; \
test $rc -eq 2 && echo \"$out\" | grep -q 'chmod 600' || exit 1; \
printf '%063d\\n' 0 > $k; chmod 600 $k; out=$(\"$1\" ${RAC_ARGS0} --mav-key $k 2>&1); rc=$?; \
rm -f $k; test $rc -eq 2 && echo \"$out\" | grep -q '64 hex digits'" sh $<TARGET_FILE:ase_rac>)
  add_executable(test_ase_rac_contract test_ase_rac_contract.c)
  target_compile_options(test_ase_rac_contract PRIVATE ${RAC_WARNINGS})
  target_link_libraries(test_ase_rac_contract PRIVATE rac_port_linux rac_core)
  add_test(NAME test_ase_rac_contract COMMAND test_ase_rac_contract $<TARGET_FILE:ase_rac>)
  set_tests_properties(test_ase_rac_contract PROPERTIES TIMEOUT 120)
endif()

# CAN lane end to end on vcan0; skipped (77) where the kernel has no CAN: run it in the VM
# with tests/can_vm.sh.
add_executable(test_can_lane_e2e test_can_lane_e2e.c)
target_compile_options(test_can_lane_e2e PRIVATE ${RAC_WARNINGS})
target_link_libraries(test_can_lane_e2e PRIVATE rac_port_linux)
add_test(NAME test_can_lane_e2e COMMAND test_can_lane_e2e $<TARGET_FILE:ase_rac_fake>)
set_tests_properties(test_can_lane_e2e PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)

if(RAC_HAVE_CORE)
  # Unit tests of the algorithm core, one test_core_<module>.c per core module, through its
  # public and module headers (src/core/*.h); picked up by name like src/core/*.c. With
  # the contract test above they are what `make test-c-cov` measures.
  file(GLOB RAC_CORE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_core_*.c)
  foreach(src ${RAC_CORE_TESTS})
    get_filename_component(t ${src} NAME_WE)
    rac_test(${t} rac_core)
    target_include_directories(${t} PRIVATE ${CMAKE_SOURCE_DIR}/src/core)
  endforeach()
endif()

# STM32H743 board code against a register model, the flight image's application (docs/firmware.md)
add_subdirectory(${CMAKE_SOURCE_DIR}/port/stm32h743/test ${CMAKE_CURRENT_BINARY_DIR}/stm32h743)
