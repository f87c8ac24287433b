#include "compiler/lowering/InterfaceLayout.h"

#include <algorithm>
#include <optional>
#include <set>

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

// Where a value lies in a uniform block's buffer, while a block is laid out.
struct BlockPlace {
  uint32_t block = 0, offset = 0, matrixStride = 0;
  bool rowMajor = false;
};

class Layout {
 public:
  Layout(const SpvModule& m, const SpirvTypes& t, const std::set<std::pair<uint32_t, uint32_t>>& unwritten)
      : m_(m), t_(t), unwritten_(unwritten) {}

  // Adds the bindings of a value of `type` named `name` at register
  // `first`, and, inside a uniform block, where each lies in its buffer.
  bool add(IrCode& p, std::vector<vm::Binding>& list, const std::string& name, uint32_t type, uint32_t first,
           const std::optional<BlockPlace>& place = std::nullopt) {
    auto bind = [&](const BasicType& basic, uint32_t arraySize, uint32_t arrayStride) {
      if (place)
        p.blockMembers.push_back({place->block, uint32_t(list.size()), place->offset, arrayStride,
                                  place->matrixStride, place->rowMajor});
      list.push_back({name, basic, arraySize, uint16_t(first), uint16_t(basic.components())});
    };
    if (auto basic = t_.basicType(type)) {
      bind(*basic, 0, 0);
      return true;
    }
    const uint32_t op = t_.opcode(type);
    if (op == spv::OpTypeArray) {
      const uint32_t element = t_.element(type), n = t_.arrayLength(type);
      const uint32_t stride = m_.arrayStrides.count(type) ? m_.arrayStrides.at(type) : 0;
      if (auto basic = t_.basicType(element)) {
        bind(*basic, n, stride);
        return true;
      }
      for (uint32_t i = 0; i < n; ++i) {
        std::optional<BlockPlace> at = place;
        if (at) at->offset += i * stride;
        if (!add(p, list, name + "[" + std::to_string(i) + "]", element, first + i * t_.components(element), at))
          return false;
      }
      return true;
    }
    if (op == spv::OpTypeStruct) {
      const SpvType* s = m_.type(type);
      for (uint32_t i = 0; i < s->members.size(); ++i) {
        std::string member;
        if (auto b = m_.memberBuiltins.find({type, i}); b != m_.memberBuiltins.end()) {
          const char* builtin = builtinName(b->second);
          // Desktop GLSL's gl_PerVertex declares what the shader may not write.
          if (!builtin || unwritten_.count({type, i})) continue;
          member = builtin;
        } else {
          auto it = m_.memberNames.find({type, i});
          const std::string field = it == m_.memberNames.end() ? "_" + std::to_string(i) : it->second;
          member = name.empty() ? field : name + "." + field;
        }
        std::optional<BlockPlace> at = place;
        if (at) {
          auto find = [&](const auto& map, auto fallback) {
            auto it = map.find({type, i});
            return it == map.end() ? fallback : it->second;
          };
          at->offset += find(m_.memberOffsets, 0u);
          // Only a matrix member (or an array of them) has a matrix layout.
          at->matrixStride = find(m_.memberMatrixStrides, 0u);
          at->rowMajor = find(m_.memberRowMajor, false);
        }
        if (!add(p, list, member, s->members[i], first + t_.memberOffset(type, i), at)) return false;
      }
      return true;
    }
    return false;
  }

 private:
  const SpvModule& m_;
  const SpirvTypes& t_;
  const std::set<std::pair<uint32_t, uint32_t>>& unwritten_;
};

