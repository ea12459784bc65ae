# Host tests of the STM32H743 board code against a register model (regmodel.c), and of the
# flight image's application (fw_app.c) with fake I/O. Part of the host build: added by the
# last line of firmware_c/tests/CMakeLists.txt, so `make test-c` and the quality lanes
# (clang, ASan+UBSan, 32 bit) run them, and lint sees the board sources through them.
set(H7 ${CMAKE_SOURCE_DIR}/port/stm32h743)

add_library(h7_regmodel STATIC regmodel.c)
target_include_directories(h7_regmodel PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${H7}
                           ${CMAKE_SOURCE_DIR}/tests)
target_compile_definitions(h7_regmodel PUBLIC H7_REG_MODEL)
target_compile_options(h7_regmodel PRIVATE ${RAC_WARNINGS})

function(h7_test name)
  add_executable(${name} ${name}.c ${ARGN})
  target_compile_options(${name} PRIVATE ${RAC_WARNINGS})
  target_link_libraries(${name} PRIVATE h7_regmodel)
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES TIMEOUT 60)
endfunction()

h7_test(test_h7_clock ${H7}/h7_clock.c)
h7_test(test_h7_fdcan ${H7}/h7_fdcan.c)
target_link_libraries(test_h7_fdcan PRIVATE rac_link)
h7_test(test_h7_tim ${H7}/h7_tim.c)
h7_test(test_h7_uart ${H7}/h7_uart.c)
if(RAC_HAVE_CORE)
  h7_test(test_fw_app ${H7}/fw_app.c ${H7}/fw_mav.c)
  target_link_libraries(test_fw_app PRIVATE rac_core rac_link rac_mavlink)
endif()
