// Every seed shader on the scalar reference interpreter against a hand-written
// C++ (glm) version of the same shader, on thousands of random vertices.
//
// Tolerance. The VM and glm both compute in float32 but round differently:
// dp3/dp4 sum in a fixed order where glm sums column by column, and the VM's
// exp/log/pow/cos are its own approximations (about 1 ulp; pow's error grows
// with |y log2 x|, at most 64 * 6 here, so a few parts in 10^6). Over the
// ranges below that is at most ~5e-6 relative; values that cancel to near
// zero (dot products of near-orthogonal vectors, positions near the origin)
// carry an absolute error of a few ulps of the terms (terms up to 40: ~1e-5).
// So each comparison allows |vm - glm| <= abs + rel * |glm| with the
// abs/rel stated per output, ten times those bounds.
//
// Each test runs twice: on the optimised pipeline, and on glslang's SPIR-V
// with only calls inlined (locals in memory, loops not unrolled, so the
// fixed-function pipeline indexes u_lights[i] dynamically).
//
// Branches on a computed value (a spot cone's edge, ndotl > 0 gating the
// specular term) are discontinuous: a vertex within 1e-4 of such an edge may
// legitimately go either way when the two sides round differently, so the
// oracle reports its distance to the nearest edge and those vertices (well
// under 1% of them; the test checks) are not compared.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "ShaderRun.h"

namespace lanevm::test {
namespace {

constexpr size_t kVertices = 3000;

class Random {
 public:
  explicit Random(uint32_t seed) : gen_(seed) {}
  float uniform(float lo, float hi) { return std::uniform_real_distribution<float>(lo, hi)(gen_); }
  int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(gen_); }
  bool coin() { return integer(0, 1) == 1; }
  glm::vec3 vec3(float lo, float hi) { return {uniform(lo, hi), uniform(lo, hi), uniform(lo, hi)}; }
  glm::vec4 vec4(float lo, float hi) { return {uniform(lo, hi), uniform(lo, hi), uniform(lo, hi), uniform(lo, hi)}; }
  glm::vec3 unit() {
    glm::vec3 v;
    do v = vec3(-1, 1); while (glm::dot(v, v) < 0.01f);
    return glm::normalize(v);
  }
  glm::vec4 color() { return vec4(0, 1); }
  glm::mat4 mat4(float lo, float hi) {
    glm::mat4 m;
    for (int c = 0; c < 4; ++c) m[c] = vec4(lo, hi);
    return m;
  }
  glm::mat3 mat3(float lo, float hi) { return glm::mat3(mat4(lo, hi)); }
  glm::vec4 position() { return {uniform(-10, 10), uniform(-10, 10), uniform(-10, 10), 1.0f}; }

 private:
  std::mt19937 gen_;
};

struct Tolerance {
  float abs, rel;
};

constexpr Tolerance kPosition{1e-4f, 1e-5f};
constexpr Tolerance kUnit{1e-5f, 1e-5f};
constexpr Tolerance kColor{1e-5f, 5e-5f};

// Counts mismatches per output and describes the first.
class Comparison {
 public:
  template <int N>
  void check(const char* what, size_t v, const glm::vec<N, float>& vm, const glm::vec<N, float>& ref, Tolerance t) {
    for (int c = 0; c < N; ++c) check(what, v, c, vm[c], ref[c], t);
  }
  void check(const char* what, size_t v, int c, float vm, float ref, Tolerance t) {
    ++compared_;
    if (std::fabs(vm - ref) <= t.abs + t.rel * std::fabs(ref)) return;
    if (failures_++ == 0)
      first_ = std::string(what) + "[" + std::to_string(c) + "] of vertex " + std::to_string(v) + ": vm " +
               std::to_string(vm) + ", glm " + std::to_string(ref);
  }
  void skip() { ++skipped_; }
  void expectAllClose(size_t vertices) const {
    EXPECT_GT(compared_, 0u);
    EXPECT_EQ(failures_, 0u) << failures_ << " of " << compared_ << " components differ; first: " << first_;
    EXPECT_LT(skipped_, vertices / 100 + 1) << skipped_ << " vertices sat on a discontinuity";
  }

