// Mesa's vertex processing on the same scenes as lanevm's benchmarks
// (bench/Scenes.h): headless through EGL's surfaceless platform, outputs
// captured with transform feedback and the rasterizer discarded. The driver
// is Mesa's choice from the environment: GALLIUM_DRIVER=llvmpipe (the LLVM
// JIT) or softpipe (the interpreter); scripts/bench.sh runs this binary once
// for each. Before timing, every shader's captured outputs are compared
// with lanevm's, so that both are known to do the same work.
//
// Two things Mesa needs: a bound framebuffer object even with rasterizer
// discard on a surfaceless context (a 1x1 one), and independent triangles
// rather than points (softpipe sends points through its point-sprite stage).
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GLES3/gl3.h>

#include <algorithm>
#include <bit>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <map>

#include "MesaGles.h"
#include "bench/BenchSupport.h"

namespace {

// True when GL has reported no error; otherwise false, with `what` failed.
bool noGlError(const char* what, std::string& error) {
  if (glGetError() == GL_NO_ERROR) return true;
  error = what;
  return false;
}

using namespace lanevm;

constexpr size_t kVertices = 1000000 / 3 * 3;  // whole triangles
// Whole triangles and whole periods of the divergence scenes' pattern (64
// blocks of 32 vertices), and long enough that Mesa's cost per draw fades.
constexpr size_t kDivergenceVertices = 3 * 32 * 64 * 16;

const char* const kPassThrough = "attribute vec4 a_position;\nvoid main() { gl_Position = a_position; }\n";
// A program's two shaders must share a language version.
const char* const kFragment = "precision mediump float;\nvoid main() { gl_FragColor = vec4(1.0); }\n";
const char* const kFragment300 =
    "#version 300 es\nprecision mediump float;\nout vec4 colour;\nvoid main() { colour = vec4(1.0); }\n";

std::string driverName;  // from GL_RENDERER: "llvmpipe", "softpipe"

bool initialise(std::string& error) {
  if (!demo::makeSurfacelessGlesContext(error)) return false;
  const std::string renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  for (char c : renderer) {
    if (!std::isalnum(static_cast<unsigned char>(c))) break;
    driverName += char(std::tolower(static_cast<unsigned char>(c)));
  }
  benchmark::AddCustomContext("mesa_" + driverName,
                              renderer + ", " + reinterpret_cast<const char*>(glGetString(GL_VERSION)));
  GLuint framebuffer, colour;
  glGenFramebuffers(1, &framebuffer);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  glGenRenderbuffers(1, &colour);
  glBindRenderbuffer(GL_RENDERBUFFER, colour);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, 1, 1);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour);
  glEnable(GL_RASTERIZER_DISCARD);
  return true;
}

// One scene on Mesa: its program with transform feedback of `varyings`,
// uniforms set by name, one buffer per attribute.
struct MesaDraw {
  GLuint program = 0, vertexArray = 0, capture = 0;
  size_t captureFloats = 0;  // per vertex
};

bool setUniforms(GLuint program, const bench::Scene& scene, std::string& error) {
  const std::map<std::string, GLenum> types = demo::activeUniformTypes(program);
  for (const auto& u : scene.uniforms) {
    const auto t = types.find(u.name);
    if (t == types.end()) continue;  // inactive in Mesa's compile
    if (!demo::setUniformNumbers(glGetUniformLocation(program, u.name.c_str()), t->second, u.values)) {
      error = "uniform " + u.name + " has a type this harness does not set";
      return false;
    }
  }
  return noGlError("setting the uniforms failed", error);
}

