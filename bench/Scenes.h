// The data each seed shader is benchmarked on, described by GL name so that
// lanevm and Mesa (bench/mesa) are given exactly the same draw: a camera,
// lights and materials of the kind a real scene has (the branches then go
// the way they would in a real frame), and vertices on a sphere.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace lanevm::bench {

struct UniformSetting {
  std::string name;             // a GL name: "light.direction", "matrix_palette" (the whole array)
  std::vector<double> values;   // every component, arrays flattened
};

struct AttributeStream {
  std::string name;
  int components = 4;
  std::vector<float> data;  // `components` floats per vertex, vertex after vertex
};

struct Scene {
  std::string shader;  // a file in samples/shaders, or the name of a generated shader
  std::string source;  // the generated shader's GLSL; empty: read `shader` from samples/shaders
  std::vector<UniformSetting> uniforms;
  std::vector<AttributeStream> attributes;
  size_t count = 0;
};

// The seed shaders every benchmark runs, in report order.
const std::vector<std::string>& seedVertexShaders();

// `count` vertices for `shader` (one of seedVertexShaders()); the same
// arguments always give the same scene.
Scene makeScene(const std::string& shader, size_t count);

// The divergence benchmark's shaders (bench_divergence.cpp, and Mesa's
// peers on the same axes): an if/else on a per-vertex attribute ("branch"),
// its two sides alone ("then", "else"), the same if on a uniform
// ("uniform"), and loops with a constant, a uniform and a per-vertex trip
// count.
const std::vector<std::string>& divergenceVariants();

// `count` vertices for a divergence variant: `mixedFraction` of the blocks
// of 32 vertices (the widest batch, AVX-512's) get a random branch condition
// per vertex; the rest one condition for all 32, so that narrower batches
// are coherent too. u_take is true and u_n 100.
Scene makeDivergenceScene(const std::string& variant, double mixedFraction, size_t count);

}  // namespace lanevm::bench
