find_package(benchmark REQUIRED)

add_executable(lanevm_bench bench_backends.cpp)
target_link_libraries(lanevm_bench PRIVATE lanevm_compiler lanevm_vm benchmark::benchmark)
target_compile_definitions(lanevm_bench PRIVATE LANEVM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