bool prepare(const bench::Scene& scene, const std::string& source, const std::vector<std::string>& varyings,
             MesaDraw& d, std::string& error) {
  const char* fragment = source.rfind("#version 300 es", 0) == 0 ? kFragment300 : kFragment;
  const GLuint vs = demo::compileShader(GL_VERTEX_SHADER, source, "Mesa does not compile it", error);
  const GLuint fs = demo::compileShader(GL_FRAGMENT_SHADER, fragment, "Mesa does not compile it", error);
  if (!error.empty()) return false;
  d.program = glCreateProgram();
  glAttachShader(d.program, vs);
  glAttachShader(d.program, fs);
  std::vector<const char*> names;
  for (const auto& v : varyings) names.push_back(v.c_str());
  glTransformFeedbackVaryings(d.program, GLsizei(names.size()), names.data(), GL_INTERLEAVED_ATTRIBS);
  glLinkProgram(d.program);
  GLint ok = 0;
  glGetProgramiv(d.program, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048] = {};
    glGetProgramInfoLog(d.program, sizeof log, nullptr, log);
    error = std::string("Mesa does not link it: ") + log;
    return false;
  }
  glUseProgram(d.program);
  if (!setUniforms(d.program, scene, error)) return false;
  glGenVertexArrays(1, &d.vertexArray);
  glBindVertexArray(d.vertexArray);
  for (const auto& a : scene.attributes) {
    const GLint location = glGetAttribLocation(d.program, a.name.c_str());
    if (location < 0) continue;
    GLuint buffer;
    glGenBuffers(1, &buffer);
    glBindBuffer(GL_ARRAY_BUFFER, buffer);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(a.data.size() * sizeof(float)), a.data.data(), GL_STATIC_DRAW);
    glVertexAttribPointer(GLuint(location), a.components, GL_FLOAT, GL_FALSE, 0, nullptr);
    glEnableVertexAttribArray(GLuint(location));
  }
  GLint captured = 0;
  glGetProgramiv(d.program, GL_TRANSFORM_FEEDBACK_VARYINGS, &captured);
  for (GLint i = 0; i < captured; ++i) {
    GLsizei size;
    GLenum type;
    char name[256];
    glGetTransformFeedbackVarying(d.program, GLuint(i), sizeof name, nullptr, &size, &type, name);
    d.captureFloats += size_t(size) * (type == GL_FLOAT ? 1 : type == GL_FLOAT_VEC2 ? 2 : type == GL_FLOAT_VEC3 ? 3 : 4);
  }
  glGenBuffers(1, &d.capture);
  glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, d.capture);
  glBufferData(GL_TRANSFORM_FEEDBACK_BUFFER, GLsizeiptr(scene.count * d.captureFloats * sizeof(float)), nullptr,
               GL_DYNAMIC_COPY);
  return noGlError("setting up the draw failed", error);
}

void draw(size_t count) {
  glBeginTransformFeedback(GL_TRIANGLES);
  glDrawArrays(GL_TRIANGLES, 0, GLsizei(count));
  glEndTransformFeedback();
  glFinish();
}

// lanevm's outputs (interleaved in the order of its outputs, which is the
// order the varyings are captured in) on the scalar reference, compared on
// the first vertices.
bool sameAsLanevm(const bench::Scene& scene, const MesaDraw& d, std::string& error) {
  const auto reference = bench::prepareDraw(scene, "scalar");
  if (d.captureFloats != reference->outputFloats) {
    error = "Mesa captures a different number of outputs";
    return false;
  }
  const size_t checked = std::min<size_t>(scene.count, 3000) / 3 * 3;
  reference->state->draw(LVM_STAGE_VERTEX, 0, checked);
  draw(checked);
  const auto* got = static_cast<const float*>(
      glMapBufferRange(GL_TRANSFORM_FEEDBACK_BUFFER, 0, GLsizeiptr(checked * d.captureFloats * 4), GL_MAP_READ_BIT));
  if (!got) {
    error = "cannot read back the captured outputs";
    return false;
  }
  bool same = true;
  for (size_t i = 0; i < checked * d.captureFloats && same; ++i) {
    const float e = reference->outputs[i];
    same = std::fabs(got[i] - e) <= 2e-3f * (1.0f + std::fabs(e));
    if (!same) error = "Mesa's output " + std::to_string(i) + " is " + std::to_string(got[i]) + ", lanevm's " + std::to_string(e);
  }
  glUnmapBuffer(GL_TRANSFORM_FEEDBACK_BUFFER);
  return same;
}

// One scene on Mesa, its outputs first checked against lanevm's.
void runMesa(benchmark::State& state, const bench::Scene& scene) {
  const std::string source = scene.source.empty() ? bench::readSample(scene.shader) : scene.source;
  std::vector<std::string> varyings;
  {
    Context context(1);
    const Program program(context, Shader::glsl(source, scene.shader));
    for (const auto& o : program.outputs(LVM_STAGE_VERTEX))
      for (uint32_t e = 0; e < std::max(1u, o.array_size); ++e)
        varyings.push_back(o.array_size ? std::string(o.name) + "[" + std::to_string(e) + "]" : std::string(o.name));
  }
  MesaDraw d;
  std::string error;
  if (!prepare(scene, source, varyings, d, error) || !sameAsLanevm(scene, d, error)) {
    state.SkipWithError(error.c_str());
    return;
  }
  for (auto _ : state) draw(scene.count);
  state.counters["vertices/s"] =
      benchmark::Counter(double(scene.count) * double(state.iterations()), benchmark::Counter::kIsRate);
  glDeleteProgram(d.program);
}

