#include "bench/FragmentScenes.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace lanevm::bench {

namespace {

std::string readShader(const std::string& name) {
  std::ifstream in(std::string(LANEVM_SOURCE_DIR) + "/samples/rasterizer/shaders/" + name);
  if (!in) throw std::runtime_error("cannot read samples/rasterizer/shaders/" + name);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The vertex shaders: each varying a function of the corner's position on
// the screen, p, from (-1, -1) to (1, 1) across the viewport.
const char* const kFixedFunctionVertex = R"(attribute vec4 a_position;
varying vec4 v_front_color;
varying vec4 v_texcoord[2];
varying float v_fog_factor;
varying float v_ucp_factor;
void main() {
  gl_Position = a_position;
  vec2 p = a_position.xy / a_position.w;
  v_front_color = vec4(0.6 + 0.3 * p.x, 0.5 + 0.4 * p.y, 0.8, 1.0);
  v_texcoord[0] = vec4(p * 2.0, 0.0, 1.0);
  v_texcoord[1] = vec4(0.0);
  v_fog_factor = 0.5 + 0.25 * p.y;
  v_ucp_factor = 1.0;
}
)";
const char* const kEnvironmentVertex = R"(attribute vec4 a_position;
varying vec3 v_texcoord;
void main() {
  gl_Position = a_position;
  vec2 p = a_position.xy / a_position.w;
  v_texcoord = vec3(p.x, p.y, 1.0 - 0.5 * p.x);
}
)";
const char* const kGridVertex = R"(attribute vec4 a_position;
varying vec4 v_texcoord[2];
void main() {
  gl_Position = a_position;
  vec2 p = a_position.xy / a_position.w;
  v_texcoord[0] = vec4(p * 3.0, 0.0, 1.0);
  v_texcoord[1] = vec4(0.0);
}
)";
const char* const kVertexColorVertex = R"(attribute vec4 a_position;
varying vec4 v_color;
void main() {
  gl_Position = a_position;
  vec2 p = a_position.xy / a_position.w;
  v_color = vec4(p * 0.5 + 0.5, 0.5, 1.0);
}
)";

// A 256-texel checker of two tints with a gradient, and a cube map whose
// faces are each a gradient of their own colour.
FragmentTexture checker() {
  FragmentTexture t{"s_texture0", false, 256, {{}}, true};
  for (uint32_t y = 0; y < t.size; ++y)
    for (uint32_t x = 0; x < t.size; ++x) {
      const bool dark = ((x / 32) + (y / 32)) % 2;
      t.faces[0].insert(t.faces[0].end(), {uint8_t(dark ? 60 + x / 4 : 220), uint8_t(dark ? 80 : 200 - y / 4),
                                           uint8_t(dark ? 120 : 160), 255});
    }
  return t;
}
FragmentTexture environment() {
  FragmentTexture t{"s_environment", true, 128, std::vector<std::vector<uint8_t>>(6), false};
  for (uint32_t f = 0; f < 6; ++f)
    for (uint32_t y = 0; y < t.size; ++y)
      for (uint32_t x = 0; x < t.size; ++x)
        t.faces[f].insert(t.faces[f].end(), {uint8_t(40 * f + x / 2), uint8_t(255 - 40 * f), uint8_t(y * 2), 255});
  return t;
}

// The plane through three values at three window positions, from the first.
lvm_plane planeThrough(const double x[3], const double y[3], const double v[3]) {
  const double ex1 = x[1] - x[0], ey1 = y[1] - y[0], ex2 = x[2] - x[0], ey2 = y[2] - y[0];
  const double det = ex1 * ey2 - ex2 * ey1;
  const double dv1 = v[1] - v[0], dv2 = v[2] - v[0];
  return {float(v[0]), float((dv1 * ey2 - dv2 * ey1) / det), float((dv2 * ex1 - dv1 * ex2) / det)};
}

float at(const lvm_plane& p, float x, float y, const lvm_primitive& prim) {
  return (p.a0 + p.dadx * (x - prim.origin_x)) + p.dady * (y - prim.origin_y);
}

}  // namespace

// Corners at w = 1, 2 and 1.5, so that interpolation is perspective-correct
// work; in window space the triangle covers (-1, -1) to (3, 3).
const float kFullScreenTriangle[3][4] = {{-1, -1, 0, 1}, {6, -2, 0, 2}, {-1.5f, 4.5f, 0, 1.5f}};

