// The fragment stage: the fragment shader over a tile's quads through
// lanevm's plane path (lvm_draw_quads), on the worker that rasterised the
// tile, with the worker's own state: colour output 0 (gl_FragColor,
// gl_FragData[0] or the ES 3.00 out at location 0) as RGBA8, and each
// quad's coverage less its discards.
#include "Stages.h"

namespace raster {

uint32_t colorOutput(const lanevm::Program& program) {
  const auto outputs = program.outputs(LVM_STAGE_FRAGMENT);
  if (outputs.empty()) throw lanevm::Error(LVM_ERROR_INVALID_OPERATION, "the fragment shader writes no colour");
  uint32_t chosen = 0;
  for (uint32_t i = 0; i < outputs.size(); ++i)
    if (std::string(outputs[i].name) == "gl_FragColor" || std::string(outputs[i].name) == "gl_FragData" ||
        outputs[i].location == 0)
      chosen = i;
  return chosen;
}

void shadeQuads(lanevm::State& worker, uint32_t colorOutput, const Setup& setup, const std::vector<lvm_quad>& quads,
                ShadedQuads& out) {
  out.colors.resize(4 * quads.size());  // capacity kept from tile to tile
  out.coverage.resize(quads.size());
  worker.outputRgba8(LVM_STAGE_FRAGMENT, int32_t(colorOutput), out.colors.data(), 0, out.colors.size() * 4);
  worker.drawQuads(setup.primitives.data(), setup.primitives.size(), quads.data(), quads.size(), out.coverage.data());
}

}  // namespace raster
