# The embedding API: a C interface over the compiler and the VM, and the
# C++ pieces it is built from (setting data by GL name, reading outputs).
add_library(lanevm_runtime
  lanevm.cpp
  ShaderData.cpp
  VertexFetch.cpp
)
target_include_directories(lanevm_runtime PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR})
target_link_libraries(lanevm_runtime PUBLIC lanevm_vm PRIVATE lanevm_compiler)
