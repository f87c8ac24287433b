// The core library's shaderCompiler(): none. Programs come from .lvm files.
#include "runtime/ShaderCompiler.h"

namespace lanevm::runtime {

const ShaderCompiler* shaderCompiler() { return nullptr; }

}  // namespace lanevm::runtime
