// The demo scene on this sample's rasterizer: programs, textures and one
// lvm_state a draw, made once; render() draws the frame: the clear, the
// draws, the finish.
#pragma once

#include "Scene.h"

namespace demo {

class LanevmScene {
 public:
  // The scene must outlive this: the states read its vertex data.
  LanevmScene(lanevm::Context& context, const Scene& scene);
  void render(raster::Renderer& renderer, raster::Framebuffer& target);

 private:
  const Scene& scene_;
  std::vector<lanevm::Program> programs_;
  std::vector<lanevm::Texture> textures_;
  std::vector<lanevm::State> states_;
};

}  // namespace demo
