#include "compiler/frontend/SizeCheck.h"

#include <algorithm>
#include <set>
#include <unordered_map>

#include <glslang/MachineIndependent/localintermediate.h>

#include "compiler/frontend/DiagnosticLocator.h"
#include "compiler/frontend/GlslFrontEnd.h"
#include "vm/CheckedMath.h"

namespace lanevm::compiler {

namespace {

using glslang::TType;

class TypeCounter {
 public:
  // Scalar components: the VM's registers.
  uint64_t registers(const TType& t) {
    uint64_t each = 0;
    if (t.isStruct()) each = perStruct(t, registers_, &TypeCounter::registers);
    else if (t.isMatrix()) each = uint64_t(t.getMatrixCols()) * uint64_t(t.getMatrixRows());
    else each = uint64_t(std::max(t.getVectorSize(), 1));
    return saturatingMul(each, arrayElements(t));
  }

  // GL reflection entries: one per basic-typed member, an array of a basic
  // type being one entry and an array of structs one set per element.
  uint64_t entries(const TType& t) {
    if (!t.isStruct()) return 1;
    return saturatingMul(perStruct(t, entries_, &TypeCounter::entries), arrayElements(t));
  }

 private:
  using Count = uint64_t (TypeCounter::*)(const TType&);
  uint64_t perStruct(const TType& t, std::unordered_map<const glslang::TTypeList*, uint64_t>& memo, Count count) {
    const glslang::TTypeList* members = t.getStruct();
    if (auto it = memo.find(members); it != memo.end()) return it->second;
    uint64_t sum = 0;
    for (const auto& member : *members) sum = saturatingAdd(sum, (this->*count)(*member.type));
    return memo[members] = sum;
  }

  std::unordered_map<const glslang::TTypeList*, uint64_t> registers_, entries_;
};

bool isInterface(glslang::TStorageQualifier q) {
  return q == glslang::EvqUniform || q == glslang::EvqBuffer || q == glslang::EvqVaryingIn ||
         q == glslang::EvqVaryingOut;
}

// The shader's own variables: globals, locals and parameters.
bool isOwn(glslang::TStorageQualifier q) {
  return q == glslang::EvqGlobal || q == glslang::EvqTemporary || q == glslang::EvqIn || q == glslang::EvqOut ||
         q == glslang::EvqInOut || q == glslang::EvqConstReadOnly;
}

class SymbolCollector : public glslang::TIntermTraverser {
 public:
  std::vector<const glslang::TIntermSymbol*> symbols;
  void visitSymbol(glslang::TIntermSymbol* s) override {
    if (seen_.insert(s->getId()).second) symbols.push_back(s);
  }

 private:
  std::set<long long> seen_;
};

}  // namespace

uint64_t arrayElements(const TType& t) {
  if (!t.isArray()) return 1;
  const glslang::TArraySizes* sizes = t.getArraySizes();
  uint64_t n = 1;
  for (int d = 0; d < sizes->getNumDims(); ++d) n = saturatingMul(n, uint64_t(std::max(sizes->getDimSize(d), 1)));
  return n;
}

bool checkVariableSizes(const glslang::TIntermediate& ast, const Limits& limits, std::string_view source,
                        const std::string& fileName, Diagnostics& diagnostics) {
  SymbolCollector collector;
  if (ast.getTreeRoot() != nullptr) ast.getTreeRoot()->traverse(&collector);
  TypeCounter counter;
  bool ok = true;
  for (const glslang::TIntermSymbol* s : collector.symbols) {
    const TType& type = s->getType();
    const glslang::TStorageQualifier storage = type.getQualifier().storage;
    const std::string name = s->getName().c_str();
    if (type.getQualifier().builtIn != glslang::EbvNone || name.rfind("gl_", 0) == 0) continue;
    Diagnostic d;
    d.file = fileName;
    if (isOwn(storage) && counter.registers(type) > limits.maxTemporaryRegisters) {
      // A local's first appearance in the tree: its declaration, or its first use.
      d.line = s->getLoc().line;
      d.column = s->getLoc().column;
      d.message = "variable '" + name + "' needs " + std::to_string(counter.registers(type)) +
                  " temporary registers, over the limit maxTemporaryRegisters = " +
                  std::to_string(limits.maxTemporaryRegisters);
    } else if (isInterface(storage) && counter.entries(type) > limits.maxReflectionEntries) {
      const std::string glName = type.getBasicType() == glslang::EbtBlock ? type.getTypeName().c_str() : name;
      locateDeclaration(source, glName, d.line, d.column);
      d.message = "'" + glName + "' flattens into " + std::to_string(counter.entries(type)) +
                  " interface entries, over the limit maxReflectionEntries = " +
                  std::to_string(limits.maxReflectionEntries);
    } else {
      continue;
    }
    diagnostics.push_back(std::move(d));
    ok = false;
  }
  return ok;
}

}  // namespace lanevm::compiler
