// The fragment stage: the fragment shader over whole quads in one lvm_draw,
// which lanevm splits across its thread pool. Its inputs are the rows
// Rasterize wrote; its output is colour output 0 (gl_FragColor,
// gl_FragData[0] or the ES 3.00 out at location 0) and the discard flags.
#include "Stages.h"

namespace raster {

namespace {

uint32_t colorOutput(const lanevm::Program& program, uint32_t& components) {
  const auto outputs = program.outputs(LVM_STAGE_FRAGMENT);
  if (outputs.empty()) throw lanevm::Error(LVM_ERROR_INVALID_OPERATION, "the fragment shader writes no colour");
  uint32_t chosen = 0;
  for (uint32_t i = 0; i < outputs.size(); ++i)
    if (std::string(outputs[i].name) == "gl_FragColor" || std::string(outputs[i].name) == "gl_FragData" ||
        outputs[i].location == 0)
      chosen = i;
  components = lvm_type_components(outputs[chosen].type) * std::max<uint32_t>(outputs[chosen].array_size, 1);
  return chosen;
}

}  // namespace

void shadeFragments(lanevm::State& state, const lanevm::Program& program, const FragmentInputs& layout,
                    const float* inputs, size_t count, ShadedFragments& out) {
  const size_t rowBytes = size_t(layout.stride) * 4;
  for (const FragmentInputs::Input& in : layout.inputs)
    lanevm::check(lvm_input_pointer(state.get(), LVM_STAGE_FRAGMENT, in.index, in.columnSize, LVM_COMPONENT_FLOAT, 0,
                                    rowBytes, inputs, count * rowBytes, size_t(in.offset) * 4));
  const uint32_t output = colorOutput(program, out.colorStride);
  out.colors.resize(count * out.colorStride);  // every fragment's written by the draw
  out.discarded.resize(count);
  lanevm::check(lvm_output_buffer(state.get(), LVM_STAGE_FRAGMENT, output, out.colors.data(), out.colorStride * 4,
                                  out.colors.size() * 4));
  state.discards(out.discarded.data(), out.discarded.size());
  state.draw(LVM_STAGE_FRAGMENT, 0, count);
}

}  // namespace raster
