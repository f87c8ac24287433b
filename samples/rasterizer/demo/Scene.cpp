// The demo scene: geometry and textures generated here, the seed's vertex
// shaders from samples/shaders, the fragment shaders of this sample.
#include "Scene.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

namespace demo {

namespace {

std::vector<double> values(const float* p, size_t n) { return std::vector<double>(p, p + n); }
std::vector<double> values(const glm::mat4& m) { return values(glm::value_ptr(m), 16); }
std::vector<double> values(const glm::mat3& m) { return values(glm::value_ptr(m), 9); }
std::vector<double> values(const glm::vec3& v) { return values(glm::value_ptr(v), 3); }

// Positions (w = 1), normals and texture coordinates of a mesh, indexed.
struct Mesh {
  std::vector<float> positions, normals, texcoords;
  std::vector<uint16_t> indices;
  void vertex(glm::vec3 p, glm::vec3 n, glm::vec2 uv) {
    positions.insert(positions.end(), {p.x, p.y, p.z, 1.0f});
    normals.insert(normals.end(), {n.x, n.y, n.z});
    texcoords.insert(texcoords.end(), {uv.x, uv.y, 0.0f, 1.0f});
  }
  uint16_t count() const { return uint16_t(positions.size() / 4); }
};

Mesh sphere(float radius, int slices, int stacks) {
  Mesh m;
  for (int j = 0; j <= stacks; ++j)
    for (int i = 0; i <= slices; ++i) {
      const float u = float(i) / float(slices), v = float(j) / float(stacks);
      const float theta = u * 6.2831853f, phi = v * 3.14159265f;
      const glm::vec3 n(std::sin(phi) * std::cos(theta), std::cos(phi), std::sin(phi) * std::sin(theta));
      m.vertex(radius * n, n, {u, v});
    }
  for (int j = 0; j < stacks; ++j)
    for (int i = 0; i < slices; ++i) {
      const uint16_t a = uint16_t(j * (slices + 1) + i), b = uint16_t(a + slices + 1);
      m.indices.insert(m.indices.end(), {a, uint16_t(a + 1), b, uint16_t(a + 1), uint16_t(b + 1), b});
    }
  return m;
}

// A cube of side 2 about the origin, each face its own four vertices.
Mesh cube() {
  Mesh m;
  for (int axis = 0; axis < 3; ++axis)
    for (float sign : {1.0f, -1.0f}) {
      glm::vec3 n(0), u(0), v(0);
      n[axis] = sign;
      u[(axis + 1) % 3] = 1;
      v[(axis + 2) % 3] = 1;
      if (sign < 0) std::swap(u, v);
      const uint16_t first = m.count();
      m.vertex(n - u - v, n, {0, 0});
      m.vertex(n + u - v, n, {1, 0});
      m.vertex(n + u + v, n, {1, 1});
      m.vertex(n - u + v, n, {0, 1});
      m.indices.insert(m.indices.end(), {first, uint16_t(first + 1), uint16_t(first + 2), first, uint16_t(first + 2), uint16_t(first + 3)});
    }
  return m;
}

// A square grid in the plane y = 0, facing up, `size` across.
Mesh floorGrid(float size, int cells, float repeats) {
  Mesh m;
  for (int j = 0; j <= cells; ++j)
    for (int i = 0; i <= cells; ++i) {
      const float u = float(i) / float(cells), v = float(j) / float(cells);
      m.vertex({(u - 0.5f) * size, 0.0f, (0.5f - v) * size}, {0, 1, 0}, {u * repeats, v * repeats});
    }
  for (int j = 0; j < cells; ++j)
    for (int i = 0; i < cells; ++i) {
      const uint16_t a = uint16_t(j * (cells + 1) + i), b = uint16_t(a + cells + 1);
      m.indices.insert(m.indices.end(), {a, uint16_t(a + 1), uint16_t(b + 1), a, uint16_t(b + 1), b});
    }
  return m;
}

std::vector<uint8_t> checker(int size, int cells, glm::vec3 a, glm::vec3 b) {
  std::vector<uint8_t> rgba;
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const bool odd = ((x * cells / size) + (y * cells / size)) % 2;
      const glm::vec3 c = odd ? a : b;
      rgba.insert(rgba.end(), {uint8_t(c.r * 255), uint8_t(c.g * 255), uint8_t(c.b * 255), 255});
    }
  return rgba;
}

// Sky above, earth below, a warm horizon: each cube face by its direction.
std::vector<std::vector<uint8_t>> environment(int size) {
  std::vector<std::vector<uint8_t>> faces(6);
  const glm::vec3 axes[6][3] = {{{1, 0, 0}, {0, 0, -1}, {0, -1, 0}}, {{-1, 0, 0}, {0, 0, 1}, {0, -1, 0}},
                                {{0, 1, 0}, {1, 0, 0}, {0, 0, 1}},   {{0, -1, 0}, {1, 0, 0}, {0, 0, -1}},
                                {{0, 0, 1}, {1, 0, 0}, {0, -1, 0}},  {{0, 0, -1}, {-1, 0, 0}, {0, -1, 0}}};
  for (int f = 0; f < 6; ++f)
    for (int y = 0; y < size; ++y)
      for (int x = 0; x < size; ++x) {
        const float s = (float(x) + 0.5f) / float(size) * 2 - 1, t = (float(y) + 0.5f) / float(size) * 2 - 1;
        const glm::vec3 d = glm::normalize(axes[f][0] + s * axes[f][1] + t * axes[f][2]);
        const glm::vec3 sky = glm::mix(glm::vec3(0.95f, 0.7f, 0.45f), glm::vec3(0.25f, 0.45f, 0.9f), std::sqrt(std::max(d.y, 0.0f)));
        const glm::vec3 ground = glm::mix(glm::vec3(0.5f, 0.4f, 0.3f), glm::vec3(0.2f, 0.25f, 0.15f), std::sqrt(std::max(-d.y, 0.0f)));
        const glm::vec3 c = d.y >= 0 ? sky : ground;
        faces[size_t(f)].insert(faces[size_t(f)].end(), {uint8_t(c.r * 255), uint8_t(c.g * 255), uint8_t(c.b * 255), 255});
      }
  return faces;
}

struct Camera {
  glm::mat4 projection, view;
  int width, height;
};

void addMatrices(Draw& d, const Camera& cam, const glm::mat4& model) {
  const glm::mat4 modelview = cam.view * model;
  const glm::mat3 normal = glm::transpose(glm::inverse(glm::mat3(modelview)));
  d.uniforms.push_back({"u_mvp_matrix", values(cam.projection * modelview)});
  d.uniforms.push_back({"u_modelview_matrix", values(modelview)});
  d.uniforms.push_back({"u_normal_matrix", values(normal)});
  d.uniforms.push_back({"u_inv_modelview_matrix", values(normal)});
}

void addMesh(Draw& d, const Mesh& m) {
  d.attributes.push_back({"a_position", 4, m.positions});
  d.attributes.push_back({"a_normal", 3, m.normals});
  d.attributes.push_back({"a_texcoord0", 4, m.texcoords});
  d.indices = m.indices;
  d.count = m.indices.size();
}

void addMaterial(Draw& d, const std::string& name, glm::vec3 diffuse) {
  d.uniforms.push_back({name + ".ambient_color", {0.3, 0.3, 0.3, 1}});
  d.uniforms.push_back({name + ".diffuse_color", {diffuse.r, diffuse.g, diffuse.b, 1}});
  d.uniforms.push_back({name + ".specular_color", {0.6, 0.6, 0.6, 1}});
  d.uniforms.push_back({name + ".emissive_color", {0.02, 0.02, 0.02, 0}});
  d.uniforms.push_back({name + ".specular_exponent", {24}});
}

void addLightColors(Draw& d, const std::string& name) {
  d.uniforms.push_back({name + ".ambient_color", {0.15, 0.15, 0.18, 1}});
  d.uniforms.push_back({name + ".diffuse_color", {1.0, 0.95, 0.85, 1}});
  d.uniforms.push_back({name + ".specular_color", {1, 1, 1, 1}});
}

const float kFogColor[4] = {0.62f, 0.68f, 0.78f, 1.0f};

// The fixed-function shader as GLES 1.1 would set it: two lights (one
// directional, one point), colour material off, linear fog, texture unit 0
// with its matrix, the clip plane y >= -0.2 in eye space off, points sized
// by distance.
void addFixedFunction(Draw& d, const Camera& cam, glm::vec3 diffuse) {
  for (int i = 0; i < 8; ++i) {
    const std::string l = "u_lights[" + std::to_string(i) + "]";
    const glm::vec4 position = i == 0 ? cam.view * glm::vec4(0.4f, 1.0f, 0.6f, 0.0f) : cam.view * glm::vec4(-2, 2.5f, 2, 1);
    d.uniforms.push_back({l + ".position", values(glm::value_ptr(position), 4)});
    addLightColors(d, l);
    d.uniforms.push_back({l + ".spot_direction", {0, 0, -1}});
    d.uniforms.push_back({l + ".attenuation_factors", {1.0, 0.05, 0.02}});
    d.uniforms.push_back({l + ".spot_exponent", {0}});
    d.uniforms.push_back({l + ".spot_cutoff_angle", {180}});
  }
  d.uniforms.push_back({"u_light_enable", {1, 1, 0, 0, 0, 0, 0, 0}});
  addMaterial(d, "u_material", diffuse);
  d.uniforms.push_back({"u_light_model_ambient", {0.2, 0.2, 0.2, 1}});
  d.uniforms.push_back({"u_enable_lighting", {1}});
  d.uniforms.push_back({"u_enable_normalize", {1}});
  d.uniforms.push_back({"u_enable_fog", {1}});
  d.uniforms.push_back({"u_fog_mode", {0}});
  d.uniforms.push_back({"u_fog_start", {4}});
  d.uniforms.push_back({"u_fog_end", {16}});
  d.uniforms.push_back({"u_fog_color", values(kFogColor, 4)});
  d.uniforms.push_back({"u_enable_tex", {1, 0}});
  d.uniforms.push_back({"u_enable_tex_matrix", {1, 0}});
  std::vector<double> texMatrices = values(glm::scale(glm::mat4(1), glm::vec3(2, 2, 1)));
  const std::vector<double> identity = values(glm::mat4(1));
  texMatrices.insert(texMatrices.end(), identity.begin(), identity.end());
  d.uniforms.push_back({"u_tex_matrix", texMatrices});
  d.uniforms.push_back({"u_enable_ucp", {0}});
  d.uniforms.push_back({"u_ucp_eqn", {0, 1, 0, 0.2}});
  d.uniforms.push_back({"u_point_size", {14}});
  d.uniforms.push_back({"u_point_attenuation", {0.2, 0.15, 0.0}});
  d.uniforms.push_back({"u_point_size_range", {1, 64}});
}

raster::RenderState opaque(bool cull) {
  raster::RenderState s;
  s.depthTest = true;
  s.depthFunc = raster::CompareFunc::Less;
  s.cull = cull;
  return s;
}

// The figure: spot-lit, textured and fogged per fragment (skinned.frag), a tube of 4 bones standing on the floor, each bending about z
// at its base a little more than the one below it. Each vertex follows the
// two bones nearest to it, blended by height.
Draw skinnedFigure(const Camera& cam, glm::vec3 at) {
  constexpr int kBones = 4, kRings = 24, kSides = 20;
  constexpr float kHeight = 2.0f, kRadius = 0.28f, kBone = kHeight / kBones;
  Draw d;
  d.name = "skinned, spot-lit, textured, fogged figure (skinning.vert)";
  std::vector<float> positions, normals, indices4, weights4;
  std::vector<uint16_t> triangles;
  for (int r = 0; r <= kRings; ++r) {
    const float y = kHeight * float(r) / float(kRings);
    const float bone = std::min(y / kBone, float(kBones) - 0.001f);
    const int b0 = std::max(0, int(std::floor(bone - 0.5f)));
    const int b1 = std::min(b0 + 1, kBones - 1);
    const float t = std::clamp(bone - 0.5f - float(b0), 0.0f, 1.0f);
    const float radius = kRadius * (1.0f - 0.35f * y / kHeight) * (r == kRings ? 0.05f : 1.0f);
    for (int s = 0; s <= kSides; ++s) {
      const float a = 6.2831853f * float(s) / float(kSides);
      positions.insert(positions.end(), {radius * std::cos(a), y, radius * std::sin(a), 1.0f});
      normals.insert(normals.end(), {std::cos(a), 0.25f, std::sin(a)});
      indices4.insert(indices4.end(), {float(b0), float(b1), 0, 0});
      weights4.insert(weights4.end(), {1 - t, t, 0, 0});
    }
  }
  for (int r = 0; r < kRings; ++r)
    for (int s = 0; s < kSides; ++s) {
      const uint16_t a = uint16_t(r * (kSides + 1) + s), b = uint16_t(a + kSides + 1);
      triangles.insert(triangles.end(), {a, b, uint16_t(a + 1), uint16_t(a + 1), b, uint16_t(b + 1)});
    }
  // Bone b's matrix: its parent's, then a bend at its joint.
  std::vector<double> palette;
  glm::mat4 pose(1);
  for (int b = 0; b < 32; ++b) {
    if (b < kBones) {
      const glm::vec3 joint(0, kBone * float(b), 0);
      pose = pose * glm::translate(glm::mat4(1), joint) * glm::rotate(glm::mat4(1), 0.22f + 0.08f * float(b), glm::vec3(0, 0, 1)) *
             glm::translate(glm::mat4(1), -joint);
    }
    const glm::mat4 rows = glm::transpose(b < kBones ? pose : glm::mat4(1));
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c) palette.push_back(rows[r][c]);
  }
  d.attributes = {{"a_position", 4, positions}, {"a_normal", 3, normals}, {"a_matrix_indices", 4, indices4},
                  {"a_matrix_weights", 4, weights4}};
  d.indices = triangles;
  d.count = triangles.size();
  const glm::mat4 model = glm::translate(glm::mat4(1), at);
  d.uniforms.push_back({"u_mvp_matrix", values(cam.projection * cam.view * model)});
  d.uniforms.push_back({"matrix_palette", palette});
  // For skinned.frag: the eye-space position from gl_FragCoord, and a spot
  // light above the figure. The skinned normal is in model space; the
  // figure is only translated, so the view's rotation takes it to eye space.
  d.uniforms.push_back({"u_inverse_projection", values(glm::inverse(cam.projection))});
  d.uniforms.push_back({"u_viewport", {0, 0, double(cam.width), double(cam.height)}});
  d.uniforms.push_back({"u_depth_range", {0, 1}});
  d.uniforms.push_back({"u_normal_matrix", values(glm::mat3(cam.view))});
  const glm::vec4 light = cam.view * glm::vec4(at + glm::vec3(1.2f, 3.2f, 1.6f), 1.0f);
  d.uniforms.push_back({"u_light_position", values(glm::value_ptr(light), 4)});
  d.uniforms.push_back({"u_spot_direction", values(glm::normalize(glm::mat3(cam.view) * -glm::vec3(1.2f, 2.6f, 1.6f)))});
  d.uniforms.push_back({"u_spot_cutoff", {35}});
  d.uniforms.push_back({"u_spot_exponent", {4}});
  d.uniforms.push_back({"u_attenuation", {0.5, 0.05, 0.02}});
  d.uniforms.push_back({"u_ambient", {0.25, 0.22, 0.2, 1}});
  d.uniforms.push_back({"u_diffuse", {1.0, 0.95, 0.85, 1}});
  d.uniforms.push_back({"u_fog_color", values(kFogColor, 4)});
  d.uniforms.push_back({"u_fog_range", {0.96, 1.0}});
  d.samplers = {{"s_texture", 3}};
  d.state = opaque(false);
  return d;
}

}  // namespace

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

