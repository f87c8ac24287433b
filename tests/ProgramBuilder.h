// Hand-assembled programs for the VM tests: registers named by region,
// instructions by opcode and operands in signature order (a jump target is
// one operand here; the builder splits it into its two code units).
#pragma once

#include <gtest/gtest.h>

#include <bit>
#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

#include "vm/Assembler.h"
#include "vm/Interpreter.h"
#include "vm/StageCode.h"
#include "vm/Verifier.h"

namespace lanevm::test {

// A program from readable bytecode (vm/Assembler.h), unverified.
inline vm::StageCode assembled(std::string_view text) {
  vm::StageCode p;
  std::string error;
  EXPECT_TRUE(vm::assemble(text, p, error)) << error;
  return p;
}

class ProgramBuilder {
 public:
  ProgramBuilder(uint16_t inputs, uint16_t outputs, uint16_t temporaries, std::vector<uint32_t> constants = {},
                 uint16_t uniforms = 0, Stage stage = Stage::Vertex) {
    p_.stage = stage;
    p_.constants = std::move(constants);
    p_.layout = {uint16_t(p_.constants.size()), uniforms, inputs, outputs, temporaries};
  }

  // A program made elsewhere (by the assembler, say), to verify and run.
  explicit ProgramBuilder(vm::StageCode program) : p_(std::move(program)) {}

  uint16_t c(uint32_t i) const { return uint16_t(i); }
  uint16_t u(uint32_t i) const { return uint16_t(p_.layout.uniformBase() + i); }
  uint16_t in(uint32_t i) const { return uint16_t(p_.layout.inputBase() + i); }
  uint16_t out(uint32_t i) const { return uint16_t(p_.layout.outputBase() + i); }
  uint16_t r(uint32_t i) const { return uint16_t(p_.layout.temporaryBase() + i); }

  // Offset of the next instruction, for jump targets.
  uint32_t here() const { return uint32_t(p_.code.size()); }

  ProgramBuilder& op(vm::Op op, std::initializer_list<uint32_t> operands) {
    p_.code.push_back(uint16_t(op));
    const char* sig = vm::info(op).signature;
    EXPECT_EQ(std::char_traits<char>::length(sig), operands.size()) << vm::info(op).mnemonic;
    auto it = operands.begin();
    for (const char* s = sig; *s && it != operands.end(); ++s, ++it) {
      p_.code.push_back(uint16_t(*it));
      if (*s == 't') p_.code.push_back(uint16_t(*it >> 16));
    }
    return *this;
  }

  vm::StageCode& program() { return p_; }

  std::optional<vm::VerifiedCode> verify(std::string& error) const { return vm::verify(p_, error); }

  // Verifies and runs over `inputs` (layout.inputs words per invocation).
  std::vector<uint32_t> run(const std::vector<uint32_t>& inputs, size_t count, const std::vector<uint32_t>& uniforms = {},
                            const std::vector<const vm::TextureView*>& textures = {}) const {
    std::string error;
    auto verified = verify(error);
    EXPECT_TRUE(verified) << error;
    if (!verified) return {};
    std::vector<uint32_t> outputs(count * p_.layout.outputs);
    vm::DrawState draw;
    draw.uniforms = uniforms.data();
    draw.textures = textures.data();
    draw.textureCount = textures.size();
    const vm::ExecResult result = vm::runScalar(*verified, draw, inputs.data(), outputs.data(), nullptr, count);
    EXPECT_TRUE(result.ok) << result.error;
    return outputs;
  }

 private:
  vm::StageCode p_;
};

inline uint32_t bits(float f) { return std::bit_cast<uint32_t>(f); }
inline float floatOf(uint32_t b) { return std::bit_cast<float>(b); }

}  // namespace lanevm::test
