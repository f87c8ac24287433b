#include "bench/Scenes.h"

#include <map>
#include <random>
#include <stdexcept>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

namespace lanevm::bench {

namespace {

template <typename T>
std::vector<double> values(const T& v) {
  const float* p = glm::value_ptr(v);
  return std::vector<double>(p, p + sizeof(T) / sizeof(float));
}

struct Camera {
  glm::mat4 modelview, mvp;
  glm::mat3 normal;  // inverse transpose of the modelview's upper 3x3
};

Camera camera() {
  const glm::mat4 view = glm::lookAt(glm::vec3(0, 1, 4), glm::vec3(0), glm::vec3(0, 1, 0));
  const glm::mat4 model = glm::rotate(glm::mat4(1), 0.6f, glm::normalize(glm::vec3(1, 2, 0.5f)));
  const glm::mat4 projection = glm::perspective(glm::radians(60.0f), 4.0f / 3.0f, 0.1f, 100.0f);
  Camera c;
  c.modelview = view * model;
  c.mvp = projection * c.modelview;
  c.normal = glm::transpose(glm::inverse(glm::mat3(c.modelview)));
  return c;
}

// Positions on the unit sphere with their normals, and a colour and two
// texture coordinates derived from them.
struct Vertices {
  std::vector<float> position, normal, color, texcoord0, texcoord1;
};

Vertices sphere(size_t count, std::mt19937& gen) {
  std::normal_distribution<float> n(0, 1);
  Vertices v;
  for (size_t i = 0; i < count; ++i) {
    glm::vec3 d(n(gen), n(gen), n(gen));
    d = glm::length(d) > 1e-6f ? glm::normalize(d) : glm::vec3(0, 0, 1);
    v.position.insert(v.position.end(), {d.x, d.y, d.z, 1.0f});
    v.normal.insert(v.normal.end(), {d.x, d.y, d.z});
    v.color.insert(v.color.end(), {0.5f + 0.5f * d.x, 0.5f + 0.5f * d.y, 0.5f + 0.5f * d.z, 1.0f});
    v.texcoord0.insert(v.texcoord0.end(), {0.5f + 0.5f * d.x, 0.5f + 0.5f * d.y, 0, 1});
    v.texcoord1.insert(v.texcoord1.end(), {d.z, d.x, 0, 1});
  }
  return v;
}

void addCamera(Scene& s, const Camera& c, bool modelview, bool normal) {
  s.uniforms.push_back({"u_mvp_matrix", values(c.mvp)});
  if (modelview) s.uniforms.push_back({"u_modelview_matrix", values(c.modelview)});
  if (normal) s.uniforms.push_back({"u_normal_matrix", values(c.normal)});
}

void addMaterial(Scene& s, const std::string& name) {
  s.uniforms.push_back({name + ".ambient_color", {0.2, 0.2, 0.2, 1}});
  s.uniforms.push_back({name + ".diffuse_color", {0.8, 0.6, 0.4, 1}});
  s.uniforms.push_back({name + ".specular_color", {0.5, 0.5, 0.5, 1}});
  s.uniforms.push_back({name + ".specular_exponent", {16}});
}

void addLightColors(Scene& s, const std::string& name) {
  s.uniforms.push_back({name + ".ambient_color", {0.1, 0.1, 0.1, 1}});
  s.uniforms.push_back({name + ".diffuse_color", {0.9, 0.9, 0.8, 1}});
  s.uniforms.push_back({name + ".specular_color", {1, 1, 1, 1}});
}

// Bone b rotates about a fixed axis by an angle that grows with b, then moves.
std::vector<double> bonePalette(int bones) {
  std::vector<double> rows;
  for (int b = 0; b < bones; ++b) {
    glm::mat4 m = glm::translate(glm::mat4(1), glm::vec3(0.01f * b, -0.02f * b, 0.03f));
    m = glm::rotate(m, 0.05f * b, glm::normalize(glm::vec3(1, 1 + b % 3, 2)));
    const glm::mat4 t = glm::transpose(m);  // its rows
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c) rows.push_back(t[r][c]);
  }
  return rows;
}

}  // namespace

const std::vector<std::string>& seedVertexShaders() {
  static const std::vector<std::string> names = {
      "transform.vert",    "directional_light.vert", "spot_light.vert",          "cube_map_texgen.vert",
      "skinning.vert",     "texture_enable.vert",    "texture_enable_const.vert", "fixed_function.vert"};
  return names;
}

