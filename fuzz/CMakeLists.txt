# The fuzz targets' bodies, in the normal build too: the regression test
# replays every saved input through them.
add_library(lanevm_fuzz_targets FuzzTargets.cpp)
target_include_directories(lanevm_fuzz_targets PUBLIC ${PROJECT_SOURCE_DIR})
# The targets drive the public API; the preprocessor's target, and the
# checksum fix-up of the bytecode target, see the internals.
target_link_libraries(lanevm_fuzz_targets PUBLIC lanevm_compiler lanevm_run_data lanevm_runtime lanevm_vm)
target_compile_definitions(lanevm_fuzz_targets PRIVATE LANEVM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# libFuzzer drivers, with -DLANEVM_FUZZ=ON and clang (make fuzz).
if(LANEVM_FUZZ)
  foreach(target compile preprocess bytecode rundata api)
    add_executable(fuzz_${target} fuzz_${target}.cpp)
    target_link_libraries(fuzz_${target} PRIVATE lanevm_fuzz_targets)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()
