#include "compiler/frontend/LowpVariables.h"

#include <map>

#include <glslang/MachineIndependent/localintermediate.h>

namespace lanevm::compiler {

namespace {

class PrecisionCollector : public glslang::TIntermTraverser {
 public:
  std::map<std::string, bool> allLowp;  // name -> every declaration lowp
  void visitSymbol(glslang::TIntermSymbol* s) override {
    const glslang::TType& t = s->getType();
    if (t.getBasicType() != glslang::EbtFloat && t.getBasicType() != glslang::EbtSampler) return;
    const bool lowp = t.getQualifier().precision == glslang::EpqLow;
    const auto [it, added] = allLowp.emplace(s->getName().c_str(), lowp);
    if (!added) it->second = it->second && lowp;
  }
};

}  // namespace

std::set<std::string> lowpVariables(const glslang::TIntermediate& ast) {
  PrecisionCollector collector;
  if (ast.getTreeRoot() != nullptr) ast.getTreeRoot()->traverse(&collector);
  std::set<std::string> names;
  for (const auto& [name, lowp] : collector.allLowp)
    if (lowp && !name.empty()) names.insert(name);
  return names;
}

}  // namespace lanevm::compiler
