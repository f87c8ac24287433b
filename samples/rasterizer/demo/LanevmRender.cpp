#include "LanevmRender.h"

namespace demo {

LanevmScene::LanevmScene(lanevm::Context& context, const Scene& scene) : scene_(scene) {
  for (const Program& p : scene.programs)
    programs_.emplace_back(context, lanevm::Shader::glsl(p.vertex, p.vertexFile), lanevm::Shader::glsl(p.fragment, p.fragmentFile));
  for (const Texture& t : scene.textures) {
    lanevm::Texture& texture = textures_.emplace_back(context, t.cube ? LVM_TEXTURE_CUBE_MAP : LVM_TEXTURE_2D);
    for (size_t f = 0; f < t.faces.size(); ++f)
      texture.image(t.cube ? lvm_face(LVM_FACE_POSITIVE_X + f) : LVM_FACE_2D, 0, LVM_RGBA8, uint32_t(t.size),
                    uint32_t(t.size), t.faces[f].data(), t.faces[f].size());
    if (t.mipmap) texture.generateMipmap();
    texture.parameter(LVM_TEXTURE_MIN_FILTER, t.minFilter);
    texture.parameter(LVM_TEXTURE_MAG_FILTER, t.magFilter);
    texture.parameter(LVM_TEXTURE_WRAP_S, t.wrap);
    texture.parameter(LVM_TEXTURE_WRAP_T, t.wrap);
  }
  for (const Draw& d : scene.draws) {
    const lanevm::Program& program = programs_[d.program];
    lanevm::State& state = states_.emplace_back(program);
    // The scene's uniforms are shared by its draws; each program takes those it declares.
    for (const Uniform& u : d.uniforms)
      if (program.declaresUniform(u.name.c_str())) state.set(u.name.c_str(), u.values.data(), u.values.size());
    for (const Attribute& a : d.attributes)
      if (program.inputLocation(LVM_STAGE_VERTEX, a.name.c_str()) >= 0)
        state.input(LVM_STAGE_VERTEX, a.name.c_str(), a.data.data(), a.data.size() * 4, {a.size});
    for (uint32_t unit = 0; unit < d.samplers.size(); ++unit) {
      state.sampler(d.samplers[unit].first.c_str(), unit);
      state.bindTexture(unit, textures_[d.samplers[unit].second]);
    }
  }
}

void LanevmScene::render(raster::Renderer& renderer, raster::Framebuffer& target) {
  renderer.clear(target, scene_.clear);
  for (size_t i = 0; i < scene_.draws.size(); ++i) {
    const Draw& d = scene_.draws[i];
    raster::DrawCall call{d.mode, 0, d.count, d.indices.empty() ? nullptr : d.indices.data()};
    renderer.draw(states_[i], programs_[d.program], d.state, call, target);
  }
  renderer.finish();
}

}  // namespace demo
