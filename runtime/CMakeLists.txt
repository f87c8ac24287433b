# The embedding API: the C interface (include/lanevm/lanevm.h), the C++
# wrapper over it (lanevm.hpp), and the runtime objects behind them. Two
# libraries share one API: the core, which runs programs from .lvm files
# and links no compiler, and the full library, the core with the compiler
# (runtime/ShaderCompiler.h says how a context finds it).

# The core's objects, compiled once for every library that holds them.
add_library(lanevm_core_objects OBJECT
  CApi.cpp
  Context.cpp
  Draw.cpp
  Inspection.cpp
  LinkedProgram.cpp
  Linker.cpp
  ProgramState.cpp
  TextureStorage.cpp
  ThreadPool.cpp
  VertexFetch.cpp
)
# Only the public headers are visible to a consumer; the runtime's own and
# the libraries behind it stay private.
target_include_directories(lanevm_core_objects
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(lanevm_core_objects PRIVATE lanevm_vm lanevm_compile_limits Threads::Threads
                      nlohmann_json::nlohmann_json)

# Which compiler a library has: none, or compiler/.
add_library(lanevm_no_compiler OBJECT NoCompiler.cpp)
target_include_directories(lanevm_no_compiler PRIVATE ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(lanevm_no_compiler PRIVATE lanevm_vm lanevm_compile_limits)

# A shared library of the objects given, exporting only the C API (lvm_*)
# under a version node, so that no symbol of glslang's or of the internals
# can clash with the consumer's. --no-undefined proves it self-contained;
# a sanitized build leaves the sanitizer's runtime to the executable.
function(lanevm_shared_library target output)
  add_library(${target} SHARED ${ARGN})
  target_include_directories(${target} INTERFACE
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_features(${target} INTERFACE cxx_std_17)  # for lanevm.hpp
  target_link_options(${target} PRIVATE -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/exports.map)
  if(NOT LANEVM_SANITIZE)
    target_link_options(${target} PRIVATE -Wl,--no-undefined)
  endif()
  set_target_properties(${target} PROPERTIES
    OUTPUT_NAME ${output} VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
    LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/exports.map)
endfunction()

# liblanevm_core.so: the core alone, what a device that ships .lvm files
# links.
lanevm_shared_library(lanevm_core_library lanevm_core
                      $<TARGET_OBJECTS:lanevm_core_objects> $<TARGET_OBJECTS:lanevm_no_compiler>)
add_library(lanevm::core ALIAS lanevm_core_library)
target_link_libraries(lanevm_core_library PRIVATE lanevm_vm lanevm_compile_limits Threads::Threads)
set_target_properties(lanevm_core_library PROPERTIES EXPORT_NAME core)
if(LANEVM_CORE_ONLY)
  return()
endif()

add_library(lanevm_compiler_plugin OBJECT CompilerPlugin.cpp)
target_include_directories(lanevm_compiler_plugin PRIVATE ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(lanevm_compiler_plugin PRIVATE lanevm_compiler)

# liblanevm.so: the core with the compiler, the VM, glslang and SPIRV-Tools
# inside it, so a consumer links it and nothing else.
lanevm_shared_library(lanevm_library lanevm
                      $<TARGET_OBJECTS:lanevm_core_objects> $<TARGET_OBJECTS:lanevm_compiler_plugin>)
add_library(lanevm::lanevm ALIAS lanevm_library)
target_link_libraries(lanevm_library PRIVATE lanevm_compiler lanevm_vm Threads::Threads)
set_target_properties(lanevm_library PROPERTIES EXPORT_NAME lanevm)

# The same, static, for lanevm's own tools and tests, which also reach the
# internals.
add_library(lanevm_runtime STATIC $<TARGET_OBJECTS:lanevm_core_objects> $<TARGET_OBJECTS:lanevm_compiler_plugin>)
target_include_directories(lanevm_runtime PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(lanevm_runtime PUBLIC lanevm_compiler lanevm_vm lanevm_compile_limits Threads::Threads)
