# The VM depends on nothing but the C++ standard library: it is what an
# embedder links when programs are compiled ahead of time.
add_library(lanevm_vm
  Disassembler.cpp
  LaneOps.cpp
  Program.cpp
  Reflection.cpp
  ScalarInterpreter.cpp
  Serialization.cpp
  Texture.cpp
  Verifier.cpp
)
target_include_directories(lanevm_vm PUBLIC ${PROJECT_SOURCE_DIR})