Scene makeScene(const std::string& shader, size_t count) {
  std::mt19937 gen(2026);
  const Camera cam = camera();
  Vertices v = sphere(count, gen);
  Scene s{shader, {}, {}, {}, count};
  auto attribute = [&](const char* name, int components, std::vector<float>& data) {
    s.attributes.push_back({name, components, std::move(data)});
  };
  attribute("a_position", 4, v.position);
  if (shader == "transform.vert") {
    addCamera(s, cam, false, false);
    attribute("a_color", 4, v.color);
  } else if (shader == "directional_light.vert") {
    addCamera(s, cam, false, true);
    const glm::vec3 dir = glm::normalize(glm::vec3(0.3f, 0.8f, 0.5f));
    s.uniforms.push_back({"light.direction", values(dir)});
    s.uniforms.push_back({"light.halfplane", values(glm::normalize(dir + glm::vec3(0, 0, 1)))});
    addLightColors(s, "light");
    addMaterial(s, "material");
    attribute("a_normal", 3, v.normal);
  } else if (shader == "spot_light.vert") {
    addCamera(s, cam, true, true);
    const glm::vec4 position(1.5f, 2.0f, -2.0f, 1.0f);  // eye space, above the sphere at (0, 0, -4)
    s.uniforms.push_back({"light.position", values(position)});
    s.uniforms.push_back(
        {"light.spot_direction", values(glm::normalize(glm::vec3(0, 0, -4) - glm::vec3(position)))});
    s.uniforms.push_back({"light.attenuation_factors", {1.0, 0.05, 0.01}});
    s.uniforms.push_back({"light.compute_distance_attenuation", {1}});
    s.uniforms.push_back({"light.spot_exponent", {8}});
    s.uniforms.push_back({"light.spot_cutoff_angle", {25}});
    addLightColors(s, "light");
    addMaterial(s, "material");
    attribute("a_normal", 3, v.normal);
  } else if (shader == "cube_map_texgen.vert") {
    addCamera(s, cam, true, true);
    attribute("a_normal", 3, v.normal);
  } else if (shader == "skinning.vert") {
    constexpr int kBones = 32;
    s.uniforms.push_back({"u_mvp_matrix", values(cam.mvp)});
    s.uniforms.push_back({"matrix_palette", bonePalette(kBones)});
    std::uniform_int_distribution<int> bone(0, kBones - 1);
    std::uniform_real_distribution<float> weight(0.05f, 1.0f);
    std::vector<float> indices, weights;
    for (size_t i = 0; i < count; ++i) {
      float w[4], sum = 0;
      for (float& x : w) sum += x = weight(gen);
      for (int k = 0; k < 4; ++k) {
        indices.push_back(float(bone(gen)));
        weights.push_back(w[k] / sum);
      }
    }
    attribute("a_normal", 3, v.normal);
    attribute("a_matrix_indices", 4, indices);
    attribute("a_matrix_weights", 4, weights);
  } else if (shader == "texture_enable.vert" || shader == "texture_enable_const.vert") {
    // Both units on, the first through its matrix: every branch is taken.
    s.uniforms.push_back({"u_mvp_matrix", values(cam.mvp)});
    const glm::mat4 t0 = glm::scale(glm::translate(glm::mat4(1), glm::vec3(0.5f, 0.5f, 0)), glm::vec3(2, 2, 1));
    std::vector<double> tex = values(t0), identity = values(glm::mat4(1));
    tex.insert(tex.end(), identity.begin(), identity.end());
    s.uniforms.push_back({"tex_matrix", tex});
    s.uniforms.push_back({"enable_tex", {1, 1}});
    s.uniforms.push_back({"enable_tex_matrix", {1, 0}});
    attribute("a_texcoord0", 4, v.texcoord0);
    attribute("a_texcoord1", 4, v.texcoord1);
  } else if (shader == "fixed_function.vert") {
    // GLES 1.1 with 8 lights on: 3 directional, 3 point and 2 spot lights,
    // normalize, linear fog, both texture units (one with its matrix), a
    // user clip plane and point attenuation.
    addCamera(s, cam, true, false);
    s.uniforms.push_back({"u_inv_modelview_matrix", values(cam.normal)});
    for (int i = 0; i < 8; ++i) {
      const std::string l = "u_lights[" + std::to_string(i) + "]";
      const float a = 0.8f * float(i);
      const bool directional = i < 3, spot = i >= 6;
      const glm::vec3 p(2.5f * std::cos(a), 1.5f + 0.2f * float(i), -4.0f + 2.5f * std::sin(a));
      s.uniforms.push_back({l + ".position", directional ? std::vector<double>{std::cos(a), 0.7, std::sin(a), 0}
                                                          : std::vector<double>{p.x, p.y, p.z, 1}});
      addLightColors(s, l);
      s.uniforms.push_back({l + ".spot_direction", values(glm::normalize(glm::vec3(0, 0, -4) - p))});
      s.uniforms.push_back({l + ".attenuation_factors", {1.0, 0.05, 0.01}});
      s.uniforms.push_back({l + ".spot_exponent", {spot ? 8.0 : 0.0}});
      s.uniforms.push_back({l + ".spot_cutoff_angle", {spot ? 30.0 : 180.0}});
    }
    addMaterial(s, "u_material");
    s.uniforms.push_back({"u_material.emissive_color", {0.05, 0.05, 0.05, 0}});
    s.uniforms.push_back({"u_light_model_ambient", {0.2, 0.2, 0.2, 1}});
    s.uniforms.push_back({"u_enable_lighting", {1}});
    s.uniforms.push_back({"u_enable_normalize", {1}});
    s.uniforms.push_back({"u_light_enable", std::vector<double>(8, 1)});
    s.uniforms.push_back({"u_enable_fog", {1}});
    s.uniforms.push_back({"u_fog_mode", {0}});
    s.uniforms.push_back({"u_fog_start", {2}});
    s.uniforms.push_back({"u_fog_end", {8}});
    s.uniforms.push_back({"u_fog_density", {0.2}});
    s.uniforms.push_back({"u_enable_tex", {1, 1}});
    s.uniforms.push_back({"u_enable_tex_matrix", {1, 0}});
    std::vector<double> tex = values(glm::scale(glm::mat4(1), glm::vec3(2, 2, 1))), identity = values(glm::mat4(1));
    tex.insert(tex.end(), identity.begin(), identity.end());
    s.uniforms.push_back({"u_tex_matrix", tex});
    s.uniforms.push_back({"u_enable_ucp", {1}});
    s.uniforms.push_back({"u_ucp_eqn", {0, 1, 0, 0.5}});
    s.uniforms.push_back({"u_point_attenuation", {1, 0.1, 0.01}});
    s.uniforms.push_back({"u_point_size", {4}});
    s.uniforms.push_back({"u_point_size_range", {1, 64}});
    attribute("a_normal", 3, v.normal);
    attribute("a_color", 4, v.color);
    attribute("a_texcoord0", 4, v.texcoord0);
    attribute("a_texcoord1", 4, v.texcoord1);
  } else {
    throw std::invalid_argument("no benchmark scene for " + shader);
  }
  return s;
}

