#include "fuzz/FuzzTargets.h"

#include <fstream>
#include <sstream>
#include <string>

#include "compiler/Compiler.h"
#include "compiler/GlslFrontEnd.h"
#include "compiler/Preprocessor.h"
#include "runtime/ShaderData.h"
#include "tools/JsonData.h"
#include "vm/Backend.h"
#include "vm/Serialization.h"

namespace lanevm::fuzz {

namespace {

void runEverywhere(const vm::VerifiedProgram& program, const std::vector<uint32_t>& uniforms,
                   const std::vector<uint32_t>& inputs, size_t count) {
  const vm::Program& p = program.program();
  std::vector<uint32_t> outputs(count * p.layout.outputs);
  std::vector<uint8_t> killed(count);
  vm::DrawState draw;
  draw.uniforms = uniforms.data();
  draw.limits.maxLoopIterations = 256;
  for (vm::Backend b : vm::kAllBackends)
    if (vm::cpuSupports(b)) vm::run(b, program, draw, inputs.data(), outputs.data(), killed.data(), count);
}

}  // namespace

void compileSource(const uint8_t* data, size_t size) {
  if (size == 0) return;
  compiler::CompileOptions options;
  options.stage = data[0] & 1 ? Stage::Fragment : Stage::Vertex;
  options.mode = data[0] & 2 ? compiler::Mode::Relaxed : compiler::Mode::Auto;
  options.optimize = !(data[0] & 4);
  const compiler::CompiledShader shader =
      compiler::compileGlsl(std::string_view(reinterpret_cast<const char*>(data + 1), size - 1), options);
  if (!shader.ok()) return;
  vm::Program back;
  std::string error;
  if (!vm::readProgram(vm::writeProgram(*shader.program), back, error) || !(back == *shader.program)) __builtin_trap();
  if (!vm::verify(back, error)) __builtin_trap();  // the compiler's own output must verify
}

void preprocessSource(const uint8_t* data, size_t size) {
  if (size == 0) return;
  const Stage stage = data[0] & 1 ? Stage::Fragment : Stage::Vertex;
  compiler::PreprocessOptions options;
  options.predefinedMacros = [stage](const compiler::GlslVersion& v) { return compiler::predefinedMacros(v, stage); };
  compiler::PreprocessedSource out;
  compiler::Diagnostics diagnostics;
  if (!compiler::preprocess(std::string_view(reinterpret_cast<const char*>(data + 1), size - 1), options, out,
                            diagnostics))
    return;
  std::istringstream lines(out.text);
  for (std::string line; std::getline(lines, line);) {
    const size_t hash = line.find('#');
    if (hash == std::string::npos) continue;
    const bool passedOn = hash == 0 && (line.rfind("#version", 0) == 0 || line.rfind("#extension", 0) == 0 ||
                                        line.rfind("#pragma", 0) == 0 || line.rfind("#line", 0) == 0);
    if (!passedOn) __builtin_trap();  // a directive the preprocessor should have handled, or made
  }
}

void runBytecode(const uint8_t* data, size_t size) {
  // Give the mutated payload a right size and checksum, so that mutations get
  // past the CRC to the reader and the verifier (the CRC itself is tested).
  std::vector<uint8_t> bytes(data, data + size);
  if (bytes.size() >= 16) {
    const uint32_t payload = uint32_t(bytes.size() - 16), crc = vm::crc32(bytes.data() + 16, payload);
    for (int k = 0; k < 4; ++k) bytes[8 + k] = uint8_t(payload >> (8 * k)), bytes[12 + k] = uint8_t(crc >> (8 * k));
  }
  vm::Program program;
  std::string error;
  if (!vm::readProgram(bytes, program, error)) return;
  auto verified = vm::verify(program, error);
  if (!verified) return;
  const auto& l = program.layout;
  // Data from the input's own bytes, so that the fuzzer steers it too.
  auto word = [&](size_t i) { return size ? uint32_t(data[i % size]) * 0x01010101u ^ uint32_t(i) : 0u; };
  std::vector<uint32_t> uniforms(l.uniforms), inputs(size_t(l.inputs) * 19);
  for (size_t i = 0; i < uniforms.size(); ++i) uniforms[i] = word(i);
  for (size_t i = 0; i < inputs.size(); ++i) inputs[i] = word(i + 7);
  runEverywhere(*verified, uniforms, inputs, 19);
}

void setRunData(const uint8_t* data, size_t size) {
  static const std::optional<vm::VerifiedProgram> program = [] {
    std::ifstream in(std::string(LANEVM_SOURCE_DIR) + "/samples/shaders/fixed_function.vert");
    std::ostringstream s;
    s << in.rdbuf();
    compiler::CompileOptions options;
    const compiler::CompiledShader shader = compiler::compileGlsl(s.str(), options);
    std::string error;
    return shader.ok() ? vm::verify(*shader.program, error) : std::nullopt;
  }();
  if (!program) __builtin_trap();
  const vm::Program& p = program->program();
  runtime::UniformValues uniforms(p);
  std::vector<uint32_t> inputs;
  size_t count = 0;
  std::string error;
  if (!tools::readRunData(std::string(reinterpret_cast<const char*>(data), size), p, 64, count, uniforms, inputs, error))
    return;
  runEverywhere(*program, uniforms.words(), inputs, count);
}

}  // namespace lanevm::fuzz
