// What the benchmark files share: reading the seed shaders, drawing a scene
// through the public API as an embedder would, and reporting vertices per
// second.
#pragma once

#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bench/FragmentScenes.h"
#include "bench/Scenes.h"
#include "lanevm/lanevm.hpp"

namespace lanevm::bench {

std::string readSample(const std::string& name);

// A scene ready to draw through the API: the scene's attributes interleaved
// in one vertex buffer, every output of the program interleaved in one
// output buffer, the uniforms set by GL name. The native baselines read and
// write the same two buffers.
struct ApiDraw {
  std::optional<Context> context;
  std::optional<Program> program;
  std::optional<State> state;
  std::vector<float> vertices, outputs;
  size_t vertexFloats = 0, outputFloats = 0, count = 0;
  std::map<std::string, size_t> inputOffset, outputOffset;  // floats into a vertex
};

// The scene on `backend` ("avx2") with `threads`; nullopt when this CPU
// lacks the backend. A scene the program does not accept stops the run.
std::unique_ptr<ApiDraw> prepareDraw(const Scene& scene, const char* backend, uint32_t threads = 1, uint32_t flags = 0);

// A uniform's values as the scene sets them; a missing one stops the run.
const std::vector<double>& sceneUniform(const Scene& scene, const std::string& name);

// Puts the CPU's model and the backends it can run into the benchmark
// output's context, for the report's title.
void describeMachine();

// Draws all the scene's vertices per iteration and reports vertices/s.
void runDraws(benchmark::State& state, ApiDraw& draw);

// Draws the viewport per iteration, by planes or rows, and reports fragments/s.
void runFragmentDraws(benchmark::State& state, FragmentDraw& draw, bool planes);

}  // namespace lanevm::bench