namespace {

// Both sides of the branch do comparable work: transcendentals and arithmetic.
const char* const kThen = "v_color = vec4(sin(p.x) * cos(p.y), exp2(p.z * 0.5), sqrt(abs(p.w)) + p.x, 1.0);";
const char* const kElse = "v_color = vec4(cos(p.x) * sin(p.z), exp2(p.y * 0.5), sqrt(abs(p.x)) + p.w, 0.5);";

const std::map<std::string, std::string>& divergenceBodies() {
  static const std::map<std::string, std::string> bodies = {
      {"uniform", std::string("if (u_take) { ") + kThen + " } else { " + kElse + " }"},
      {"branch", std::string("if (a_select > 0.5) { ") + kThen + " } else { " + kElse + " }"},
      {"then", kThen},
      {"else", kElse},
      {"loop_constant", "v_color = vec4(0.0); for (int i = 0; i < 100; i++) { v_color += p * 0.01; }"},
      {"loop_uniform", "v_color = vec4(0.0); for (int i = 0; i < u_n; i++) { v_color += p * 0.01; }"},
      {"loop_vertex", "v_color = vec4(0.0); for (int i = 0; i < 200; i++) { if (float(i) >= a_n) break; "
                      "v_color += p * 0.01; }"},
  };
  return bodies;
}

}  // namespace

const std::vector<std::string>& divergenceVariants() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& [name, body] : divergenceBodies()) n.push_back(name);
    return n;
  }();
  return names;
}

Scene makeDivergenceScene(const std::string& variant, double mixedFraction, size_t count) {
  const auto body = divergenceBodies().find(variant);
  if (body == divergenceBodies().end()) throw std::invalid_argument("no divergence variant " + variant);
  const auto uses = [&](const char* name) { return body->second.find(name) != std::string::npos; };
  Scene s{"divergence:" + variant,
          "#version 300 es\nuniform bool u_take;\nuniform int u_n;\nin vec4 a_position;\nin float a_select;\n"
          "in float a_n;\nout vec4 v_color;\nvoid main() {\n  vec4 p = a_position;\n  " +
              body->second + "\n  gl_Position = p;\n}\n",
          {}, {}, count};
  if (uses("u_take")) s.uniforms.push_back({"u_take", {1}});
  if (uses("u_n")) s.uniforms.push_back({"u_n", {100}});
  std::mt19937 gen(7);
  std::uniform_real_distribution<float> d(-1, 1);
  AttributeStream position{"a_position", 4, {}}, select{"a_select", 1, {}}, trips{"a_n", 1, {}};
  for (size_t v = 0; v < count; ++v) {
    for (int c = 0; c < 4; ++c) position.data.push_back(d(gen));
    const size_t block = v / 32;
    const bool mixed = double(block % 64) < mixedFraction * 64.0;
    select.data.push_back(mixed ? float(gen() & 1) : float(block & 1));
    trips.data.push_back(float(gen() % 200));  // 100 on average
  }
  s.attributes.push_back(std::move(position));
  if (uses("a_select")) s.attributes.push_back(std::move(select));
  if (uses("a_n")) s.attributes.push_back(std::move(trips));
  return s;
}

}  // namespace lanevm::bench
