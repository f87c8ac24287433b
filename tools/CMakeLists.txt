# The JSON files of `lanevm run`, also fuzzed (fuzz/).
add_library(lanevm_run_data JsonData.cpp)
target_include_directories(lanevm_run_data PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lanevm_run_data PUBLIC lanevm_runtime lanevm_vm PRIVATE nlohmann_json::nlohmann_json)

add_executable(lanevm lanevm.cpp)
target_link_libraries(lanevm PRIVATE lanevm_compiler lanevm_conform lanevm_run_data lanevm_runtime lanevm_vm CLI11::CLI11)
