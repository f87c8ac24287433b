// The native baselines in plain C++ with glm, one vertex at a time.
#include <cstring>

#include <glm/glm.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "bench/Native.h"

namespace lanevm::bench {

void transformScalar(const float* mvp, const float* in, float* out, size_t count) {
  const glm::mat4 m = glm::make_mat4(mvp);
  for (size_t v = 0; v < count; ++v, in += 8, out += 8) {
    std::memcpy(out, in, 16);  // v_color = a_color
    const glm::vec4 p = m * glm::make_vec4(in + 4);
    std::memcpy(out + 4, &p[0], 16);
  }
}

}  // namespace lanevm::bench
