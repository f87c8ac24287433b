#include "compiler/InterfaceLayout.h"

#include <spirv/unified1/spirv.hpp>

#include "vm/CheckedMath.h"

namespace lanevm::compiler {

namespace {

const char* builtinName(uint32_t builtin) {
  switch (builtin) {
    case spv::BuiltInPosition: return "gl_Position";
    case spv::BuiltInPointSize: return "gl_PointSize";
    case spv::BuiltInClipDistance: return "gl_ClipDistance";
    case spv::BuiltInCullDistance: return "gl_CullDistance";
    case spv::BuiltInFragCoord: return "gl_FragCoord";
    case spv::BuiltInFrontFacing: return "gl_FrontFacing";
    case spv::BuiltInPointCoord: return "gl_PointCoord";
    case spv::BuiltInFragDepth: return "gl_FragDepth";
    case spv::BuiltInVertexId: case spv::BuiltInVertexIndex: return "gl_VertexID";
    case spv::BuiltInInstanceId: case spv::BuiltInInstanceIndex: return "gl_InstanceID";
    default: return nullptr;
  }
}

class Layout {
 public:
  Layout(const SpvModule& m, const SpirvTypes& t) : m_(m), t_(t) {}

  // Adds the bindings of a value of `type` named `name` at register `first`.
  bool add(std::vector<vm::Binding>& list, const std::string& name, uint32_t type, uint32_t first) {
    if (auto basic = t_.basicType(type)) {
      list.push_back({name, *basic, 0, uint16_t(first), uint16_t(basic->components())});
      return true;
    }
    const uint32_t op = t_.opcode(type);
    if (op == spv::OpTypeArray) {
      const uint32_t element = t_.element(type), n = t_.arrayLength(type);
      if (auto basic = t_.basicType(element)) {
        list.push_back({name, *basic, n, uint16_t(first), uint16_t(basic->components())});
        return true;
      }
      for (uint32_t i = 0; i < n; ++i)
        if (!add(list, name + "[" + std::to_string(i) + "]", element, first + i * t_.components(element)))
          return false;
      return true;
    }
    if (op == spv::OpTypeStruct) {
      const SpvType* s = m_.type(type);
      for (uint32_t i = 0; i < s->members.size(); ++i) {
        std::string member;
        if (auto b = m_.memberBuiltins.find({type, i}); b != m_.memberBuiltins.end()) {
          const char* builtin = builtinName(b->second);
          if (!builtin) continue;
          member = builtin;
        } else {
          auto it = m_.memberNames.find({type, i});
          const std::string field = it == m_.memberNames.end() ? "_" + std::to_string(i) : it->second;
          member = name.empty() ? field : name + "." + field;
        }
        if (!add(list, member, s->members[i], first + t_.memberOffset(type, i))) return false;
      }
      return true;
    }
    return false;
  }

 private:
  const SpvModule& m_;
  const SpirvTypes& t_;
};

}  // namespace

bool layoutInterface(const SpvModule& m, const SpirvTypes& t, IrProgram& p, VariablePlaces& places,
                     std::string& error) {
  Layout layout(m, t);
  for (const SpvInstruction& v : m.globals) {
    const uint32_t type = t.pointee(v.type), storage = t.storage(v.type);
    std::string name = m.name(v.result);
    if (auto b = m.builtins.find(v.result); b != m.builtins.end() && builtinName(b->second)) name = builtinName(b->second);
    const uint32_t size = t.components(type);
    // No variable can be larger than the register file; checked before its
    // bindings are listed one array element at a time.
    if (size > vm::kRegisterFileSize) {
      error = "variable '" + name + "' takes " + std::to_string(size) + " registers, more than the " +
              std::to_string(vm::kRegisterFileSize) + " of the whole register file";
      return false;
    }
    VariablePlace place;
    bool ok = true;
    switch (storage) {
      case spv::StorageClassUniformConstant:
        if (t.isSampler(type)) {
          place.samplerSlot = int32_t(p.samplers.size());
          const SamplerDim dim = t.samplerDim(type);
          if (dim != SamplerDim::Tex2D && dim != SamplerDim::Cube) {
            error = "sampler '" + name + "': only 2D and cube samplers are supported";
            return false;
          }
          if (t.opcode(type) == spv::OpTypeArray) {
            for (uint32_t i = 0; i < t.arrayLength(type); ++i)
              p.samplers.push_back({name + "[" + std::to_string(i) + "]", dim});
          } else {
            p.samplers.push_back({name, dim});
          }
          places[v.result] = place;
          continue;
        }
        [[fallthrough]];
      case spv::StorageClassUniform:
        place.space = Space::Uniform, place.base = p.uniformRegisters;
        // A block's members are named after the block ("Transform.mvp"), loose uniforms after themselves.
        ok = layout.add(p.uniforms, storage == spv::StorageClassUniform ? m.name(type) : name, type, place.base);
        p.uniformRegisters = saturatingAdd(p.uniformRegisters, size);
        break;
      case spv::StorageClassInput:
        place.space = Space::Input, place.base = p.inputRegisters;
        ok = layout.add(p.inputs, name, type, place.base);
        p.inputRegisters = saturatingAdd(p.inputRegisters, size);
        break;
      case spv::StorageClassOutput:
        place.space = Space::Output, place.base = p.outputRegisters;
        ok = layout.add(p.outputs, name, type, place.base);
        p.outputRegisters = saturatingAdd(p.outputRegisters, size);
        break;
      case spv::StorageClassPrivate:
        place.space = Space::Local, place.base = p.localRegisters;
        p.localRegisters = saturatingAdd(p.localRegisters, size);
        break;
      default:
        error = "variable '" + name + "' is in a storage class the VM does not support";
        return false;
    }
    if (!ok) {
      error = "variable '" + name + "' has a type the VM does not support";
      return false;
    }
    places[v.result] = place;
  }
  return true;
}

}  // namespace lanevm::compiler
