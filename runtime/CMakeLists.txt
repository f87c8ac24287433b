# The embedding API: the C interface (include/lanevm/lanevm.h), the C++
# wrapper over it (lanevm.hpp), and the runtime objects behind them.
add_library(lanevm_runtime
  CApi.cpp
  Context.cpp
  Draw.cpp
  LinkedProgram.cpp
  Linker.cpp
  State.cpp
  TextureObject.cpp
  ThreadPool.cpp
  VertexFetch.cpp
)
# Only the public headers are visible to a consumer; the runtime's own and
# the libraries behind it stay private.
target_include_directories(lanevm_runtime
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(lanevm_runtime PRIVATE lanevm_compiler lanevm_vm Threads::Threads)
