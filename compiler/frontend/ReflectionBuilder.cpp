#include "compiler/frontend/ReflectionBuilder.h"

#include <algorithm>
#include <set>
#include <string>

#include <glslang/MachineIndependent/localintermediate.h>

#include "compiler/frontend/SizeCheck.h"

namespace lanevm::compiler {

namespace {

using glslang::TType;

Precision toPrecision(glslang::TPrecisionQualifier p) {
  switch (p) {
    case glslang::EpqLow: return Precision::Low;
    case glslang::EpqMedium: return Precision::Medium;
    case glslang::EpqHigh: return Precision::High;
    default: return Precision::None;
  }
}

BasicType toBasicType(const TType& t) {
  BasicType b;
  switch (t.getBasicType()) {
    case glslang::EbtInt: b.kind = ScalarKind::Int; break;
    case glslang::EbtUint: b.kind = ScalarKind::UInt; break;
    case glslang::EbtBool: b.kind = ScalarKind::Bool; break;
    case glslang::EbtSampler: {
      b.kind = ScalarKind::Sampler;
      const glslang::TSampler& s = t.getSampler();
      if (s.dim == glslang::EsdCube) b.sampler = s.shadow ? SamplerDim::CubeShadow : SamplerDim::Cube;
      else if (s.dim == glslang::Esd3D) b.sampler = SamplerDim::Tex3D;
      else if (s.arrayed) b.sampler = s.shadow ? SamplerDim::Tex2DArrayShadow : SamplerDim::Tex2DArray;
      else if (s.shadow) b.sampler = SamplerDim::Tex2DShadow;
      else b.sampler = SamplerDim::Tex2D;
      b.sampled = s.type == glslang::EbtInt ? ScalarKind::Int : s.type == glslang::EbtUint ? ScalarKind::UInt : ScalarKind::Float;
      return b;
    }
    default: b.kind = ScalarKind::Float; break;
  }
  if (t.isMatrix()) {
    b.columns = static_cast<uint8_t>(t.getMatrixCols());
    b.rows = static_cast<uint8_t>(t.getMatrixRows());
  } else {
    b.rows = static_cast<uint8_t>(t.getVectorSize());
  }
  return b;
}

// Expands one declared variable into GL's flattened entries. A block's
// members are row-major where they say so, or where the block does and
// they say nothing (`rowMajor`).
void flatten(const TType& type, const std::string& name, bool used, Interpolation interpolation, bool rowMajor,
             std::vector<Variable>& values, std::vector<Variable>& samplers) {
  const glslang::TLayoutMatrix matrix = type.getQualifier().layoutMatrix;
  if (matrix != glslang::ElmNone) rowMajor = matrix == glslang::ElmRowMajor;
  if (type.isStruct()) {
    if (type.isArray()) {
      for (int i = 0; i < type.getOuterArraySize(); ++i)
        flatten(TType(type, i), name + "[" + std::to_string(i) + "]", used, interpolation, rowMajor, values, samplers);
      return;
    }
    for (const auto& member : *type.getStruct()) {
      std::string memberName = name.empty() ? member.type->getFieldName().c_str()
                                            : name + "." + member.type->getFieldName().c_str();
      flatten(*member.type, memberName, used, interpolation, rowMajor, values, samplers);
    }
    return;
  }
  Variable v;
  v.name = name;
  v.type = toBasicType(type);
  v.precision = toPrecision(type.getQualifier().precision);
  v.arraySize = type.isArray() ? uint32_t(std::min<uint64_t>(arrayElements(type), UINT32_MAX)) : 0;
  v.staticallyUsed = used;
  v.interpolation = interpolation;
  v.rowMajor = rowMajor && v.type.isMatrix();
  if (type.getQualifier().hasLocation()) v.location = int32_t(type.getQualifier().layoutLocation);
  (v.type.kind == ScalarKind::Sampler ? samplers : values).push_back(std::move(v));
}

// Records which symbols the code uses and which built-ins it writes or reads.
class UseCollector : public glslang::TIntermTraverser {
 public:
  std::set<long long> usedIds;
  uint32_t builtins = 0;

  void visitSymbol(glslang::TIntermSymbol* s) override {
    usedIds.insert(s->getId());
    noteRead(s->getType());
    if (s->getName() == "gl_DepthRange") builtins |= kReadsDepthRange;
  }

  bool visitAggregate(glslang::TVisit, glslang::TIntermAggregate* node) override {
    return node->getOp() != glslang::EOpLinkerObjects;
  }

  bool visitBinary(glslang::TVisit, glslang::TIntermBinary* node) override {
    if (node->getOp() >= glslang::EOpAssign && node->getOp() <= glslang::EOpRightShiftAssign)
      noteWrite(node->getLeft());
    return true;
  }