const std::vector<FragmentScene>& fragmentScenes() {
  static const std::vector<FragmentScene> scenes = [] {
    std::vector<FragmentScene> s;
    s.push_back({"fixed_function.frag", kFixedFunctionVertex, readShader("fixed_function.frag"),
                 {{"u_fog_color", {0.5, 0.6, 0.7, 1.0}}}, {checker()}});
    s.push_back({"environment_map.frag", kEnvironmentVertex, readShader("environment_map.frag"), {}, {environment()}});
    s.push_back({"grid_texture.frag", kGridVertex, readShader("grid_texture.frag"), {}, {checker()}});
    s.push_back({"vertex_color.frag", kVertexColorVertex, readShader("vertex_color.frag"), {}, {}});
    return s;
  }();
  return scenes;
}

std::unique_ptr<FragmentDraw> prepareFragmentDraw(const FragmentScene& scene, const char* backend) {
  auto d = std::make_unique<FragmentDraw>();
  try {
    d->context.emplace(1, backend);
  } catch (const Error&) {
    return nullptr;
  }
  d->program.emplace(*d->context, Shader::glsl(scene.vertexSource, "fragment-bench.vert"),
                     Shader::glsl(scene.fragmentSource, scene.name));
  d->state.emplace(*d->program);
  State& state = *d->state;
  for (const UniformSetting& u : scene.uniforms) state.set(u.name.c_str(), u.values.data(), u.values.size());
  for (uint32_t unit = 0; unit < scene.textures.size(); ++unit) {
    const FragmentTexture& t = scene.textures[unit];
    Texture& texture = d->textures.emplace_back(*d->context, t.cube ? LVM_TEXTURE_CUBE_MAP : LVM_TEXTURE_2D);
    for (uint32_t f = 0; f < t.faces.size(); ++f)
      texture.image(t.cube ? lvm_face(LVM_FACE_POSITIVE_X + f) : LVM_FACE_2D, 0, LVM_RGBA8, t.size, t.size,
                    t.faces[f].data(), t.faces[f].size());
    texture.parameter(LVM_TEXTURE_MIN_FILTER, t.mipmapped ? LVM_LINEAR_MIPMAP_LINEAR : LVM_LINEAR);
    texture.parameter(LVM_TEXTURE_WRAP_S, LVM_REPEAT);
    if (t.mipmapped) texture.generateMipmap();
    state.set(t.sampler.c_str(), {double(unit)});
    state.bindTexture(unit, texture);
  }

  // The vertex stage on the three corners, for the setup.
  const uint32_t vertexFloats = 4 * 3;
  std::vector<float> corners(&kFullScreenTriangle[0][0], &kFullScreenTriangle[0][0] + vertexFloats);
  state.input(LVM_STAGE_VERTEX, "a_position", corners.data(), corners.size() * 4);
  std::vector<std::vector<float>> outputs;
  for (const auto& o : d->program->outputs(LVM_STAGE_VERTEX)) {
    auto& values = outputs.emplace_back(3 * lvm_type_components(o.type) * std::max(1u, o.array_size));
    state.output(LVM_STAGE_VERTEX, o.location, values.data(), 0, values.size() * 4);
  }
  state.draw(LVM_STAGE_VERTEX, 0, 3);
  const auto vertexOutputs = d->program->outputs(LVM_STAGE_VERTEX);
  auto output = [&](const std::string& name) -> const std::vector<float>& {
    for (size_t k = 0; k < vertexOutputs.size(); ++k)
      if (vertexOutputs[k].name == name) return outputs[k];
    throw std::runtime_error("the vertex shader writes no " + name);
  };

  // Window coordinates and the planes: of 1/w, of z, and of each varying over w.
  const std::vector<float>& position = output("gl_Position");
  const double size = kFragmentViewport;
  double x[3], y[3], z[3], invW[3];
  for (int v = 0; v < 3; ++v) {
    invW[v] = 1.0 / position[4 * v + 3];
    x[v] = (position[4 * v] * invW[v] * 0.5 + 0.5) * size;
    y[v] = (position[4 * v + 1] * invW[v] * 0.5 + 0.5) * size;
    z[v] = position[4 * v + 2] * invW[v] * 0.5 + 0.5;
  }
  lvm_primitive& prim = d->primitive;
  prim.origin_x = float(x[0]);
  prim.origin_y = float(y[0]);
  prim.inv_w = planeThrough(x, y, invW);
  prim.z = planeThrough(x, y, z);
  prim.front_facing = 1;
  d->planes.resize(lvm_fragment_plane_count(d->program->get()));
  const auto fragmentInputs = d->program->inputs(LVM_STAGE_FRAGMENT);
  for (const auto& in : fragmentInputs) {
    const uint32_t n = lvm_type_components(in.type) * std::max(1u, in.array_size);
    FragmentDraw::RowInput row{in.location, in.plane, d->rowFloats, n, std::string(in.name) == "gl_FragCoord"};
    if (in.plane >= 0) {
      const std::vector<float>& values = output(in.name);
      for (uint32_t c = 0; c < n; ++c) {
        double v[3];
        for (int k = 0; k < 3; ++k) v[k] = values[k * n + c] * invW[k];
        d->planes[size_t(in.plane) + c] = planeThrough(x, y, v);
      }
    } else if (!row.fragCoord) {
      continue;  // gl_FrontFacing, gl_PointCoord: not read by these shaders
    }
    d->rowInputs.push_back(row);
    d->rowFloats += n;
  }
  prim.planes = d->planes.data();
  for (int32_t qy = 0; qy < kFragmentViewport; qy += 2)
    for (int32_t qx = 0; qx < kFragmentViewport; qx += 2) d->quads.push_back({qx, qy, 0, 0xf});
  const size_t fragments = 4 * d->quads.size();
  d->colorOutput = d->program->outputLocation(LVM_STAGE_FRAGMENT, "gl_FragColor");
  d->rgba.assign(fragments, 0);
  d->rows.assign(fragments * d->rowFloats, 0.0f);
  d->colors.assign(fragments * 4, 0.0f);
  for (const FragmentDraw::RowInput& in : d->rowInputs)
    state.input(LVM_STAGE_FRAGMENT, in.index, d->rows.data(), d->rows.size() * 4, {int32_t(in.components > 4 ? 4 : in.components), LVM_COMPONENT_FLOAT, false, size_t(d->rowFloats) * 4, size_t(in.offset) * 4});
  return d;
}

