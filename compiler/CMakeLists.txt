# The GLSL resource limits (gl_MaxVertexUniformVectors, ...) and the
# compile budget, by name: a table with no dependency, which the core's
# contexts keep too, compiler or not.
add_library(lanevm_compile_limits STATIC Limits.cpp)
target_include_directories(lanevm_compile_limits PUBLIC ${PROJECT_SOURCE_DIR})
if(LANEVM_CORE_ONLY)
  return()
endif()

# GLSL to SPIR-V to lanevm bytecode: a pipeline of small passes, one a
# file, in a folder a stage (compiler/README.md), typed data between them.
add_library(lanevm_compiler
  Compiler.cpp
  Diagnostics.cpp
  # The preprocessor: macros and #if, before glslang sees the text.
  preprocess/Preprocessor.cpp
  preprocess/PpLexer.cpp
  preprocess/PpExpression.cpp
  preprocess/PredefinedMacros.cpp
  preprocess/PreprocessedTokens.cpp
  # The GLSL front end and its checks: the source guard, glslang's AST, the
  # ES 1.00 and WebGL rules, sizes, reflection, limits.
  frontend/SourceGuard.cpp
  frontend/GlslFrontEnd.cpp
  frontend/DiagnosticLocator.cpp
  frontend/Es100Rules.cpp
  frontend/WebGl1Profile.cpp
  frontend/SizeCheck.cpp
  frontend/ReflectionBuilder.cpp
  frontend/LimitCheck.cpp
  frontend/Packing.cpp
  frontend/LowpVariables.cpp
  # SPIR-V: emitted by glslang, optimised by SPIRV-Tools, read into tables.
  spirv/SpirvEmitter.cpp
  spirv/SpirvOptimizer.cpp
  spirv/SpirvModule.cpp
  spirv/SpirvTypes.cpp
  # The lowering: SPIR-V to the IR.
  lowering/Lowering.cpp
  lowering/InterfaceLayout.cpp
  lowering/LowerControlFlow.cpp
  lowering/LowerMemory.cpp
  lowering/LowerInstructions.cpp
  lowering/LowerImages.cpp
  lowering/LowerGlslStd450.cpp
  lowering/LowerPrecision.cpp
  lowering/ParallelCopy.cpp
  # The IR, its passes, register allocation and the bytecode emitter.
  ir/IrText.cpp
  ir/IrUses.cpp
  ir/IrLiveness.cpp
  ir/IrValidator.cpp
  ir/UniformityAnalysis.cpp
  ir/Preshader.cpp
  ir/IntegerPowers.cpp
  ir/MadFusion.cpp
  ir/PrecisionEmulation.cpp
  ir/CopyCoalescing.cpp
  ir/RegisterAllocator.cpp
  ir/BytecodeEmitter.cpp
)
# It derives from a glslang class, and Debian's glslang has no RTTI.
set_source_files_properties(preprocess/PredefinedMacros.cpp PROPERTIES COMPILE_OPTIONS "-fno-rtti")
target_include_directories(lanevm_compiler PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(lanevm_compiler
  PUBLIC lanevm_vm lanevm_compile_limits
  PRIVATE glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits
          SPIRV-Tools-opt SPIRV-Tools-static)
