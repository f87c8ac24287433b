#include "runtime/Linker.h"

namespace lanevm::runtime {

namespace {

std::string root(const std::string& name) { return name.substr(0, name.find_first_of(".[")); }

std::string version(const Reflection& r) {
  return std::to_string(r.glslVersion) + (r.es && r.glslVersion != 100 ? " es" : "");
}

}  // namespace

std::string linkError(const Reflection& vs, const Reflection& fs) {
  if (vs.glslVersion != fs.glslVersion || vs.es != fs.es)
    return "the vertex shader is GLSL " + version(vs) + " and the fragment shader GLSL " + version(fs) +
           ": a program's shaders must have one version";
  for (const auto& in : fs.varyingsIn) {
    const Variable* out = nullptr;
    for (const auto& v : vs.varyingsOut)
      if (v.name == in.name) out = &v;
    if (!out && in.staticallyUsed)
      return "varying '" + in.name + "' is used by the fragment shader but not declared by the vertex shader";
    if (out && (out->type != in.type || out->arraySize != in.arraySize))
      return "varying '" + in.name + "' has different types in the two shaders";
  }
  // Uniforms by their root name: a struct must have the same members of
  // the same types in both shaders.
  for (const auto& a : vs.uniforms)
    for (const auto& b : fs.uniforms) {
      if (root(a.name) != root(b.name)) continue;
      bool matched = false;
      for (const auto& c : fs.uniforms)
        if (c.name == a.name) matched = c.type == a.type && c.arraySize == a.arraySize && c.precision == a.precision;
      for (const auto& c : vs.uniforms)
        if (c.name == b.name) matched = matched && c.type == b.type && c.precision == b.precision;
      if (!matched) return "uniform '" + root(a.name) + "' differs between the two shaders";
    }
  for (const auto& a : vs.samplers)
    for (const auto& b : fs.samplers)
      if (a.name == b.name && (a.type != b.type || a.arraySize != b.arraySize))
        return "sampler '" + a.name + "' differs between the two shaders";
  return {};
}

}  // namespace lanevm::runtime
