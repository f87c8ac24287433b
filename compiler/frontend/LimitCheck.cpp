#include "compiler/frontend/LimitCheck.h"

#include "compiler/frontend/DiagnosticLocator.h"
#include "compiler/frontend/Packing.h"

namespace lanevm::compiler {

namespace {

// Only statically used variables count against a limit, as in GLSL ES 1.00
// Appendix A.7.
std::vector<Variable> used(const std::vector<Variable>& variables) {
  std::vector<Variable> out;
  for (const auto& v : variables)
    if (v.staticallyUsed) out.push_back(v);
  return out;
}

struct LimitReport {
  std::string_view source;
  const std::string& file;
  Diagnostics& diagnostics;

  // Reported at the declaration of the last variable, the one that no
  // longer fits (declaration order is the order a reader adds them up).
  void over(const char* limitName, const char* what, uint64_t count, int maximum,
            const std::vector<Variable>& counted) {
    if (count <= static_cast<uint64_t>(maximum)) return;
    Diagnostic d;
    d.file = file;
    if (!counted.empty()) {
      const std::string& name = counted.back().name;
      locateDeclaration(source, name.substr(0, name.find_first_of(".[")), d.line, d.column);
    }
    d.message = std::string(limitName) + " exceeded: the shader uses " + std::to_string(count) + " " +
                what + ", the maximum is " + std::to_string(maximum);
    diagnostics.push_back(std::move(d));
  }
};

}  // namespace

void checkLimits(const Reflection& r, const Limits& limits, std::string_view source,
                 const std::string& fileName, Diagnostics& diagnostics) {
  LimitReport report{source, fileName, diagnostics};
  const bool vertex = r.stage == Stage::Vertex;

  if (vertex) {
    const auto attributes = used(r.attributes);
    uint64_t slots = 0;
    for (const auto& a : attributes) slots += uint64_t(a.type.columns) * a.elements();
    report.over("gl_MaxVertexAttribs", "attribute slots", slots, limits.maxVertexAttribs, attributes);
  }

  const auto uniforms = used(r.uniforms);
  if (vertex)
    report.over("gl_MaxVertexUniformVectors", "uniform vectors", packedRows(uniforms),
                limits.maxVertexUniformVectors, uniforms);
  else
    report.over("gl_MaxFragmentUniformVectors", "uniform vectors", packedRows(uniforms),
                limits.maxFragmentUniformVectors, uniforms);

  const auto varyings = used(vertex ? r.varyingsOut : r.varyingsIn);
  report.over("gl_MaxVaryingVectors", "varying vectors", packedRows(varyings),
              limits.maxVaryingVectors, varyings);

  const auto samplers = used(r.samplers);
  uint64_t units = 0;
  for (const auto& s : samplers) units += s.elements();
  if (vertex)
    report.over("gl_MaxVertexTextureImageUnits", "sampler units", units,
                limits.maxVertexTextureImageUnits, samplers);
  else
    report.over("gl_MaxTextureImageUnits", "sampler units", units, limits.maxTextureImageUnits, samplers);
}

}  // namespace lanevm::compiler
