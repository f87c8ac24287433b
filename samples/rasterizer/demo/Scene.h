// The demo scene as data, the same for both renderers that draw it: this
// sample's rasterizer on lanevm (LanevmRender.cpp) and OpenGL ES 2.0 on
// Mesa (MesaRender.cpp), so that the two pictures can be compared.
#pragma once

#include <string>
#include <vector>

#include "Raster.h"

namespace demo {

struct Attribute {
  std::string name;
  int size;  // components a vertex
  std::vector<float> data;
};

// Any uniform by GL name; each renderer converts the numbers to its type.
struct Uniform {
  std::string name;
  std::vector<double> values;
};

// RGBA8 level 0 of a 2D texture or of each cube face (GL's order), with
// every lower level generated (glGenerateMipmap) when `mipmap` is set.
struct Texture {
  bool cube = false;
  int size = 0;  // width and height
  std::vector<std::vector<uint8_t>> faces;
  bool mipmap = false;
  int minFilter = 0x2601, magFilter = 0x2601;  // GL's numbers
  int wrap = 0x2901;
};

struct Draw {
  std::string name;  // what it shows, for the demo's log
  size_t program;    // into Scene::programs
  std::vector<Attribute> attributes;
  std::vector<uint16_t> indices;  // empty: vertices 0 .. count - 1
  raster::Primitive mode = raster::Primitive::Triangles;
  size_t count = 0;
  std::vector<Uniform> uniforms;
  std::vector<std::pair<std::string, size_t>> samplers;  // sampler uniform, texture; units in order
  raster::RenderState state;
};

struct Program {
  std::string vertexFile, fragmentFile;  // names, for messages
  std::string vertex, fragment;          // sources
};

struct Scene {
  int width = 0, height = 0;
  float clear[4] = {0, 0, 0, 1};
  std::vector<Program> programs;
  std::vector<Texture> textures;
  std::vector<Draw> draws;
};

// The seed's shaders together: a skinned, spot-lit, textured, fogged figure,
// a spot-lit floor, textured
// and fogged objects lit by the GLES 1.1 fixed-function shader, an
// environment-mapped sphere, a sphere in directional light, a mipmapped
// receding billboard, points and lines. `samplesDir` is samples/ (seed vertex
// shaders in shaders/, the demo's fragment shaders in
// rasterizer/shaders/). Throws std::runtime_error if a file is missing.
Scene makeDemoScene(int width, int height, const std::string& samplesDir);

// A file's whole text; throws std::runtime_error naming it if it cannot be read.
std::string readFile(const std::string& path);

}  // namespace demo
