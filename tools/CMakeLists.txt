# The numbers of `lanevm run`'s JSON data files.
add_library(lanevm_json_values STATIC JsonValues.cpp)
target_include_directories(lanevm_json_values PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lanevm_json_values PUBLIC nlohmann_json::nlohmann_json)

# `lanevm run`'s files through the public API (tools/JsonData.h): the data
# in, the outputs out; also fuzzed (fuzz/). It calls lanevm.h alone, so
# either library serves: the executable links the one it wants.
add_library(lanevm_run_data STATIC JsonData.cpp)
target_include_directories(lanevm_run_data PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/runtime/include)
target_link_libraries(lanevm_run_data PRIVATE lanevm_json_values)

# Programs compiled ahead of time, run through the core library: what a
# device that never links the compiler ships (make test-arm64 runs it under
# emulation).
add_executable(lanevm-run-lvm RunLvm.cpp)
target_link_libraries(lanevm-run-lvm PRIVATE lanevm_run_data lanevm_core_library)
if(LANEVM_CORE_ONLY)
  return()
endif()

# The command line, on the public API alone.
add_executable(lanevm lanevm.cpp CommandSupport.cpp Inspect.cpp)
target_link_libraries(lanevm PRIVATE lanevm_conform lanevm_run_data lanevm_runtime CLI11::CLI11
                      nlohmann_json::nlohmann_json)
