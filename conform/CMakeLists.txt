# dEQP shader-library conformance: the .test format, and a runner that
# drives the public API as an embedder would.
add_library(lanevm_conform DeqpParser.cpp DeqpRunner.cpp)
target_include_directories(lanevm_conform PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lanevm_conform PUBLIC lanevm_runtime PRIVATE nlohmann_json::nlohmann_json)
