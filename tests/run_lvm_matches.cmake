# lanevm-run-lvm on LVM and `lanevm run` on SOURCE, both with DATA on the
# scalar reference, must print the same bytes.
execute_process(COMMAND ${RUN_LVM} ${LVM} ${DATA} scalar RESULT_VARIABLE vmCode OUTPUT_VARIABLE vm ERROR_VARIABLE vmErr)
execute_process(COMMAND ${CLI} run ${SOURCE} --input ${DATA} --backend scalar RESULT_VARIABLE apiCode OUTPUT_VARIABLE api)
if(NOT vmCode EQUAL 0 OR NOT apiCode EQUAL 0)
  message(FATAL_ERROR "exit codes ${vmCode} and ${apiCode}: ${vmErr}")
endif()
if(NOT vm STREQUAL api)
  message(FATAL_ERROR "lanevm-run-lvm printed\n${vm}\nlanevm run printed\n${api}")
endif()
message("${vm}")
