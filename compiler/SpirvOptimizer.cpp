#include "compiler/SpirvOptimizer.h"

#include <spirv-tools/optimizer.hpp>

namespace lanevm::compiler {

bool optimizeSpirv(std::vector<uint32_t>& spirv, std::string& error) {
  spvtools::Optimizer optimizer(SPV_ENV_UNIVERSAL_1_0);
  optimizer.SetMessageConsumer([&](spv_message_level_t level, const char*, const spv_position_t&,
                                   const char* text) {
    if (level <= SPV_MSG_ERROR && error.empty()) error = text;
  });
  // The standard performance recipe inlines, builds SSA, folds and removes
  // dead code; full unrolling of constant-trip loops runs in between, and the
  // recipe again after it to fold what unrolling exposed.
  optimizer.RegisterPerformancePasses();
  optimizer.RegisterPass(spvtools::CreateLoopUnrollPass(true));
  optimizer.RegisterPerformancePasses();
  spvtools::OptimizerOptions options;
  options.set_run_validator(false);  // the loose-uniform dialect; validated by the caller
  std::vector<uint32_t> out;
  if (!optimizer.Run(spirv.data(), spirv.size(), &out, options)) {
    if (error.empty()) error = "SPIR-V optimisation failed";
    return false;
  }
  spirv = std::move(out);
  return true;
}

}  // namespace lanevm::compiler
