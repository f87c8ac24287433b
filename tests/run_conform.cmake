# Runs `lanevm conform` on one dEQP library: the folder in the environment
# variable ENV_VAR if set, else DEFAULT_DIR (../shared/deqp-gles2 or -gles3
# beside the project). When it does not exist, as on a fresh clone, it
# prints a SKIP line, which CTest reports as a skipped test. ARGS are the
# backend options (--all-backends, or nothing for the best) and any other
# conform options; EXPECTED the expected failures (conform/expected-failures.txt).
if(DEFINED ENV{${ENV_VAR}})
  set(dir "$ENV{${ENV_VAR}}")
else()
  set(dir "${DEFAULT_DIR}")
endif()
if(NOT IS_DIRECTORY "${dir}")
  message("SKIP: no dEQP cases at ${dir} (set ${ENV_VAR} to run them)")
  return()
endif()
separate_arguments(args UNIX_COMMAND "${ARGS}")
if(NOT DEFINED EXPECTED)
  set(EXPECTED ${SOURCE_DIR}/conform/expected-failures.txt)
endif()
execute_process(COMMAND ${CMD} conform "${dir}" ${args} --expected-failures ${EXPECTED}
                RESULT_VARIABLE code OUTPUT_VARIABLE out)
string(REGEX MATCHALL "FAIL [^\n]*" failures "${out}")
string(REGEX MATCH "[0-9]+ passed, [0-9]+ failed, [0-9]+ skipped" summary "${out}")
message("${summary}")
if(NOT code EQUAL 0)
  message(FATAL_ERROR "dEQP failures:\n${failures}")
endif()
