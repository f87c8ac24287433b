// An OpenGL ES 3 context on Mesa without a window: EGL's surfaceless
// platform, current on the calling thread. Shared by the demo's Mesa
// renderer and lanevm's Mesa benchmark (bench/mesa).
#pragma once

#include <string>

namespace demo {

// False with the reason when there is no such display or context.
bool makeSurfacelessGlesContext(std::string& error);

}  // namespace demo
