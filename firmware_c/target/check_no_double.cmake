# check_no_double.cmake - the single-precision build must not do double arithmetic in
# software: no soft-float double helper (__aeabi_dadd ..., __aeabi_f2d, __adddf3 ...) is
# defined in or referenced by the given files (an image and the core library).
#   cmake -DNM=arm-none-eabi-nm "-DFILES=a.elf;b.a" -P check_no_double.cmake
set(found "")
foreach(f ${FILES})
  execute_process(COMMAND ${NM} ${f} OUTPUT_VARIABLE syms RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${NM} failed on ${f}")
  endif()
  string(REGEX MATCHALL "__aeabi_(d[a-z0-9]+|f2d|i2d|ui2d|l2d|ul2d)[\n]|__[a-z]*df[a-z]*[0-9][\n]" hits "${syms}")
  if(hits)
    string(REPLACE "\n" " " hits "${hits}")
    list(APPEND found "${f}: ${hits}")
  endif()
endforeach()
if(found)
  message(FATAL_ERROR "soft-float double helpers in the single-precision build:\n${found}")
endif()
message(STATUS "no soft-float double helpers in: ${FILES}")
