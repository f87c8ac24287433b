// The demo scene through EGL (surfaceless) and OpenGL ES on Mesa's
// llvmpipe: the independent oracle the rasterizer's picture is checked
// against. Built only where EGL and GLES are installed.
#pragma once

#include <string>
#include <vector>

#include "Scene.h"

namespace demo {

// RGBA8, the bottom row first; false with the reason when there is no Mesa
// to draw with (no display, no context) or a shader does not build.
bool renderWithMesa(const Scene& scene, std::vector<uint8_t>& rgba, std::string& renderer, std::string& error);

}  // namespace demo
