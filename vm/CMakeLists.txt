# The VM depends on nothing but the C++ standard library: it is what an
# embedder links when programs are compiled ahead of time.
add_library(lanevm_vm
  AsmSyntax.cpp
  Assembler.cpp
  Backend.cpp
  Disassembler.cpp
  LaneOps.cpp
  StageCode.cpp
  Reflection.cpp
  ScalarInterpreter.cpp
  Serialization.cpp
  TextureView.cpp
  UniformBranches.cpp
  Verifier.cpp
  CodeStructure.cpp
  inspect/BatchObserver.cpp
  inspect/Profiler.cpp
  inspect/Tracer.cpp
  simd/BackendGeneric.cpp
)
# Internal: a target that reads the VM's headers says so itself.
target_include_directories(lanevm_vm PRIVATE ${PROJECT_SOURCE_DIR})

# The SIMD backends this architecture has. The generic-vector backend is
# built everywhere with the target's default flags. On x86-64 each of the
# three x86 backends is compiled for its own instruction set and nothing
# else is, so the library runs on any x86-64 and picks a backend at run
# time. They are optimised even in Debug builds: at -O0 the small inline
# helpers they share with other files would be emitted with these flags,
# and the linker could keep that copy for code that runs on every CPU.
# AArch64 always has Advanced SIMD, so NEON needs no flag.
set_source_files_properties(simd/BackendGeneric.cpp PROPERTIES COMPILE_OPTIONS "-O2")
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  target_sources(lanevm_vm PRIVATE simd/BackendSse4.cpp simd/BackendAvx2.cpp simd/BackendAvx512.cpp)
  target_compile_definitions(lanevm_vm PRIVATE LANEVM_X86_BACKENDS=1)
  set_source_files_properties(simd/BackendSse4.cpp PROPERTIES COMPILE_OPTIONS "-msse4.1;-O2")
  set_source_files_properties(simd/BackendAvx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma;-O2")
  # GCC 12's own avx512fintrin.h trips -Wuninitialized (GCC bug 105593).
  set(avx512_options "-mavx512f;-mavx512dq;-O2;-Wno-uninitialized")
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    list(APPEND avx512_options "-Wno-maybe-uninitialized")
  endif()
  set_source_files_properties(simd/BackendAvx512.cpp PROPERTIES COMPILE_OPTIONS "${avx512_options}")
elseif(CMAKE_SYSTEM_PROCESSOR MATCHES "^(aarch64|arm64|ARM64)$")
  target_sources(lanevm_vm PRIVATE simd/BackendNeon.cpp)
  target_compile_definitions(lanevm_vm PRIVATE LANEVM_NEON_BACKEND=1)
  set_source_files_properties(simd/BackendNeon.cpp PROPERTIES COMPILE_OPTIONS "-O2")
endif()
