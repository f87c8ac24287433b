# The embedding API: the C interface (include/lanevm/lanevm.h), the C++
# wrapper over it (lanevm.hpp), and the runtime objects behind them.
add_library(lanevm_runtime
  CApi.cpp
  Context.cpp
  Draw.cpp
  Inspection.cpp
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
target_link_libraries(lanevm_runtime PRIVATE lanevm_compiler lanevm_vm Threads::Threads nlohmann_json::nlohmann_json)

# The installed library, liblanevm.so: the runtime with the compiler, the VM,
# glslang and SPIRV-Tools inside it, so a consumer links it and nothing
# else. Only the C API (lvm_*) is exported, under a version node, so that
# no symbol of glslang's or of the internals can clash with the consumer's.
add_library(lanevm_library SHARED $<TARGET_OBJECTS:lanevm_runtime>)
add_library(lanevm::lanevm ALIAS lanevm_library)
target_link_libraries(lanevm_library PRIVATE lanevm_compiler lanevm_vm Threads::Threads)
target_include_directories(lanevm_library INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(lanevm_library INTERFACE cxx_std_17)  # for lanevm.hpp
# --no-undefined proves the library self-contained; a sanitized build leaves
# the sanitizer's runtime to the executable.
target_link_options(lanevm_library PRIVATE -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/exports.map)
if(NOT LANEVM_SANITIZE)
  target_link_options(lanevm_library PRIVATE -Wl,--no-undefined)
endif()
set_target_properties(lanevm_library PROPERTIES
  OUTPUT_NAME lanevm EXPORT_NAME lanevm VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
  LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/exports.map)