// The built-in members of output blocks (gl_PerVertex) that no access chain
// reaches: glslang declares gl_PointSize and gl_ClipDistance in every
// desktop vertex shader, written or not.
std::set<std::pair<uint32_t, uint32_t>> unwrittenBuiltins(const SpvModule& m, const SpirvTypes& t) {
  std::set<std::pair<uint32_t, uint32_t>> members;
  std::unordered_map<uint32_t, uint32_t> outputBlocks;  // variable -> its struct type
  for (const SpvInstruction& v : m.globals) {
    const uint32_t type = t.pointee(v.type);
    if (t.storage(v.type) != spv::StorageClassOutput || t.opcode(type) != spv::OpTypeStruct) continue;
    outputBlocks[v.result] = type;
    for (uint32_t i = 0; i < m.type(type)->members.size(); ++i)
      if (m.memberBuiltins.count({type, i})) members.insert({type, i});
  }
  for (const auto& [id, f] : m.functions)
    for (const SpvBlock& b : f.blocks)
      for (const SpvInstruction& inst : b.body) {
        if (inst.opcode != spv::OpAccessChain || inst.operands.size() < 2) continue;
        auto block = outputBlocks.find(inst.operands[0]);
        if (block == outputBlocks.end()) continue;
        if (auto k = t.constantInt(inst.operands[1])) members.erase({block->second, uint32_t(*k)});
      }
  return members;
}

}  // namespace

void nameLocal(const SpvModule& m, const SpirvTypes& t, IrCode& p, const std::string& name, uint32_t type,
               uint32_t base) {
  const std::set<std::pair<uint32_t, uint32_t>> none;
  const size_t before = p.locals.size();
  if (!Layout(m, t, none).add(p, p.locals, name, type, base)) p.locals.resize(before);
}

bool layoutInterface(const SpvModule& m, const SpirvTypes& t, IrCode& p, VariablePlaces& places,
                     std::string& error) {
  const auto unwritten = unwrittenBuiltins(m, t);
  Layout layout(m, t, unwritten);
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
          if (dim == SamplerDim::None) {
            error = "sampler '" + name + "': this kind of sampler is not supported; lanevm samples 2D, 3D, cube and "
                    "2D array textures, and their shadow samplers";
            return false;
          }
          const ScalarKind sampled = t.samplerResults(type);
          if (t.opcode(type) == spv::OpTypeArray) {
            for (uint32_t i = 0; i < t.arrayLength(type); ++i)
              p.samplers.push_back({name + "[" + std::to_string(i) + "]", dim, sampled});
          } else {
            p.samplers.push_back({name, dim, sampled});
          }
          places[v.result] = place;
          continue;
        }
        [[fallthrough]];
      case spv::StorageClassUniform:
        place.space = Space::Uniform;
        place.base = p.uniformRegisters;
        // A block's members are named after the block ("Transform.mvp"), loose uniforms after themselves.
        if (storage == spv::StorageClassUniform) {
          // A block: its members named after it ("Transform.mvp"), and
          // placed in the caller's buffer by its explicit layout.
          const uint32_t block = uint32_t(p.uniformBlocks.size());
          const size_t firstMember = p.blockMembers.size();
          ok = layout.add(p, p.uniforms, m.name(type), type, place.base, BlockPlace{block});
          uint64_t end = 0;
          for (size_t k = firstMember; k < p.blockMembers.size(); ++k) {
            const vm::BlockMember& bm = p.blockMembers[k];
            end = std::max(end, vm::blockMemberEnd(bm, p.uniforms[bm.uniform]));
          }
          p.uniformBlocks.push_back({m.name(type), uint32_t(std::min<uint64_t>((end + 15) / 16 * 16, UINT32_MAX))});
        } else {
          ok = layout.add(p, p.uniforms, name, type, place.base);
        }
        p.uniformRegisters = saturatingAdd(p.uniformRegisters, size);
        break;
      case spv::StorageClassInput:
      case spv::StorageClassOutput: {
        const bool input = storage == spv::StorageClassInput;
        uint32_t& used = input ? p.inputRegisters : p.outputRegisters;
        place.space = input ? Space::Input : Space::Output;
        place.base = used;
        ok = layout.add(p, input ? p.inputs : p.outputs, name, type, place.base);
        used = saturatingAdd(used, size);
        break;
      }
      case spv::StorageClassPrivate:
        place.space = Space::Local;
        place.base = p.localRegisters;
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
