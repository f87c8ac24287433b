# The JSON files of `lanevm run`, also fuzzed (fuzz/).
add_library(lanevm_run_data JsonData.cpp)
target_include_directories(lanevm_run_data PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lanevm_run_data PUBLIC lanevm_runtime PRIVATE nlohmann_json::nlohmann_json)

# The command line, on the public API alone.
add_executable(lanevm lanevm.cpp)
target_link_libraries(lanevm PRIVATE lanevm_conform lanevm_run_data lanevm_runtime CLI11::CLI11)
