# GLSL to SPIR-V to lanevm bytecode: one pass per file, typed data between them.
add_library(lanevm_compiler
  Compiler.cpp
  SourceGuard.cpp
  Diagnostics.cpp
  DiagnosticLocator.cpp
  GlslFrontEnd.cpp
  Limits.cpp
  LimitCheck.cpp
  Packing.cpp
  ReflectionBuilder.cpp
  SpirvEmitter.cpp
  SpirvOptimizer.cpp
)
target_include_directories(lanevm_compiler PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lanevm_compiler
  PUBLIC lanevm_vm
  PRIVATE glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits
          SPIRV-Tools-opt SPIRV-Tools-static)
