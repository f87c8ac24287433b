// lanevm_scene_data SHADER COUNT: a benchmark scene (bench/Scenes.h) as
// `lanevm run`'s DATA.json, so that the scenes' uniforms and vertices drive
// other runs too (scripts/test-arm64.sh compares backends on them).
#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "bench/Scenes.h"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: lanevm_scene_data SHADER COUNT\n");
    return 2;
  }
  try {
    const lanevm::bench::Scene scene = lanevm::bench::makeScene(argv[1], std::strtoul(argv[2], nullptr, 10));
    nlohmann::json data = {{"count", scene.count}};
    for (const auto& u : scene.uniforms) data["uniforms"][u.name] = u.values;
    for (const auto& a : scene.attributes) {
      nlohmann::json& rows = data["attributes"][a.name] = nlohmann::json::array();
      for (size_t v = 0; v < scene.count; ++v)
        rows.push_back(std::vector<float>(a.data.begin() + long(v * size_t(a.components)),
                                          a.data.begin() + long((v + 1) * size_t(a.components))));
    }
    std::puts(data.dump().c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "lanevm_scene_data: %s\n", e.what());
    return 1;
  }
  return 0;
}
