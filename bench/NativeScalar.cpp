// The native baselines in plain C++ with glm, one vertex at a time.
#include <algorithm>
#include <cmath>
#include <cstring>

#include <glm/glm.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "bench/Native.h"

namespace lanevm::bench {

namespace {

glm::vec4 in4(const Rows& r, size_t v, int k) { return glm::make_vec4(r.in + v * r.inStride + r.inputs[k]); }
glm::vec3 in3(const Rows& r, size_t v, int k) { return glm::make_vec3(r.in + v * r.inStride + r.inputs[k]); }

template <typename V>
void write(const Rows& r, size_t v, int k, const V& value) {
  std::memcpy(r.out + v * r.outStride + r.outputs[k], glm::value_ptr(value), sizeof value);
}

}  // namespace

void transformScalar(const TransformUniforms& u, const Rows& r) {
  const glm::mat4 mvp = glm::make_mat4(u.mvp);
  for (size_t v = 0; v < r.count; ++v) {
    write(r, v, 0, mvp * in4(r, v, 0));
    write(r, v, 1, in4(r, v, 1));
  }
}

void directionalLightScalar(const DirectionalLightUniforms& u, const Rows& r) {
  const glm::mat4 mvp = glm::make_mat4(u.mvp);
  const glm::mat3 normalMatrix = glm::make_mat3(u.normalMatrix);
  const glm::vec3 direction = glm::make_vec3(u.direction), halfplane = glm::make_vec3(u.halfplane);
  const glm::vec4 ambient = glm::make_vec4(u.ambient), diffuse = glm::make_vec4(u.diffuse),
                  specular = glm::make_vec4(u.specular);
  for (size_t v = 0; v < r.count; ++v) {
    const glm::vec3 n = glm::normalize(normalMatrix * in3(r, v, 1));
    const float ndotl = std::max(0.0f, glm::dot(n, direction)), ndoth = std::max(0.0f, glm::dot(n, halfplane));
    glm::vec4 color = ambient + ndotl * diffuse;
    if (ndoth > 0.0f) color += std::pow(ndoth, u.specularExponent) * specular;
    write(r, v, 0, mvp * in4(r, v, 0));
    write(r, v, 1, color);
  }
}

void skinningScalar(const SkinningUniforms& u, const Rows& r) {
  const glm::mat4 mvp = glm::make_mat4(u.mvp);
  for (size_t v = 0; v < r.count; ++v) {
    const glm::vec4 p = in4(r, v, 0), indices = in4(r, v, 2), weights = in4(r, v, 3);
    const glm::vec3 n = in3(r, v, 1);
    glm::vec4 position(0);
    glm::vec3 normal(0);
    for (int k = 0; k < 4; ++k) {
      const int bone = std::clamp(int(indices[k]), 0, SkinningUniforms::kBones - 1);
      const float* m = u.palette + bone * 12;
      const glm::vec4 r0 = glm::make_vec4(m), r1 = glm::make_vec4(m + 4), r2 = glm::make_vec4(m + 8);
      position += weights[k] * glm::vec4(glm::dot(p, r0), glm::dot(p, r1), glm::dot(p, r2), p.w);
      normal += weights[k] * glm::vec3(glm::dot(n, glm::vec3(r0)), glm::dot(n, glm::vec3(r1)), glm::dot(n, glm::vec3(r2)));
    }
    write(r, v, 0, mvp * position);
    write(r, v, 1, glm::normalize(normal));
  }
}

}  // namespace lanevm::bench
