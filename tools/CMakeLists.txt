add_executable(lanevm lanevm.cpp JsonData.cpp)
target_include_directories(lanevm PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(lanevm PRIVATE lanevm_compiler lanevm_conform lanevm_runtime lanevm_vm CLI11::CLI11 nlohmann_json::nlohmann_json)
