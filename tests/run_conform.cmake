# Runs `lanevm conform` on the dEQP cases: LANEVM_DEQP_DIR if set, else
# ../shared/deqp-gles2 beside the project. When neither exists, as on a
# fresh clone, it prints a SKIP line, which CTest reports as a skipped test.
if(DEFINED ENV{LANEVM_DEQP_DIR})
  set(dir "$ENV{LANEVM_DEQP_DIR}")
else()
  set(dir "${SOURCE_DIR}/../shared/deqp-gles2")
endif()
if(NOT IS_DIRECTORY "${dir}")
  message("SKIP: no dEQP cases at ${dir} (set LANEVM_DEQP_DIR to run them)")
  return()
endif()
execute_process(COMMAND ${CMD} conform "${dir}" --all-backends
                        --expected-failures ${SOURCE_DIR}/conform/expected-failures.txt
                RESULT_VARIABLE code OUTPUT_VARIABLE out)
string(REGEX MATCHALL "FAIL [^\n]*" failures "${out}")
string(REGEX MATCH "[0-9]+ passed, [0-9]+ failed, [0-9]+ skipped" summary "${out}")
message("${summary}")
if(NOT code EQUAL 0)
  message(FATAL_ERROR "dEQP failures:\n${failures}")
endif()