void FragmentDraw::drawPlanes() {
  state->outputRgba8(LVM_STAGE_FRAGMENT, colorOutput, rgba.data(), 0, 0, rgba.size() * 4);
  state->drawQuads(&primitive, 1, quads.data(), quads.size());
}

void FragmentDraw::drawRows() {
  // The rows, as a rasterizer writes them: each input interpolated at each pixel.
  float* row = rows.data();
  for (const lvm_quad& q : quads)
    for (uint32_t l = 0; l < 4; ++l, row += rowFloats) {
      const float px = float(q.x + int32_t(l & 1)) + 0.5f, py = float(q.y + int32_t(l >> 1)) + 0.5f;
      const float w = at(primitive.inv_w, px, py, primitive), clipW = 1.0f / w;
      for (const RowInput& in : rowInputs) {
        float* to = row + in.offset;
        if (in.fragCoord) {
          to[0] = px;
          to[1] = py;
          to[2] = at(primitive.z, px, py, primitive);
          to[3] = w;
          continue;
        }
        for (uint32_t c = 0; c < in.components; ++c) to[c] = at(planes[size_t(in.plane) + c], px, py, primitive) * clipW;
      }
    }
  state->output(LVM_STAGE_FRAGMENT, colorOutput, colors.data(), 0, colors.size() * 4);
  state->draw(LVM_STAGE_FRAGMENT, 0, 4 * quads.size());
}

std::vector<uint8_t> FragmentDraw::picture() const {
  std::vector<uint8_t> out(size_t(kFragmentViewport) * kFragmentViewport * 4);
  for (size_t q = 0; q < quads.size(); ++q)
    for (uint32_t l = 0; l < 4; ++l) {
      const size_t x = size_t(quads[q].x) + (l & 1), y = size_t(quads[q].y) + (l >> 1);
      for (int c = 0; c < 4; ++c) out[(y * kFragmentViewport + x) * 4 + size_t(c)] = uint8_t(rgba[4 * q + l] >> (8 * c));
    }
  return out;
}

}  // namespace lanevm::bench
