# GLSL to SPIR-V to lanevm bytecode: one pass per file, typed data between them.
add_library(lanevm_compiler
  BytecodeEmitter.cpp
  Compiler.cpp
  CopyCoalescing.cpp
  IrUses.cpp
  MadFusion.cpp
  SourceGuard.cpp
  Diagnostics.cpp
  DiagnosticLocator.cpp
  GlslFrontEnd.cpp
  InterfaceLayout.cpp
  Limits.cpp
  LimitCheck.cpp
  LowerGlslStd450.cpp
  Lowering.cpp
  Packing.cpp
  Preshader.cpp
  ParallelCopy.cpp
  ReflectionBuilder.cpp
  RegisterAllocator.cpp
  SpirvEmitter.cpp
  SpirvModule.cpp
  SpirvOptimizer.cpp
  SpirvTypes.cpp
  UniformityAnalysis.cpp
)
target_include_directories(lanevm_compiler PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lanevm_compiler
  PUBLIC lanevm_vm
  PRIVATE glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits
          SPIRV-Tools-opt SPIRV-Tools-static)
