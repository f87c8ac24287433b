# The numbers of the JSON data files, for both runners.
add_library(lanevm_json_values STATIC JsonValues.cpp)
target_include_directories(lanevm_json_values PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lanevm_json_values PUBLIC nlohmann_json::nlohmann_json)

# Programs compiled ahead of time, run on the VM library alone: what a
# device that never links the compiler ships (make test-arm64 runs it under
# emulation).
add_executable(lanevm-run-lvm RunLvm.cpp)
target_include_directories(lanevm-run-lvm PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(lanevm-run-lvm PRIVATE lanevm_vm lanevm_json_values)
if(LANEVM_VM_ONLY)
  return()
endif()

# The JSON files of `lanevm run`, also fuzzed (fuzz/).
add_library(lanevm_run_data JsonData.cpp)
target_include_directories(lanevm_run_data PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lanevm_run_data PUBLIC lanevm_runtime PRIVATE lanevm_json_values)

# The command line, on the public API alone.
add_executable(lanevm lanevm.cpp CommandSupport.cpp Inspect.cpp)
target_link_libraries(lanevm PRIVATE lanevm_conform lanevm_run_data lanevm_runtime CLI11::CLI11
                      nlohmann_json::nlohmann_json)
