# The GLSL resource limits (gl_MaxVertexUniformVectors, ...) and the
# compile budget, by name: a table with no dependency, which the core's
# contexts keep too, compiler or not.
add_library(lanevm_compile_limits STATIC Limits.cpp)
target_include_directories(lanevm_compile_limits PUBLIC ${PROJECT_SOURCE_DIR})
if(LANEVM_CORE_ONLY)
  return()
endif()

# GLSL to SPIR-V to lanevm bytecode: one pass per file, typed data between them.
add_library(lanevm_compiler
  BytecodeEmitter.cpp
  Compiler.cpp
  CopyCoalescing.cpp
  IrText.cpp
  IrLiveness.cpp
  IrUses.cpp
  IrValidator.cpp
  MadFusion.cpp
  SizeCheck.cpp
  SourceGuard.cpp
  Diagnostics.cpp
  DiagnosticLocator.cpp
  Es100Rules.cpp
  WebGl1Profile.cpp
  GlslFrontEnd.cpp
  InterfaceLayout.cpp
  LimitCheck.cpp
  LowerControlFlow.cpp
  LowerGlslStd450.cpp
  LowerImages.cpp
  LowerInstructions.cpp
  LowerMemory.cpp
  Lowering.cpp
  LowerPrecision.cpp
  LowpVariables.cpp
  Packing.cpp
  PredefinedMacros.cpp
  PreprocessedTokens.cpp
  Preshader.cpp
  Preprocessor.cpp
  PpExpression.cpp
  PpLexer.cpp
  ParallelCopy.cpp
  ReflectionBuilder.cpp
  RegisterAllocator.cpp
  SpirvEmitter.cpp
  SpirvModule.cpp
  SpirvOptimizer.cpp
  SpirvTypes.cpp
  UniformityAnalysis.cpp
)
# It derives from a glslang class, and Debian's glslang has no RTTI.
set_source_files_properties(PredefinedMacros.cpp PROPERTIES COMPILE_OPTIONS "-fno-rtti")
target_include_directories(lanevm_compiler PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(lanevm_compiler
  PUBLIC lanevm_vm lanevm_compile_limits
  PRIVATE glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits
          SPIRV-Tools-opt SPIRV-Tools-static)