bench::Scene seedScene(const std::string& shader) {
  if (shader != "passthrough.vert") return bench::makeScene(shader, kVertices);
  bench::Scene transform = bench::makeScene("transform.vert", kVertices);
  return bench::Scene{shader, kPassThrough, {}, {transform.attributes.front()}, kVertices};
}

// lanevm's AVX2 backend on the same scene in this same process, its
// repetitions interleaved with Mesa's: the ratio to Mesa pairs figures
// taken side by side, not minutes apart in another binary.
void runLanevm(benchmark::State& state, std::string shader) {
  const auto d = bench::prepareDraw(bench::makeScene(shader, kVertices), "avx2");
  if (!d) return state.SkipWithError("this CPU lacks AVX2");
  bench::runDraws(state, *d);
}

// ---------------------------------------------------------------- fragments

// A fragment scene on Mesa: the program, its textures and the triangle,
// drawn into a viewport-sized RGBA8 framebuffer of its own.
struct MesaFragments {
  GLuint program = 0, vertexArray = 0, framebuffer = 0;
  std::vector<GLuint> textures;
};

bool prepareFragments(const bench::FragmentScene& scene, MesaFragments& d, std::string& error) {
  const GLuint vs = demo::compileShader(GL_VERTEX_SHADER, scene.vertexSource, "Mesa does not compile it", error);
  const GLuint fs = demo::compileShader(GL_FRAGMENT_SHADER, scene.fragmentSource, "Mesa does not compile it", error);
  if (!error.empty()) return false;
  d.program = glCreateProgram();
  glAttachShader(d.program, vs);
  glAttachShader(d.program, fs);
  glLinkProgram(d.program);
  GLint ok = 0;
  glGetProgramiv(d.program, GL_LINK_STATUS, &ok);
  if (!ok) {
    error = "Mesa does not link it";
    return false;
  }
  glUseProgram(d.program);
  const std::map<std::string, GLenum> types = demo::activeUniformTypes(d.program);
  for (const auto& u : scene.uniforms)
    if (types.count(u.name)) demo::setUniformNumbers(glGetUniformLocation(d.program, u.name.c_str()), types.at(u.name), u.values);
  for (size_t unit = 0; unit < scene.textures.size(); ++unit) {
    const bench::FragmentTexture& t = scene.textures[unit];
    const GLenum target = t.cube ? GL_TEXTURE_CUBE_MAP : GL_TEXTURE_2D;
    GLuint texture;
    glGenTextures(1, &texture);
    d.textures.push_back(texture);
    glActiveTexture(GLenum(GL_TEXTURE0 + unit));
    glBindTexture(target, texture);
    for (size_t f = 0; f < t.faces.size(); ++f)
      glTexImage2D(t.cube ? GLenum(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f) : GL_TEXTURE_2D, 0, GL_RGBA8, GLsizei(t.size),
                   GLsizei(t.size), 0, GL_RGBA, GL_UNSIGNED_BYTE, t.faces[f].data());
    glTexParameteri(target, GL_TEXTURE_MIN_FILTER, t.mipmapped ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR);
    glTexParameteri(target, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    if (t.cube) {
      glTexParameteri(target, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
      glTexParameteri(target, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    }
    if (t.mipmapped) glGenerateMipmap(target);
    glUniform1i(glGetUniformLocation(d.program, t.sampler.c_str()), GLint(unit));
  }
  glGenVertexArrays(1, &d.vertexArray);
  glBindVertexArray(d.vertexArray);
  GLuint buffer;
  glGenBuffers(1, &buffer);
  glBindBuffer(GL_ARRAY_BUFFER, buffer);
  glBufferData(GL_ARRAY_BUFFER, sizeof bench::kFullScreenTriangle, bench::kFullScreenTriangle, GL_STATIC_DRAW);
  const GLint location = glGetAttribLocation(d.program, "a_position");
  glVertexAttribPointer(GLuint(location), 4, GL_FLOAT, GL_FALSE, 0, nullptr);
  glEnableVertexAttribArray(GLuint(location));
  GLuint color;
  glGenFramebuffers(1, &d.framebuffer);
  glBindFramebuffer(GL_FRAMEBUFFER, d.framebuffer);
  glGenRenderbuffers(1, &color);
  glBindRenderbuffer(GL_RENDERBUFFER, color);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, bench::kFragmentViewport, bench::kFragmentViewport);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color);
  glViewport(0, 0, bench::kFragmentViewport, bench::kFragmentViewport);
  return noGlError("setting up the draw failed", error);
}

void drawFragments() {
  glDisable(GL_RASTERIZER_DISCARD);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glFinish();
  glEnable(GL_RASTERIZER_DISCARD);
}

// Mesa's picture against lanevm's plane path (on the reference backend's
// bits), as the rasterizer's Mesa oracle compares: both filter textures
// their own way, so the tolerance is the oracle's, 35 dB.
bool sameFragmentsAsLanevm(const bench::FragmentScene& scene, std::string& error) {
  const auto reference = bench::prepareFragmentDraw(scene, "scalar");
  reference->drawPlanes();
  const std::vector<uint8_t> want = reference->picture();
  std::vector<uint8_t> got(want.size());
  drawFragments();
  glReadPixels(0, 0, bench::kFragmentViewport, bench::kFragmentViewport, GL_RGBA, GL_UNSIGNED_BYTE, got.data());
  double squares = 0;
  for (size_t i = 0; i < got.size(); ++i) squares += (double(got[i]) - want[i]) * (double(got[i]) - want[i]);
  const double mse = squares / double(got.size()), psnr = mse == 0 ? 99.0 : 10.0 * std::log10(255.0 * 255.0 / mse);
  if (psnr < 35.0) {
    error = "Mesa's picture differs from lanevm's: " + std::to_string(psnr) + " dB";
    return false;
  }
  return true;
}

void runMesaFragments(benchmark::State& state, size_t index) {
  const bench::FragmentScene& scene = bench::fragmentScenes()[index];
  MesaFragments d;
  std::string error;
  if (!prepareFragments(scene, d, error) || !sameFragmentsAsLanevm(scene, error)) {
    state.SkipWithError(error.c_str());
    return;
  }
  for (auto _ : state) drawFragments();
  state.counters["fragments/s"] = benchmark::Counter(double(bench::kFragmentViewport) * bench::kFragmentViewport *
                                                         double(state.iterations()),
                                                     benchmark::Counter::kIsRate);
  glDeleteProgram(d.program);
  glDeleteTextures(GLsizei(d.textures.size()), d.textures.data());
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

// lanevm's plane path on AVX2 beside it, in this same process.
void runLanevmFragments(benchmark::State& state, size_t index) {
  const auto d = bench::prepareFragmentDraw(bench::fragmentScenes()[index], "avx2");
  if (!d) return state.SkipWithError("this CPU lacks AVX2");
  bench::runFragmentDraws(state, *d, true);
}

}  // namespace

int main(int argc, char** argv) {
  std::string error;
  if (!initialise(error)) {
    std::printf("Mesa peers skipped: %s\n", error.c_str());
    return 0;
  }
  std::vector<std::string> shaders = bench::seedVertexShaders();
  shaders.insert(shaders.begin(), "passthrough.vert");
  const std::string count = "/" + std::to_string(kVertices);
  for (const std::string& s : shaders) {
    benchmark::RegisterBenchmark((s + "/mesa-" + driverName + count).c_str(),
                                 [s](benchmark::State& state) { runMesa(state, seedScene(s)); })
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
    if (s != "passthrough.vert")
      benchmark::RegisterBenchmark((s + "/avx2-beside-" + driverName + count).c_str(), runLanevm, s)
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime();
  }
  // The divergence plot's curves: Mesa runs both sides of every branch.
  for (const std::string v : {"branch", "then", "else"})
    for (double p : v == "branch" ? std::vector<double>{0.0, 0.125, 0.5, 1.0} : std::vector<double>{0.0}) {
      const std::string name = "divergence/mesa-" + driverName + "/" +
                               (v == "branch" ? "mixed:" + std::to_string(p).substr(0, 5) : v);
      benchmark::RegisterBenchmark(name.c_str(), [v, p](benchmark::State& state) {
        runMesa(state, bench::makeDivergenceScene(v, p, kDivergenceVertices));
      })->Unit(benchmark::kMicrosecond)->UseRealTime();
    }
  // Fragments: one thread's shading (scripts/bench.sh runs these with LP_NUM_THREADS=1).
  const std::string viewport = "/" + std::to_string(bench::kFragmentViewport);
  for (size_t k = 0; k < bench::fragmentScenes().size(); ++k) {
    const std::string name = "fragments/" + bench::fragmentScenes()[k].name;
    benchmark::RegisterBenchmark((name + "/mesa-" + driverName + viewport).c_str(), runMesaFragments, k)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
    benchmark::RegisterBenchmark((name + "/planes-avx2-beside-" + driverName + viewport).c_str(), runLanevmFragments, k)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
