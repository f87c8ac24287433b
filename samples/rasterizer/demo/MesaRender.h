// The demo scene through EGL (surfaceless) and OpenGL ES on Mesa's
// llvmpipe: the independent oracle the rasterizer's picture is checked
// against, and the peer its frame time is measured beside. Built only
// where EGL and GLES are installed.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "Scene.h"

namespace demo {

// The scene on Mesa, made once: a context current on the calling thread, the
// framebuffer object, programs and textures. draw() is one frame as an
// application sees it, from the clear to glFinish.
class MesaScene {
 public:
  // Null with the reason when there is no Mesa to draw with (no display, no
  // context) or a shader does not build. The scene must outlive it.
  static std::unique_ptr<MesaScene> open(const Scene& scene, std::string& error);
  ~MesaScene();
  const std::string& renderer() const { return renderer_; }  // GL_RENDERER
  void draw();
  // The frame, RGBA8, the bottom row first; false with the GL error.
  bool pixels(std::vector<uint8_t>& rgba, std::string& error) const;

 private:
  struct Objects;
  explicit MesaScene(const Scene& scene);
  const Scene& scene_;
  std::string renderer_;
  std::unique_ptr<Objects> gl_;
};

}  // namespace demo
