// `lanevm run`'s files, through the public API: DATA.json in (count,
// inputs, uniforms, textures), the outputs out. Every mistake in the input is an
// error naming the key; a name the shader declares but the optimiser
// removed is inactive, and its data is ignored, as GL ignores it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "lanevm/lanevm.hpp"

namespace lanevm::tools {

class RunData {
 public:
  // Parses `text` and sets the state's uniforms, the stage's inputs and the
  // textures (made in `context`, the program's) from it; the input buffers
  // and the textures live in this object, so it must outlive the draw.
  // With `ignoreUnknown`, data for a name the program does not declare is
  // ignored too (as for one stage of a program whose data names both's).
  bool read(const std::string& text, Context& context, const Program& program, State& state, lvm_stage stage,
            size_t maxCount, std::string& error, bool ignoreUnknown = false);
  size_t count() const { return count_; }

 private:
  bool readTextures(const nlohmann::json& list, Context& context, const Program& program, State& state,
                    std::string& error, bool ignoreUnknown);

  std::vector<std::vector<uint32_t>> buffers_;
  std::vector<Texture> textures_;
  size_t count_ = 0;
};

// Runs `count` invocations of the stage with every output written to a
// buffer of its own, and formats them: {"count": N, "outputs": {...}} with
// floats written so that they read back to the same float32 (NaN and the
// infinities as the strings "nan", "inf", "-inf"), and "discarded" for a
// fragment shader.
bool runAndWrite(const Program& program, State& state, lvm_stage stage, size_t count, std::string& json,
                 std::string& error);

}  // namespace lanevm::tools