  bool visitUnary(glslang::TVisit, glslang::TIntermUnary* node) override {
    if (node->getOp() >= glslang::EOpPostIncrement && node->getOp() <= glslang::EOpPreDecrement)
      noteWrite(node->getOperand());
    return true;
  }

  bool visitBranch(glslang::TVisit, glslang::TIntermBranch* node) override {
    if (node->getFlowOp() == glslang::EOpKill) builtins |= kUsesDiscard;
    return true;
  }

 private:
  void noteRead(const TType& t) {
    switch (t.getQualifier().builtIn) {
      case glslang::EbvFragCoord: builtins |= kReadsFragCoord; break;
      case glslang::EbvFace: builtins |= kReadsFrontFacing; break;
      case glslang::EbvPointCoord: builtins |= kReadsPointCoord; break;
      default: break;
    }
  }

  // Walks an l-value down to its variable, looking at each level for a
  // built-in (a member of a gl_PerVertex block is one level down).
  void noteWrite(TIntermNode* node) {
    while (node != nullptr) {
      const glslang::TIntermTyped* typed = node->getAsTyped();
      if (typed == nullptr) return;
      switch (typed->getType().getQualifier().builtIn) {
        case glslang::EbvPosition: builtins |= kWritesPosition; break;
        case glslang::EbvPointSize: builtins |= kWritesPointSize; break;
        case glslang::EbvFragColor: builtins |= kWritesFragColor; break;
        case glslang::EbvFragData: builtins |= kWritesFragData; break;
        case glslang::EbvFragDepth: builtins |= kWritesFragDepth; break;
        default: break;
      }
      glslang::TIntermBinary* binary = node->getAsBinaryNode();
      node = binary != nullptr ? binary->getLeft() : nullptr;
    }
  }
};

const glslang::TIntermSequence* linkerObjects(const glslang::TIntermediate& ast) {
  glslang::TIntermAggregate* root = ast.getTreeRoot() ? ast.getTreeRoot()->getAsAggregate() : nullptr;
  if (root == nullptr) return nullptr;
  for (TIntermNode* child : root->getSequence()) {
    glslang::TIntermAggregate* a = child->getAsAggregate();
    if (a != nullptr && a->getOp() == glslang::EOpLinkerObjects) return &a->getSequence();
  }
  return nullptr;
}

}  // namespace

Reflection buildReflection(const glslang::TIntermediate& ast, Stage stage) {
  Reflection r;
  r.stage = stage;
  r.glslVersion = ast.getVersion();
  r.es = ast.getProfile() == EEsProfile;

  UseCollector uses;
  if (ast.getTreeRoot() != nullptr) ast.getTreeRoot()->traverse(&uses);
  r.builtins = uses.builtins;

  const glslang::TIntermSequence* objects = linkerObjects(ast);
  if (objects == nullptr) return r;
  std::vector<Variable> noSamplers;
  for (TIntermNode* node : *objects) {
    glslang::TIntermSymbol* symbol = node->getAsSymbolNode();
    if (symbol == nullptr) continue;
    const TType& type = symbol->getType();
    const std::string name = symbol->getName().c_str();
    if (type.getQualifier().builtIn != glslang::EbvNone || name.rfind("gl_", 0) == 0) continue;
    const bool used = uses.usedIds.count(symbol->getId()) != 0;
    // Members of a named block are GL-named "Block.member"; an instance name
    // plays no part in GL names.
    const std::string glName = type.getBasicType() == glslang::EbtBlock
                                   ? std::string(type.getTypeName().c_str())
                                   : name;
    const glslang::TQualifier& q = type.getQualifier();
    const Interpolation interpolation = q.flat ? Interpolation::Flat : Interpolation::Smooth;
    if (type.getBasicType() == glslang::EbtBlock && q.storage == glslang::EvqUniform)
      r.blocks.push_back({glName,
                          q.layoutPacking == glslang::ElpStd140   ? BlockPacking::Std140
                          : q.layoutPacking == glslang::ElpPacked ? BlockPacking::Packed
                                                                  : BlockPacking::Shared,  // GLSL's default
                          q.layoutMatrix == glslang::ElmRowMajor});
    switch (q.storage) {
      case glslang::EvqUniform:
        flatten(type, glName, used, interpolation, false, r.uniforms, r.samplers);
        break;
      case glslang::EvqVaryingIn:
        flatten(type, glName, used, interpolation, false, stage == Stage::Vertex ? r.attributes : r.varyingsIn,
                noSamplers);
        break;
      case glslang::EvqVaryingOut:
        flatten(type, glName, used, interpolation, false, r.varyingsOut, noSamplers);
        break;
      default:
        break;
    }
  }
  return r;
}

}  // namespace lanevm::compiler
