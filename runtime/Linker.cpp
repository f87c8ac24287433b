#include "runtime/Linker.h"

#include <algorithm>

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
    if (out && out->interpolation != in.interpolation)
      return "varying '" + in.name + "' is flat in one shader and not in the other (GLSL ES 3.00 §4.3.9: "
             "interpolation qualifiers must match)";
  }
  // Uniforms by their root name: a struct, or a block's members, must be the
  // same members of the same types in both shaders (§4.3.7).
  auto members = [](const std::vector<Variable>& uniforms, const std::string& name) {
    std::vector<const Variable*> list;
    for (const auto& u : uniforms)
      if (root(u.name) == name) list.push_back(&u);
    return list;
  };
  auto sameMember = [](const Variable* a, const Variable* b) {
    return a->name == b->name && a->type == b->type && a->arraySize == b->arraySize && a->precision == b->precision &&
           a->rowMajor == b->rowMajor;
  };
  for (const auto& a : vs.uniforms) {
    const std::string name = root(a.name);
    const auto ours = members(vs.uniforms, name), theirs = members(fs.uniforms, name);
    if (theirs.empty()) continue;
    if (ours.size() != theirs.size() || !std::equal(ours.begin(), ours.end(), theirs.begin(), sameMember))
      return "uniform '" + name + "' differs between the two shaders";
  }
  for (const auto& a : vs.blocks)
    for (const auto& b : fs.blocks)
      if (a.name == b.name && (a.packing != b.packing || a.rowMajor != b.rowMajor))
        return "uniform block '" + a.name + "' has different layout qualifiers in the two shaders (GLSL ES 3.00 "
               "§4.3.7: a block's declaration must match)";
  for (const auto& a : vs.samplers)
    for (const auto& b : fs.samplers)
      if (a.name == b.name && (a.type != b.type || a.arraySize != b.arraySize))
        return "sampler '" + a.name + "' differs between the two shaders";
  return {};
}

}  // namespace lanevm::runtime
