# The embedding API: a C interface over the compiler and the VM.
add_library(lanevm_runtime
  lanevm.cpp
)
target_include_directories(lanevm_runtime PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(lanevm_runtime PRIVATE lanevm_compiler lanevm_vm)
