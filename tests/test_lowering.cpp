// The lowering, tested as text, as the IR passes are: SPIR-V assembly in
// (what the optimiser hands it, as `lanevm compile --print-after
// spirv-opt` prints it), the IR out (compiler/ir/IrText.h), instruction for
// instruction, and valid. Each fixture is a shape the lowering must get
// right by itself: a vector times a scalar one component at a time, a
// branch whose phi becomes copies on each side, a dynamic index into a
// uniform array as one clamped load, and a loop with a break and a
// continue part.
#include <gtest/gtest.h>

#include <spirv-tools/libspirv.hpp>
#include <sstream>

#include "compiler/Diagnostics.h"
#include "compiler/ir/IrText.h"
#include "compiler/ir/IrValidator.h"
#include "compiler/lowering/Lowering.h"
#include "compiler/spirv/SpirvModule.h"

namespace lanevm::test {
namespace {

// The instruction lines of IR text, trimmed: comments, blank lines and
// indentation do not count.
std::string instructions(std::string_view text) {
  std::string out;
  std::istringstream in{std::string(text)};
  for (std::string line; std::getline(in, line);) {
    line = line.substr(0, line.find(';'));
    const size_t start = line.find_first_not_of(" \t");
    if (start == std::string::npos) continue;
    out += line.substr(start, line.find_last_not_of(" \t") - start + 1) + "\n";
  }
  return out;
}

::testing::AssertionResult lowers(std::string_view spirvAssembly, std::string_view ir,
                                  const compiler::LoweringOptions& options = {}) {
  spvtools::SpirvTools tools(SPV_ENV_UNIVERSAL_1_0);
  std::string messages;
  tools.SetMessageConsumer([&](spv_message_level_t, const char*, const spv_position_t& at, const char* m) {
    messages += std::to_string(at.line) + ": " + m + "\n";
  });
  std::vector<uint32_t> words;
  if (!tools.Assemble(std::string(spirvAssembly), &words) || !tools.Validate(words))
    return ::testing::AssertionFailure() << "the fixture is not valid SPIR-V:\n" << messages;
  compiler::SpvModule module;
  std::string error;
  if (!compiler::readSpirv(words, module, error)) return ::testing::AssertionFailure() << error;
  compiler::IrCode program;
  compiler::Diagnostics diagnostics;
  if (!compiler::lowerToIr(module, Stage::Vertex, compiler::Limits{}, "fixture", program, diagnostics, options))
    return ::testing::AssertionFailure() << compiler::format(diagnostics);
  const std::string got = compiler::printIr(program);
  if (const std::string broken = compiler::validateIr(program); !broken.empty())
    return ::testing::AssertionFailure() << "invalid IR: " << broken << "\n" << got;
  if (instructions(got) != instructions(ir))
    return ::testing::AssertionFailure() << "expected:\n" << instructions(ir) << "got:\n" << instructions(got);
  return ::testing::AssertionSuccess();
}

// gl_Position = a_position * u_scale: four multiplies, then the output.
TEST(Lowering, AVectorTimesAScalarIsOneMultiplyAComponent) {
  EXPECT_TRUE(lowers(R"(
               OpCapability Shader
               OpMemoryModel Logical GLSL450
               OpEntryPoint Vertex %main "main" %gl_Position %a_position
               OpName %a_position "a_position"
               OpName %u_scale "u_scale"
               OpDecorate %gl_Position BuiltIn Position
       %void = OpTypeVoid
          %4 = OpTypeFunction %void
      %float = OpTypeFloat 32
    %v4float = OpTypeVector %float 4
%_ptr_Output_v4float = OpTypePointer Output %v4float
%gl_Position = OpVariable %_ptr_Output_v4float Output
%_ptr_Input_v4float = OpTypePointer Input %v4float
 %a_position = OpVariable %_ptr_Input_v4float Input
%_ptr_UniformConstant_float = OpTypePointer UniformConstant %float
    %u_scale = OpVariable %_ptr_UniformConstant_float UniformConstant
       %main = OpFunction %void None %4
          %6 = OpLabel
         %13 = OpLoad %v4float %a_position
         %16 = OpLoad %float %u_scale
         %17 = OpVectorTimesScalar %v4float %13 %16
               OpStore %gl_Position %17
               OpReturn
               OpFunctionEnd
)", R"(
      fmul %0, in0, u0
      fmul %1, in1, u0
      fmul %2, in2, u0
      fmul %3, in3, u0
      mov out0, %0
      mov out1, %1
      mov out2, %2
      mov out3, %3
    )"));
}

// v = a * u with the product RelaxedPrecision (mediump), emulating
// precision: the product marked, for the precision-emulation pass to round;
// the same product of a variable declared lowp, marked lowp.
TEST(Lowering, AMediumpOrLowpValueIsACopyMarkedWithItsPrecision) {
  const char* spirv = R"(
               OpCapability Shader
               OpMemoryModel Logical GLSL450
               OpEntryPoint Vertex %main "main" %v %a
               OpName %a "a"
               OpName %u "u"
               OpName %v "v"
               OpDecorate %a RelaxedPrecision
               OpDecorate %u RelaxedPrecision
               OpDecorate %la RelaxedPrecision
               OpDecorate %lu RelaxedPrecision
               OpDecorate %product RelaxedPrecision
       %void = OpTypeVoid
          %4 = OpTypeFunction %void
      %float = OpTypeFloat 32
%_ptr_Output_float = OpTypePointer Output %float
          %v = OpVariable %_ptr_Output_float Output
%_ptr_Input_float = OpTypePointer Input %float
          %a = OpVariable %_ptr_Input_float Input
%_ptr_UniformConstant_float = OpTypePointer UniformConstant %float
          %u = OpVariable %_ptr_UniformConstant_float UniformConstant
       %main = OpFunction %void None %4
          %6 = OpLabel
         %la = OpLoad %float %a
         %lu = OpLoad %float %u
    %product = OpFMul %float %la %lu
               OpStore %v %product
               OpReturn
               OpFunctionEnd
)";
  compiler::LoweringOptions emulating;
  emulating.emulatePrecision = true;
  compiler::LoweringOptions lowp = emulating;
  lowp.lowpVariables = {"a", "u"};
  EXPECT_TRUE(lowers(spirv, R"(
      mediump mov %0, in0
      mediump mov %1, u0
      fmul %2, %0, %1
      mediump mov %3, %2
      mov out0, %3
    )", emulating));
  EXPECT_TRUE(lowers(spirv, R"(
      lowp mov %0, in0
      lowp mov %1, u0
      fmul %2, %0, %1
      lowp mov %3, %2
      mov out0, %3
    )", lowp));
  EXPECT_TRUE(lowers(spirv, "fmul %0, in0, u0\nmov out0, %0\n"));  // not emulating: no marks
}

// v = a.x > 0.5 ? a.y : -a.z, as glslang branches it: the phi is a copy at
// the end of each side, the condition a compare; c0 is 0.5, c1 is 0.
TEST(Lowering, ABranchsPhiBecomesACopyOnEachSide) {
  EXPECT_TRUE(lowers(R"(
               OpCapability Shader
          %2 = OpExtInstImport "GLSL.std.450"
               OpMemoryModel Logical GLSL450
               OpEntryPoint Vertex %main "main" %v %a %gl_Position
               OpName %main "main"
               OpName %v "v"
               OpName %a "a"
               OpName %gl_Position "gl_Position"
               OpDecorate %gl_Position BuiltIn Position
       %void = OpTypeVoid
          %4 = OpTypeFunction %void
      %float = OpTypeFloat 32
%_ptr_Output_float = OpTypePointer Output %float
          %v = OpVariable %_ptr_Output_float Output
    %v4float = OpTypeVector %float 4
%_ptr_Input_v4float = OpTypePointer Input %v4float
          %a = OpVariable %_ptr_Input_v4float Input
       %uint = OpTypeInt 32 0
     %uint_0 = OpConstant %uint 0
%_ptr_Input_float = OpTypePointer Input %float
  %float_0_5 = OpConstant %float 0.5
       %bool = OpTypeBool
     %uint_1 = OpConstant %uint 1
     %uint_2 = OpConstant %uint 2
%_ptr_Output_v4float = OpTypePointer Output %v4float
%gl_Position = OpVariable %_ptr_Output_v4float Output
    %float_0 = OpConstant %float 0
         %37 = OpConstantComposite %v4float %float_0 %float_0 %float_0 %float_0
       %main = OpFunction %void None %4
          %6 = OpLabel
         %16 = OpAccessChain %_ptr_Input_float %a %uint_0
         %17 = OpLoad %float %16
         %20 = OpFOrdGreaterThan %bool %17 %float_0_5
               OpSelectionMerge %24 None
               OpBranchConditional %20 %23 %28
         %23 = OpLabel
         %26 = OpAccessChain %_ptr_Input_float %a %uint_1
         %27 = OpLoad %float %26
               OpBranch %24
         %28 = OpLabel
         %30 = OpAccessChain %_ptr_Input_float %a %uint_2
         %31 = OpLoad %float %30
         %32 = OpFNegate %float %31
               OpBranch %24
         %24 = OpLabel
         %42 = OpPhi %float %27 %23 %32 %28
               OpStore %v %42
               OpStore %gl_Position %37
               OpReturn
               OpFunctionEnd
)", R"(
      flt %1, c0, in0
      if %1
        mov %0, in1
      else
        fneg %2, in2
        mov %0, %2
      endif
      mov out0, %0
      mov out1, c1
      mov out2, c1
      mov out3, c1
      mov out4, c1
    )"));
}

// v = u_colors[int(a.x)]: the index converted once, the element loaded by
// one ldx4 clamped to the array's 4 elements of 4 registers.
TEST(Lowering, ADynamicIndexIntoAUniformArrayIsOneClampedLoad) {
  EXPECT_TRUE(lowers(R"(
               OpCapability Shader
          %2 = OpExtInstImport "GLSL.std.450"
               OpMemoryModel Logical GLSL450
               OpEntryPoint Vertex %main "main" %v %a %gl_Position
               OpName %main "main"
               OpName %v "v"
               OpName %u_colors "u_colors"
               OpName %a "a"
               OpName %gl_Position "gl_Position"
               OpDecorate %gl_Position BuiltIn Position
       %void = OpTypeVoid
          %4 = OpTypeFunction %void
      %float = OpTypeFloat 32
    %v4float = OpTypeVector %float 4
%_ptr_Output_v4float = OpTypePointer Output %v4float
          %v = OpVariable %_ptr_Output_v4float Output
       %uint = OpTypeInt 32 0
     %uint_4 = OpConstant %uint 4
%_arr_v4float_uint_4 = OpTypeArray %v4float %uint_4
%_ptr_UniformConstant__arr_v4float_uint_4 = OpTypePointer UniformConstant %_arr_v4float_uint_4
   %u_colors = OpVariable %_ptr_UniformConstant__arr_v4float_uint_4 UniformConstant
%_ptr_Input_v4float = OpTypePointer Input %v4float
          %a = OpVariable %_ptr_Input_v4float Input
     %uint_0 = OpConstant %uint 0
%_ptr_Input_float = OpTypePointer Input %float
        %int = OpTypeInt 32 1
%_ptr_UniformConstant_v4float = OpTypePointer UniformConstant %v4float
%gl_Position = OpVariable %_ptr_Output_v4float Output
    %float_0 = OpConstant %float 0
         %29 = OpConstantComposite %v4float %float_0 %float_0 %float_0 %float_0
       %main = OpFunction %void None %4
          %6 = OpLabel
         %20 = OpAccessChain %_ptr_Input_float %a %uint_0
         %21 = OpLoad %float %20
         %23 = OpConvertFToS %int %21
         %25 = OpAccessChain %_ptr_UniformConstant_v4float %u_colors %23
         %26 = OpLoad %v4float %25
               OpStore %v %26
               OpStore %gl_Position %29
               OpReturn
               OpFunctionEnd
)", R"(
      f2i %0, in0
      ldx4 %1, %2, %3, %4, u0, %0, n=4, stride=4
      mov out0, %1
      mov out1, %2
      mov out2, %3
      mov out3, %4
      mov out4, c0
      mov out5, c0
      mov out6, c0
      mov out7, c0
    )"));
}

// for (int i = 0; i < 100; ++i) { if (s > a) break; s += 1.5; }: the
// loop's test a break.ifnot at its top, the inner break inside an if, the
// increment and the loop-carried copies in the continue part.
TEST(Lowering, ALoopKeepsItsTestBreakAndContinuePart) {
  EXPECT_TRUE(lowers(R"(
               OpCapability Shader
          %2 = OpExtInstImport "GLSL.std.450"
               OpMemoryModel Logical GLSL450
               OpEntryPoint Vertex %main "main" %a %v %gl_Position
               OpName %main "main"
               OpName %a "a"
               OpName %v "v"
               OpName %gl_Position "gl_Position"
               OpDecorate %gl_Position BuiltIn Position
       %void = OpTypeVoid
          %4 = OpTypeFunction %void
      %float = OpTypeFloat 32
    %float_0 = OpConstant %float 0
        %int = OpTypeInt 32 1
      %int_0 = OpConstant %int 0
    %int_100 = OpConstant %int 100
       %bool = OpTypeBool
%_ptr_Input_float = OpTypePointer Input %float
          %a = OpVariable %_ptr_Input_float Input
  %float_1_5 = OpConstant %float 1.5
      %int_1 = OpConstant %int 1
%_ptr_Output_float = OpTypePointer Output %float
          %v = OpVariable %_ptr_Output_float Output
    %v4float = OpTypeVector %float 4
%_ptr_Output_v4float = OpTypePointer Output %v4float
%gl_Position = OpVariable %_ptr_Output_v4float Output
         %44 = OpConstantComposite %v4float %float_0 %float_0 %float_0 %float_0
       %main = OpFunction %void None %4
          %6 = OpLabel
               OpBranch %15
         %15 = OpLabel
         %49 = OpPhi %float %float_0 %6 %34 %18
         %48 = OpPhi %int %int_0 %6 %37 %18
         %23 = OpSLessThan %bool %48 %int_100
               OpLoopMerge %17 %18 None
               OpBranchConditional %23 %16 %17
         %16 = OpLabel
         %27 = OpLoad %float %a
         %28 = OpFOrdGreaterThan %bool %49 %27
               OpSelectionMerge %30 None
               OpBranchConditional %28 %29 %30
         %29 = OpLabel
               OpBranch %17
         %30 = OpLabel
         %34 = OpFAdd %float %49 %float_1_5
               OpBranch %18
         %18 = OpLabel
         %37 = OpIAdd %int %48 %int_1
               OpBranch %15
         %17 = OpLabel
               OpStore %v %49
               OpStore %gl_Position %44
               OpReturn
               OpFunctionEnd
)", R"(
      mov %0, c0
      mov %1, c0
      loop
        ilt %2, %1, c1
        break.ifnot %2
        flt %3, in0, %0
        if %3
          break
        endif
        fadd %4, %0, c2
      loopcont
        iadd %5, %1, c3
        mov %0, %4
        mov %1, %5
      endloop
      mov out0, %0
      mov out1, c0
      mov out2, c0
      mov out3, c0
      mov out4, c0
    )"));
}

}  // namespace
}  // namespace lanevm::test