 private:
  size_t compared_ = 0, failures_ = 0, skipped_ = 0;
  std::string first_;
};

class SeedShaders : public ::testing::TestWithParam<bool> {
 protected:
  ShaderRun shader(const char* file, size_t count) {
    return ShaderRun(readSample(file), count, Stage::Vertex, compiler::Mode::Auto, GetParam());
  }
};

INSTANTIATE_TEST_SUITE_P(Pipelines, SeedShaders, ::testing::Values(true, false),
                         [](const auto& info) { return info.param ? "Optimised" : "Unoptimised"; });

template <class V> std::vector<V> generate(size_t n, const std::function<V()>& make) {
  std::vector<V> v(n);
  for (auto& x : v) x = make();
  return v;
}

// Random positions and unit normals, set as a_position and a_normal.
struct Geometry {
  std::vector<glm::vec4> positions;
  std::vector<glm::vec3> normals;
};

Geometry randomGeometry(ShaderRun& run, Random& r, size_t n) {
  Geometry g{generate<glm::vec4>(n, [&] { return r.position(); }), generate<glm::vec3>(n, [&] { return r.unit(); })};
  run.input("a_position", g.positions);
  run.input("a_normal", g.normals);
  return g;
}

// --- The seed shaders in C++ ------------------------------------------------

struct Material {
  glm::vec4 ambient, diffuse, specular, emissive;
  float exponent;
};

Material randomMaterial(Random& r) {
  return {r.color(), r.color(), r.color(), r.color(), r.uniform(1, 64)};
}

void setMaterial(ShaderRun& run, const std::string& name, const Material& m, bool emissive) {
  run.uniform(name + ".ambient_color", m.ambient);
  run.uniform(name + ".diffuse_color", m.diffuse);
  run.uniform(name + ".specular_color", m.specular);
  run.uniform(name + ".specular_exponent", m.exponent);
  if (emissive) run.uniform(name + ".emissive_color", m.emissive);
}

TEST_P(SeedShaders, Transform) {
  Random r(1);
  ShaderRun run = shader("transform.vert", kVertices);
  const glm::mat4 mvp = r.mat4(-1, 1);
  auto positions = generate<glm::vec4>(kVertices, [&] { return r.position(); });
  auto colors = generate<glm::vec4>(kVertices, [&] { return r.color(); });
  run.uniform("u_mvp_matrix", mvp);
  run.input("a_position", positions);
  run.input("a_color", colors);
  ASSERT_TRUE(run.run());
  Comparison cmp;
  for (size_t v = 0; v < kVertices; ++v) {
    cmp.check("gl_Position", v, run.vec4("gl_Position", v), mvp * positions[v], kPosition);
    cmp.check("v_color", v, run.vec4("v_color", v), colors[v], Tolerance{0, 0});
  }
  cmp.expectAllClose(kVertices);
}

TEST_P(SeedShaders, DirectionalLight) {
  Random r(2);
  ShaderRun run = shader("directional_light.vert", kVertices);
  const glm::mat4 mvp = r.mat4(-1, 1);
  const glm::mat3 normalMatrix = r.mat3(-1, 1);
  const Material m = randomMaterial(r);
  const glm::vec3 direction = r.unit(), halfplane = glm::normalize(direction + glm::vec3(0, 0, 1));
  const glm::vec4 la = r.color(), ld = r.color(), ls = r.color();
  run.uniform("u_mvp_matrix", mvp);
  run.uniform("u_normal_matrix", normalMatrix);
  setMaterial(run, "material", m, false);
  run.uniform("light.direction", direction);
  run.uniform("light.halfplane", halfplane);
  run.uniform("light.ambient_color", la);
  run.uniform("light.diffuse_color", ld);
  run.uniform("light.specular_color", ls);
  const auto [positions, normals] = randomGeometry(run, r, kVertices);
  ASSERT_TRUE(run.run());
  Comparison cmp;
  for (size_t v = 0; v < kVertices; ++v) {
    const glm::vec3 n = glm::normalize(normalMatrix * normals[v]);
    const float ndotl = std::max(0.0f, glm::dot(n, direction));
    const float ndoth = std::max(0.0f, glm::dot(n, halfplane));
    glm::vec4 color = la * m.ambient + ndotl * ld * m.diffuse;
    if (ndoth > 0.0f) color += std::pow(ndoth, m.exponent) * m.specular * ls;
    cmp.check("v_color", v, run.vec4("v_color", v), color, kColor);
    cmp.check("gl_Position", v, run.vec4("gl_Position", v), mvp * positions[v], kPosition);
  }
  cmp.expectAllClose(kVertices);
}

// The seed's distance attenuation, 1 / (K0 + K1 d + K2 d^2), for the vector
// from the vertex to the light.
float distanceAttenuation(glm::vec3 toLight, glm::vec3 factors) {
  const float d2 = glm::dot(toLight, toLight);
  return 1.0f / glm::dot(glm::vec3(1.0f, std::sqrt(d2), d2), factors);
}

// The spot cone's factor; `margin` receives how close the vertex came to the
// cone's edge, where the two sides of the test may round differently.
float spotFactor(glm::vec3 lightdir, glm::vec3 direction, float exponent, float cutoff, float& margin) {
  const float spot = glm::dot(-lightdir, direction);
  const float edge = std::cos(glm::radians(cutoff));
  margin = std::min(margin, std::fabs(spot - edge));
  return spot >= edge ? std::pow(spot, exponent) : 0.0f;
}

struct SpotLight {
  glm::vec4 position, ambient, diffuse, specular;
  glm::vec3 direction, attenuation;
  bool distanceAttenuation;
  float exponent, cutoff;
};

SpotLight randomSpotLight(Random& r) {
  SpotLight l{r.vec4(-10, 10), r.color(), r.color(), r.color(), r.unit(), r.vec3(0.1f, 1.0f), r.coin(),
              r.uniform(1, 32), r.coin() ? r.uniform(10, 90) : 180.0f};
  l.position.w = 1.0f;
  return l;
}

// The seed's spot_light_color; `margin` receives how close a computed
// branch came to its edge.
glm::vec4 spotLightColor(const SpotLight& l, const Material& m, glm::vec3 normal, glm::vec4 position,
                         float& margin) {
  glm::vec4 color(0.0f);
  float att = 1.0f;
  glm::vec3 lightdir = glm::vec3(l.position) - glm::vec3(position);
  if (l.distanceAttenuation) att = distanceAttenuation(lightdir, l.attenuation);
  lightdir = glm::normalize(lightdir);
  if (l.cutoff < 180.0f) att *= spotFactor(lightdir, l.direction, l.exponent, l.cutoff, margin);
  if (att > 0.0f) {
    color += l.ambient * m.ambient;
    const float ndotl = std::max(0.0f, glm::dot(normal, lightdir));
    color += ndotl * l.diffuse * m.diffuse;
    const float ndoth = glm::dot(normal, glm::normalize(lightdir + glm::vec3(0, 0, 1)));
    if (ndoth > 0.0f) color += std::pow(ndoth, m.exponent) * m.specular * l.specular;
    color *= att;
  }
  return color;
}

TEST_P(SeedShaders, SpotLight) {
  Random r(3);
  Comparison cmp;
  // Four lights: with and without distance attenuation, with and without a cone.
  for (int config = 0; config < 4; ++config) {
    const size_t n = kVertices / 4;
    ShaderRun run = shader("spot_light.vert", n);
    const glm::mat4 mvp = r.mat4(-1, 1), modelview = r.mat4(-1, 1);
    const glm::mat3 normalMatrix = r.mat3(-1, 1);
    const Material m = randomMaterial(r);
    SpotLight l = randomSpotLight(r);
    l.distanceAttenuation = config & 1;
    l.cutoff = config & 2 ? r.uniform(30, 90) : 180.0f;
    run.uniform("u_mvp_matrix", mvp);
    run.uniform("u_modelview_matrix", modelview);
    run.uniform("u_normal_matrix", normalMatrix);
    setMaterial(run, "material", m, false);
    run.uniform("light.position", l.position);
    run.uniform("light.ambient_color", l.ambient);
    run.uniform("light.diffuse_color", l.diffuse);
    run.uniform("light.specular_color", l.specular);
    run.uniform("light.spot_direction", l.direction);
    run.uniform("light.attenuation_factors", l.attenuation);
    run.uniform("light.compute_distance_attenuation", l.distanceAttenuation);
    run.uniform("light.spot_exponent", l.exponent);
    run.uniform("light.spot_cutoff_angle", l.cutoff);
    const auto [positions, normals] = randomGeometry(run, r, n);
    ASSERT_TRUE(run.run());
    for (size_t v = 0; v < n; ++v) {
      float margin = 1.0f;
      const glm::vec4 eye = modelview * positions[v];
      const glm::vec4 color = spotLightColor(l, m, glm::normalize(normalMatrix * normals[v]), eye, margin);
      if (margin < 1e-4f) {
        cmp.skip();
        continue;
      }
      cmp.check("v_color", v, run.vec4("v_color", v), color, kColor);
      cmp.check("gl_Position", v, run.vec4("gl_Position", v), mvp * positions[v], kPosition);
    }
  }
  cmp.expectAllClose(kVertices);
}

TEST_P(SeedShaders, CubeMapTexgen) {
  Random r(4);
  ShaderRun run = shader("cube_map_texgen.vert", kVertices);
  const glm::mat4 mvp = r.mat4(-1, 1), modelview = r.mat4(-1, 1);
  const glm::mat3 normalMatrix = r.mat3(-1, 1);
  run.uniform("u_mvp_matrix", mvp);
  run.uniform("u_modelview_matrix", modelview);
  run.uniform("u_normal_matrix", normalMatrix);
  const auto [positions, normals] = randomGeometry(run, r, kVertices);
  ASSERT_TRUE(run.run());
  Comparison cmp;
  for (size_t v = 0; v < kVertices; ++v) {
    const glm::vec3 eye = glm::normalize(glm::vec3(modelview * positions[v]));
    const glm::vec3 n = glm::normalize(normalMatrix * normals[v]);
    cmp.check("v_texcoord", v, run.vec3("v_texcoord", v), glm::reflect(eye, n), kUnit);
    cmp.check("gl_Position", v, run.vec4("gl_Position", v), mvp * positions[v], kPosition);
  }
  cmp.expectAllClose(kVertices);
}

// Indices past the palette are clamped to its last row, as the VM promises
// for every dynamic uniform index.
glm::vec4 paletteRow(const std::vector<glm::vec4>& palette, int index) {
  return palette[size_t(std::clamp(index, 0, int(palette.size()) - 1))];
}

void skinningCase(ShaderRun run, uint32_t seed, int maxIndex) {
  Random r(seed);
  const glm::mat4 mvp = r.mat4(-1, 1);
  std::vector<glm::vec4> palette(96);
  std::vector<double> flat;
  for (auto& row : palette) {
    row = r.vec4(-1, 1);
    flat.insert(flat.end(), {row.x, row.y, row.z, row.w});
  }
  run.uniform("u_mvp_matrix", mvp);
  run.uniform("matrix_palette", flat);
  auto positions = generate<glm::vec4>(kVertices, [&] { return r.position(); });
  auto normals = generate<glm::vec3>(kVertices, [&] { return r.unit(); });
  auto indices = generate<glm::vec4>(kVertices, [&] {
    return glm::vec4(r.integer(0, maxIndex), r.integer(0, maxIndex), r.integer(0, maxIndex), r.integer(0, maxIndex));
  });
  auto weights = generate<glm::vec4>(kVertices, [&] {
    glm::vec4 w = r.vec4(0, 1);
    return w / (w.x + w.y + w.z + w.w);
  });
  run.input("a_position", positions);
  run.input("a_normal", normals);
  run.input("a_matrix_indices", indices);
  run.input("a_matrix_weights", weights);
  ASSERT_TRUE(run.run());
  Comparison cmp;
  for (size_t v = 0; v < kVertices; ++v) {
    glm::vec4 position(0.0f);
    glm::vec3 normal(0.0f);
    for (int k = 0; k < 4; ++k) {
      const int base = int(indices[v][k]) * 3;
      const float w = weights[v][k];
      const glm::vec4 p = positions[v];
      position += w * glm::vec4(glm::dot(p, paletteRow(palette, base)), glm::dot(p, paletteRow(palette, base + 1)),
                                glm::dot(p, paletteRow(palette, base + 2)), p.w);
      normal += w * glm::vec3(glm::dot(normals[v], glm::vec3(paletteRow(palette, base))),
                              glm::dot(normals[v], glm::vec3(paletteRow(palette, base + 1))),
                              glm::dot(normals[v], glm::vec3(paletteRow(palette, base + 2))));
    }
    if (glm::dot(normal, normal) < 1e-6f) {
      cmp.skip();  // normalising a near-zero vector amplifies rounding without bound
      continue;
    }
    cmp.check("v_normal", v, run.vec3("v_normal", v), glm::normalize(normal), Tolerance{2e-4f, 2e-4f});
    cmp.check("gl_Position", v, run.vec4("gl_Position", v), mvp * position, kPosition);
  }
  cmp.expectAllClose(kVertices);
}

TEST_P(SeedShaders, SkinningWithAMatrixPalette) { skinningCase(shader("skinning.vert", kVertices), 5, 31); }

// Bone indices up to 40 index rows up to 122 of a 96-row palette: clamped, never a wild read.
TEST_P(SeedShaders, SkinningClampsPaletteIndicesPastTheEnd) { skinningCase(shader("skinning.vert", kVertices), 6, 40); }

void textureEnableCase(const std::function<ShaderRun(size_t)>& shader) {
  Random r(7);
  for (int config = 0; config < 16; ++config) {
    const size_t n = 200;
    ShaderRun run = shader(n);
    const bool tex[2] = {bool(config & 1), bool(config & 2)}, texMatrix[2] = {bool(config & 4), bool(config & 8)};
    const glm::mat4 mvp = r.mat4(-1, 1), m0 = r.mat4(-1, 1), m1 = r.mat4(-1, 1);
    run.uniform("u_mvp_matrix", mvp);
    std::vector<double> matrices;
    for (const glm::mat4* m : {&m0, &m1})
      for (int k = 0; k < 16; ++k) matrices.push_back((&(*m)[0][0])[k]);
    run.uniform("tex_matrix", matrices);
    run.uniform("enable_tex", {double(tex[0]), double(tex[1])});
    run.uniform("enable_tex_matrix[0]", texMatrix[0]);
    run.uniform("enable_tex_matrix[1]", texMatrix[1]);
    auto positions = generate<glm::vec4>(n, [&] { return r.position(); });
    auto t0 = generate<glm::vec4>(n, [&] { return r.vec4(-1, 1); });
    auto t1 = generate<glm::vec4>(n, [&] { return r.vec4(-1, 1); });
    run.input("a_position", positions);
    run.input("a_texcoord0", t0);
    run.input("a_texcoord1", t1);
    ASSERT_TRUE(run.run());
    Comparison cmp;
    for (size_t v = 0; v < n; ++v) {
      const glm::vec4 coord[2] = {t0[v], t1[v]};
      const glm::mat4 matrix[2] = {m0, m1};
      for (uint32_t unit = 0; unit < 2; ++unit) {
        glm::vec4 expected(0, 0, 0, 1);
        if (tex[unit]) expected = texMatrix[unit] ? matrix[unit] * coord[unit] : coord[unit];
        cmp.check("v_texcoord", v, run.vec4("v_texcoord", v, unit), expected, kUnit);
      }
      cmp.check("gl_Position", v, run.vec4("gl_Position", v), mvp * positions[v], kPosition);
    }
    cmp.expectAllClose(n);
  }
}

TEST_P(SeedShaders, TextureEnableWithLiteralIndices) {
  textureEnableCase([&](size_t n) { return shader("texture_enable.vert", n); });
}
TEST_P(SeedShaders, TextureEnableWithConstIntIndices) {
  textureEnableCase([&](size_t n) { return shader("texture_enable_const.vert", n); });
}

// --- The GLES 1.1 fixed-function pipeline ------------------------------------

struct Light {
  glm::vec4 position, ambient, diffuse, specular;
  glm::vec3 direction, attenuation;
  float exponent, cutoff;
};

struct FixedFunctionState {
  glm::mat4 mvp, modelview;
  glm::mat3 invModelview;
  bool lighting, colorMaterial, rescale, normalize;
  float rescaleFactor;
  glm::vec4 modelAmbient;
  bool lightEnable[8];
  Light lights[8];
  Material material;
  bool tex[2], texMatrix[2];
  glm::mat4 texMatrices[2];
  bool fog;
  int fogMode;
  float fogDensity, fogStart, fogEnd;
  bool ucp;
  glm::vec4 ucpEquation;
  float pointSize;
  glm::vec3 pointAttenuation;
  glm::vec2 pointRange;
};

glm::vec4 lightingEquation(const FixedFunctionState& s, const Light& l, glm::vec3 normal, glm::vec4 eye,
                           glm::vec4 matAmbient, glm::vec4 matDiffuse, float& margin) {
  glm::vec4 color(0.0f);
  glm::vec3 lightdir;
  float att = 1.0f;
  if (l.position.w != 0.0f) {
    lightdir = glm::vec3(l.position) - glm::vec3(eye);
    att = distanceAttenuation(lightdir, l.attenuation);
    lightdir = glm::normalize(lightdir);
    if (l.cutoff < 180.0f) att *= spotFactor(lightdir, l.direction, l.exponent, l.cutoff, margin);
  } else {
    lightdir = glm::normalize(glm::vec3(l.position));
  }
  if (att > 0.0f) {
    color += l.ambient * matAmbient;
    const float ndotl = std::max(0.0f, glm::dot(normal, lightdir));
    color += ndotl * l.diffuse * matDiffuse;
    margin = std::min(margin, std::fabs(glm::dot(normal, lightdir)));  // ndotl > 0 gates the specular term
    if (ndotl > 0.0f) {
      const float ndoth = glm::dot(normal, glm::normalize(lightdir + glm::vec3(0, 0, 1)));
      if (ndoth > 0.0f) color += std::pow(ndoth, s.material.exponent) * s.material.specular * l.specular;
    }
    color *= att;
  }
  return color;
}

struct FixedFunctionOut {
  glm::vec4 color, tex[2], position;
  float fog, ucp, pointSize;
};

FixedFunctionOut fixedFunction(const FixedFunctionState& s, glm::vec4 position, glm::vec4 aColor, glm::vec3 aNormal,
                               glm::vec4 t0, glm::vec4 t1, float& margin) {
  FixedFunctionOut out;
  const glm::vec4 eye = s.modelview * position;
  glm::vec3 normal = s.invModelview * aNormal;
  if (s.rescale) normal = normal * s.rescaleFactor;
  if (s.normalize) normal = glm::normalize(normal);
  glm::vec4 matAmbient = s.material.ambient, matDiffuse = s.material.diffuse;
  if (s.colorMaterial) matAmbient = matDiffuse = aColor;
  if (s.lighting) {
    glm::vec4 color = s.material.emissive + s.modelAmbient * matAmbient;
    for (int i = 0; i < 8; ++i)
      if (s.lightEnable[i]) color += lightingEquation(s, s.lights[i], normal, eye, matAmbient, matDiffuse, margin);
    color.a = matDiffuse.a;
    out.color = glm::clamp(color, 0.0f, 1.0f);
  } else {
    out.color = aColor;
  }
  const glm::vec4 coords[2] = {t0, t1};
  for (int u = 0; u < 2; ++u) {
    out.tex[u] = glm::vec4(0, 0, 0, 1);
    if (s.tex[u]) out.tex[u] = s.texMatrix[u] ? s.texMatrices[u] * coords[u] : coords[u];
  }
  const float distance = glm::length(glm::vec3(eye));
  if (s.fog) {
    float f;
    if (s.fogMode == 0) f = (s.fogEnd - distance) / (s.fogEnd - s.fogStart);
    else if (s.fogMode == 1) f = std::exp(-(distance * s.fogDensity));
    else f = std::exp(-((distance * s.fogDensity) * (distance * s.fogDensity)));
    out.fog = glm::clamp(f, 0.0f, 1.0f);
  } else {
    out.fog = 1.0f;
  }
  out.ucp = s.ucp ? glm::dot(eye, s.ucpEquation) : 1.0f;
  const float att = glm::dot(glm::vec3(1.0f, distance, distance * distance), s.pointAttenuation);
  out.pointSize = glm::clamp(s.pointSize / std::sqrt(att), s.pointRange.x, s.pointRange.y);
  out.position = s.mvp * position;
  return out;
}

FixedFunctionState randomState(Random& r, int config) {
  FixedFunctionState s;
  s.mvp = r.mat4(-1, 1);
  s.modelview = r.mat4(-1, 1);
  s.invModelview = r.mat3(-1, 1);
  s.lighting = config != 3;
  s.colorMaterial = config & 1;
  s.rescale = config & 2;
  s.normalize = config != 2;
  s.rescaleFactor = r.uniform(0.5f, 2.0f);
  s.modelAmbient = r.color();
  for (int i = 0; i < 8; ++i) {
    s.lightEnable[i] = r.integer(0, 3) != 0;
    Light& l = s.lights[i];
    const int kind = i % 3;  // directional, point, spot
    l.position = r.vec4(-10, 10);
    l.position.w = kind == 0 ? 0.0f : 1.0f;
    l.ambient = r.color();
    l.diffuse = r.color();
    l.specular = r.color();
    l.direction = r.unit();
    l.attenuation = r.vec3(0.1f, 1.0f);
    l.exponent = r.uniform(1, 16);
    l.cutoff = kind == 2 ? r.uniform(30, 90) : 180.0f;
  }
  s.material = randomMaterial(r);
  for (int u = 0; u < 2; ++u) {
    s.tex[u] = r.coin();
    s.texMatrix[u] = r.coin();
    s.texMatrices[u] = r.mat4(-1, 1);
  }
  s.fog = config != 1;
  s.fogMode = config % 3;
  s.fogDensity = r.uniform(0.01f, 0.2f);
  s.fogStart = r.uniform(0, 5);
  s.fogEnd = r.uniform(10, 30);
  s.ucp = config != 0;
  s.ucpEquation = r.vec4(-1, 1);
  s.pointSize = r.uniform(1, 10);
  s.pointAttenuation = r.vec3(0.1f, 1.0f);
  s.pointRange = {1.0f, 8.0f};
  return s;
}

void setState(ShaderRun& run, const FixedFunctionState& s) {
  run.uniform("u_mvp_matrix", s.mvp);
  run.uniform("u_modelview_matrix", s.modelview);
  run.uniform("u_inv_modelview_matrix", s.invModelview);
  run.uniform("u_enable_lighting", (s.lighting));
  run.uniform("u_enable_color_material", (s.colorMaterial));
  run.uniform("u_enable_rescale_normal", (s.rescale));
  run.uniform("u_enable_normalize", (s.normalize));
  run.uniform("u_rescale_factor", s.rescaleFactor);
  run.uniform("u_light_model_ambient", s.modelAmbient);
  std::vector<double> enables;
  for (bool e : s.lightEnable) enables.push_back(e);
  run.uniform("u_light_enable", enables);
  for (int i = 0; i < 8; ++i) {
    const std::string n = "u_lights[" + std::to_string(i) + "].";
    const Light& l = s.lights[i];
    run.uniform(n + "position", l.position);
    run.uniform(n + "ambient_color", l.ambient);
    run.uniform(n + "diffuse_color", l.diffuse);
    run.uniform(n + "specular_color", l.specular);
    run.uniform(n + "spot_direction", l.direction);
    run.uniform(n + "attenuation_factors", l.attenuation);
    run.uniform(n + "spot_exponent", l.exponent);
    run.uniform(n + "spot_cutoff_angle", l.cutoff);
  }
  setMaterial(run, "u_material", s.material, true);
  for (int u = 0; u < 2; ++u) {
    const std::string k = "[" + std::to_string(u) + "]";
    run.uniform("u_enable_tex" + k, (s.tex[u]));
    run.uniform("u_enable_tex_matrix" + k, (s.texMatrix[u]));
    std::vector<double> m(&s.texMatrices[u][0][0], &s.texMatrices[u][0][0] + 16);
    run.uniform("u_tex_matrix" + k, m);
  }
  run.uniform("u_enable_fog", (s.fog));
  run.uniform("u_fog_mode", s.fogMode);
  run.uniform("u_fog_density", s.fogDensity);
  run.uniform("u_fog_start", s.fogStart);
  run.uniform("u_fog_end", s.fogEnd);
  run.uniform("u_enable_ucp", (s.ucp));
  run.uniform("u_ucp_eqn", s.ucpEquation);
  run.uniform("u_point_size", s.pointSize);
  run.uniform("u_point_attenuation", s.pointAttenuation);
  run.uniform("u_point_size_range", {s.pointRange.x, s.pointRange.y});
}

TEST_P(SeedShaders, FixedFunctionPipeline) {
  Random r(8);
  Comparison cmp;
  const int configs = 6;
  const size_t n = kVertices / configs;
  for (int config = 0; config < configs; ++config) {
    SCOPED_TRACE("configuration " + std::to_string(config));
    const FixedFunctionState s = randomState(r, config);
    ShaderRun run = shader("fixed_function.vert", n);
    setState(run, s);
    auto positions = generate<glm::vec4>(n, [&] { return r.position(); });
    auto colors = generate<glm::vec4>(n, [&] { return r.color(); });
    auto normals = generate<glm::vec3>(n, [&] { return r.unit(); });
    auto t0 = generate<glm::vec4>(n, [&] { return r.vec4(-1, 1); });
    auto t1 = generate<glm::vec4>(n, [&] { return r.vec4(-1, 1); });
    run.input("a_position", positions);
    run.input("a_color", colors);
    run.input("a_normal", normals);
    run.input("a_texcoord0", t0);
    run.input("a_texcoord1", t1);
    ASSERT_TRUE(run.run());
    for (size_t v = 0; v < n; ++v) {
      float margin = 1.0f;
      const FixedFunctionOut e = fixedFunction(s, positions[v], colors[v], normals[v], t0[v], t1[v], margin);
      if (margin < 1e-4f) {
        cmp.skip();
        continue;
      }
      cmp.check("v_front_color", v, run.vec4("v_front_color", v), e.color, kColor);
      cmp.check("v_texcoord[0]", v, run.vec4("v_texcoord", v, 0), e.tex[0], kUnit);
      cmp.check("v_texcoord[1]", v, run.vec4("v_texcoord", v, 1), e.tex[1], kUnit);
      cmp.check("v_fog_factor", v, 0, run.f("v_fog_factor", v), e.fog, kColor);
      cmp.check("v_ucp_factor", v, 0, run.f("v_ucp_factor", v), e.ucp, kPosition);
      cmp.check("gl_PointSize", v, 0, run.f("gl_PointSize", v), e.pointSize, kColor);
      cmp.check("gl_Position", v, run.vec4("gl_Position", v), e.position, kPosition);
    }
  }
  cmp.expectAllClose(kVertices);
}

}  // namespace
}  // namespace lanevm::test
