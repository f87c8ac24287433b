// The fragment stage: the fragment shader over a tile's quads through
// lanevm's plane path (lvm_draw_quads), on the worker that rasterised the
// tile, with the worker's own state: each colour output as RGBA8 into its
// colour buffer's plane, and each quad's coverage less its discards.
#include <algorithm>
#include <string>

#include "Stages.h"

namespace raster {

ColorOutputs colorOutputs(const lanevm::Program& program, int colorBuffers) {
  const auto outputs = program.outputs(LVM_STAGE_FRAGMENT);
  if (outputs.empty()) throw lanevm::Error(LVM_ERROR_INVALID_OPERATION, "the fragment shader writes no colour");
  const auto isColor = [](const lvm_variable_info& o) { return std::string(o.name) != "gl_FragDepth"; };
  const size_t colors = size_t(std::count_if(outputs.begin(), outputs.end(), isColor));
  ColorOutputs c;
  for (uint32_t i = 0; i < outputs.size(); ++i) {
    if (!isColor(outputs[i])) continue;
    const int32_t location = outputs[i].layout_location;  // ES 3.00 asks for one where there are several
    if (location < 0 && colors > 1) continue;
    const uint32_t first = uint32_t(std::max(location, 0)), elements = std::max(outputs[i].array_size, 1u);
    if (first >= uint32_t(colorBuffers)) continue;
    c.outputs.push_back({i, first});
    c.planes = std::max(c.planes, first + elements);
    for (uint32_t b = first; b < std::min(first + elements, uint32_t(colorBuffers)); ++b) c.written |= 1u << b;
  }
  return c;
}

void shadeQuads(lanevm::State& worker, const ColorOutputs& outputs, const Setup& setup,
                const std::vector<lvm_quad>& quads, ShadedQuads& out) {
  const size_t plane = 4 * quads.size();  // words
  out.colors.resize(outputs.planes * plane);  // capacity kept from tile to tile
  out.coverage.resize(quads.size());
  for (const ColorOutputs::Output& o : outputs.outputs) {
    uint32_t* at = out.colors.data() + o.firstBuffer * plane;
    worker.outputRgba8(LVM_STAGE_FRAGMENT, int32_t(o.index), at, 0, plane * 4,
                       (out.colors.data() + out.colors.size() - at) * 4);
  }
  worker.drawQuads(setup.primitives.data(), setup.primitives.size(), quads.data(), quads.size(), out.coverage.data());
}

}  // namespace raster