Scene makeDemoScene(int width, int height, const std::string& samples) {
  Scene scene;
  scene.width = width;
  scene.height = height;
  std::copy(kFogColor, kFogColor + 4, scene.clear);
  auto program = [&](const std::string& vertex, const std::string& fragment) {
    scene.programs.push_back({vertex, fragment, readFile(samples + "/shaders/" + vertex),
                              readFile(samples + "/rasterizer/shaders/" + fragment)});
    return scene.programs.size() - 1;
  };
  const size_t skinning = program("skinning.vert", "skinned.frag");
  const size_t spot = program("spot_light.vert", "vertex_color.frag");
  const size_t fixed = program("fixed_function.vert", "fixed_function.frag");
  const size_t envmap = program("cube_map_texgen.vert", "environment_map.frag");
  const size_t directional = program("directional_light.vert", "vertex_color.frag");
  const size_t textured = program("texture_enable.vert", "grid_texture.frag");
  const size_t lines = program("transform.vert", "vertex_color.frag");
  const size_t points = program("fixed_function.vert", "point_sprite.frag");

  Texture checkerTexture;
  checkerTexture.size = 64;
  checkerTexture.faces = {checker(64, 8, {0.95f, 0.95f, 0.9f}, {0.3f, 0.45f, 0.7f})};
  checkerTexture.mipmap = true;
  checkerTexture.minFilter = 0x2703;  // LINEAR_MIPMAP_LINEAR
  Texture crate = checkerTexture;
  crate.faces = {checker(64, 4, {0.9f, 0.75f, 0.45f}, {0.6f, 0.4f, 0.2f})};
  Texture sky;
  sky.cube = true;
  sky.size = 32;
  sky.faces = environment(32);
  Texture stripes = checkerTexture;  // the figure's: bands around it
  stripes.faces = {checker(64, 2, {0.95f, 0.55f, 0.4f}, {0.75f, 0.3f, 0.25f})};
  scene.textures = {checkerTexture, crate, sky, stripes};

  Camera cam;
  cam.width = width;
  cam.height = height;
  cam.projection = glm::perspective(glm::radians(45.0f), float(width) / float(height), 0.5f, 40.0f);
  cam.view = glm::lookAt(glm::vec3(0, 2.6f, 7.5f), glm::vec3(0, 0.9f, 0), glm::vec3(0, 1, 0));

  {  // The floor, lit by a spot light from above.
    Draw d;
    d.name = "spot-lit floor (spot_light.vert)";
    d.program = spot;
    addMesh(d, floorGrid(14, 40, 1));
    addMatrices(d, cam, glm::mat4(1));
    const glm::vec4 light = cam.view * glm::vec4(0.5f, 4.5f, 1.0f, 1.0f);
    d.uniforms.push_back({"light.position", values(glm::value_ptr(light), 4)});
    const glm::vec3 down = glm::normalize(glm::mat3(cam.view) * glm::vec3(-0.1f, -1, -0.15f));
    d.uniforms.push_back({"light.spot_direction", values(down)});
    d.uniforms.push_back({"light.attenuation_factors", {0.6, 0.05, 0.01}});
    d.uniforms.push_back({"light.compute_distance_attenuation", {1}});
    d.uniforms.push_back({"light.spot_exponent", {6}});
    d.uniforms.push_back({"light.spot_cutoff_angle", {50}});
    addLightColors(d, "light");
    addMaterial(d, "material", {0.8f, 0.8f, 0.7f});
    d.state = opaque(true);
    scene.draws.push_back(d);
  }
  {
    Draw d = skinnedFigure(cam, {-0.4f, 0, 0.2f});
    d.program = skinning;
    scene.draws.push_back(d);
  }
  for (int i = 0; i < 2; ++i) {  // Crates, textured and fogged by the fixed-function pipeline.
    Draw d;
    d.name = "textured, fogged crate (fixed_function.vert)";
    d.program = fixed;
    addMesh(d, cube());
    const glm::mat4 model = glm::rotate(glm::scale(glm::translate(glm::mat4(1), glm::vec3(2.4f - 6.5f * i, 0.55f, -1.5f - 4.0f * i)),
                                                   glm::vec3(0.55f)),
                                        0.5f + 0.4f * i, glm::vec3(0, 1, 0));
    addMatrices(d, cam, model);
    addFixedFunction(d, cam, {0.9f, 0.9f, 0.9f});
    d.samplers = {{"s_texture0", 1}};
    d.state = opaque(true);
    scene.draws.push_back(d);
  }
  {  // The environment-mapped sphere.
    Draw d;
    d.name = "environment-mapped sphere (cube_map_texgen.vert)";
    d.program = envmap;
    addMesh(d, sphere(0.75f, 40, 24));
    addMatrices(d, cam, glm::translate(glm::mat4(1), glm::vec3(1.3f, 0.75f, 0.6f)));
    d.samplers = {{"s_environment", 2}};
    d.state = opaque(true);
    scene.draws.push_back(d);
  }
  {  // A sphere in directional light.
    Draw d;
    d.name = "sphere in directional light (directional_light.vert)";
    d.program = directional;
    addMesh(d, sphere(0.45f, 32, 18));
    addMatrices(d, cam, glm::translate(glm::mat4(1), glm::vec3(-2.2f, 0.45f, 1.4f)));
    const glm::vec3 toLight = glm::normalize(glm::mat3(cam.view) * glm::vec3(0.6f, 0.9f, 0.5f));
    d.uniforms.push_back({"light.direction", values(toLight)});
    d.uniforms.push_back({"light.halfplane", values(glm::normalize(toLight + glm::vec3(0, 0, 1)))});
    addLightColors(d, "light");
    addMaterial(d, "material", {0.3f, 0.75f, 0.35f});
    d.state = opaque(true);
    scene.draws.push_back(d);
  }
  {  // A receding, mipmapped billboard with grid lines from derivatives, blended over what is behind.
    Draw d;
    d.name = "mipmapped billboard with fwidth grid (texture_enable.vert)";
    d.program = textured;
    Mesh quad;
    for (glm::vec2 c : {glm::vec2(0, 0), glm::vec2(1, 0), glm::vec2(1, 1), glm::vec2(0, 1)})
      quad.vertex({c.x * 9 - 4.5f, 0.9f + c.y * 2.2f, -6.5f - c.y * 2.0f}, {0, 0, 1}, {c.x * 6, c.y * 2});
    quad.indices = {0, 1, 2, 0, 2, 3};
    d.attributes = {{"a_position", 4, quad.positions}, {"a_texcoord0", 4, quad.texcoords}};
    d.indices = quad.indices;
    d.count = 6;
    const glm::mat4 model(1);
    d.uniforms.push_back({"u_mvp_matrix", values(cam.projection * cam.view * model)});
    d.uniforms.push_back({"tex_matrix", std::vector<double>(32, 0)});
    d.uniforms.push_back({"enable_tex", {1, 0}});
    d.uniforms.push_back({"enable_tex_matrix", {0, 0}});
    d.samplers = {{"s_texture0", 0}};
    d.state = opaque(false);
    scene.draws.push_back(d);
  }
  {  // A ring of lines around the figure: a line loop.
    Draw d;
    d.name = "lines (transform.vert)";
    d.program = lines;
    std::vector<float> position, color;
    for (int i = 0; i < 48; ++i) {
      const float a = 6.2831853f * float(i) / 48.0f;
      position.insert(position.end(), {-0.4f + 1.1f * std::cos(a), 0.02f, 0.2f + 1.1f * std::sin(a), 1.0f});
      color.insert(color.end(), {1.0f, 0.9f, 0.3f, 1.0f});
    }
    d.attributes = {{"a_position", 4, position}, {"a_color", 4, color}};
    d.mode = raster::Primitive::LineLoop;
    d.count = 48;
    d.uniforms.push_back({"u_mvp_matrix", values(cam.projection * cam.view)});
    d.state = opaque(false);
    scene.draws.push_back(d);
  }
  {  // Point sprites in an arc above the scene, sized by the fixed-function point attenuation.
    Draw d;
    d.name = "point sprites (fixed_function.vert)";
    d.program = points;
    std::vector<float> position, normal;
    for (int i = 0; i < 24; ++i) {
      const float a = 3.14159265f * float(i) / 23.0f;
      position.insert(position.end(), {3.2f * std::cos(a), 2.6f + 0.9f * std::sin(a), -2.5f + 2.0f * std::sin(a * 3.0f), 1.0f});
      normal.insert(normal.end(), {0.0f, 0.0f, 1.0f});
    }
    d.attributes = {{"a_position", 4, position}, {"a_normal", 3, normal}};
    d.mode = raster::Primitive::Points;
    d.count = 24;
    addMatrices(d, cam, glm::mat4(1));
    addFixedFunction(d, cam, {1.0f, 0.8f, 0.3f});
    d.state = opaque(false);
    scene.draws.push_back(d);
  }
  return scene;
}

}  // namespace demo
