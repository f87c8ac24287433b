find_package(benchmark REQUIRED)

# One binary, so that every figure of a run comes from the same run.
add_executable(lanevm_bench BenchSupport.cpp NativeScalar.cpp NativeAvx2.cpp bench_backends.cpp bench_compile.cpp
                            bench_divergence.cpp)
target_link_libraries(lanevm_bench PRIVATE lanevm_compiler lanevm_vm benchmark::benchmark benchmark::benchmark_main)
target_include_directories(lanevm_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(lanevm_bench PRIVATE LANEVM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The native AVX2 baseline alone is built for AVX2 (and may fuse into FMA).
set_source_files_properties(NativeAvx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma;-ffp-contract=fast")
