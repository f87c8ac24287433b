// lanevm-demo: the demo scene on the rasterizer, to a PNG, with its frame
// time on one thread and on all of them; and the checks against Mesa's
// picture of the same scene and against the reviewed reference image.
//
//   lanevm-demo --out demo.png --bench
//   lanevm-demo --width 320 --height 180 --compare-mesa diff.png
//   lanevm-demo --width 320 --height 180 --compare reference/demo-320x180.png
//
// The checks exit 0 when the pictures agree within the tolerance (against
// Mesa: PSNR at least 35 dB and at most 0.5% of pixels off by more than
// 8/255; against the reference: 45 dB and 0.1%), 1 when they do not, and
// 77 (CTest's skip) when there is no Mesa to draw with.
#include <CLI/CLI.hpp>

#include <chrono>
#include <cmath>
#include <stdexcept>
#include <cstdio>
#include <cstring>
#include <thread>

#include "Compare.h"
#include "LanevmRender.h"
#include "Scene.h"
#if LANEVM_DEMO_MESA
#include "MesaProcess.h"
#include "MesaRender.h"
#endif

namespace {

// Against Mesa: another rasterizer, another texture filter, another
// compiler. Against the reference: our own picture from a reviewed commit,
// so a change shows sooner.
struct Tolerance {
  double minPsnr, maxFractionOff;
};
constexpr Tolerance kAgainstMesa{35.0, 0.005}, kAgainstReference{45.0, 0.001};
constexpr int kThreshold = 8;

// One renderer's frames at one size and thread count, best kept.
struct Best {
  double milliseconds = 1e30;
  void add(double ms) { milliseconds = std::min(milliseconds, ms); }
};

// lanevm's frame beside llvmpipe's (LP_NUM_THREADS matching), at the two
// sizes the targets name, on one thread and on all: after a first frame
// each (it warms caches and pages, and makes Mesa compile its shader
// variants), `frames` frames each, alternating, the best kept. A frame is
// what an application waits for: the clear, every draw, the finish.
int benchmark([[maybe_unused]] const std::string& self, const std::string& samples, const char* backend, int frames) {
  const unsigned all = std::max(1u, std::thread::hardware_concurrency());
  struct Row {
    int width, height;
    unsigned threads;
    Best lanevm, mesa;
    bool hasMesa = false;
  };
  std::vector<Row> rows;
  std::string backendName, mesaName = "llvmpipe", mesaMissing;
  for (const auto& [width, height] : {std::pair{960, 540}, std::pair{1920, 1080}}) {
    const demo::Scene scene = demo::makeDemoScene(width, height, samples);
    raster::Framebuffer fb(width, height);
    for (unsigned threads : {1u, all}) {
      if (threads == 1 && all == 1 && !rows.empty() && rows.back().width == width) continue;
      Row& row = rows.emplace_back(Row{width, height, threads, {}, {}});
      lanevm::Context context(threads, backend);
      backendName = context.backend();
      demo::LanevmScene lanevmScene(context, scene);
      raster::Renderer renderer(context);
      lanevmScene.render(renderer, fb);
#if LANEVM_DEMO_MESA
      demo::MesaProcess mesa({self, "--serve-mesa-frames", "--width", std::to_string(width), "--height",
                              std::to_string(height), "--samples", samples},
                             threads);
      row.hasMesa = mesa.ready(mesaName, mesaMissing);
#else
      mesaMissing = "built without EGL and GLES";
#endif
      for (int f = 0; f < frames; ++f) {
        const auto start = std::chrono::steady_clock::now();
        lanevmScene.render(renderer, fb);
        row.lanevm.add(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
#if LANEVM_DEMO_MESA
        if (row.hasMesa) {
          const double ms = mesa.frame();
          if (ms < 0) {
            row.hasMesa = false;
            mesaMissing = "the Mesa process failed";
          }
          row.mesa.add(ms);
        }
#endif
      }
    }
  }
  std::printf("frame time, best of %d after a first: lanevm (%s backend) beside %s (LP_NUM_THREADS as threads)\n",
              frames, backendName.c_str(), mesaName.c_str());
  std::printf("  size       threads    lanevm   llvmpipe   lanevm's speed\n");
  for (const Row& r : rows) {
    std::printf("  %-10s %7u %7.2f ms", (std::to_string(r.width) + "x" + std::to_string(r.height)).c_str(), r.threads,
                r.lanevm.milliseconds);
    if (r.hasMesa) std::printf(" %7.2f ms   %5.2fx\n", r.mesa.milliseconds, r.mesa.milliseconds / r.lanevm.milliseconds);
    else std::printf("          -        -\n");
  }
  if (!mesaMissing.empty()) std::printf("  llvmpipe: %s\n", mesaMissing.c_str());
  if (rows.size() == 4) {
    const Row &one = rows[2], &many = rows[3];
    std::printf("%u threads against 1 at 1920x1080: lanevm %.2fx", all, one.lanevm.milliseconds / many.lanevm.milliseconds);
    if (one.hasMesa && many.hasMesa) std::printf(", llvmpipe %.2fx", one.mesa.milliseconds / many.mesa.milliseconds);
    std::printf("\n");
  }
  return 0;
}

int check(const char* against, const Tolerance& tolerance, const std::vector<uint8_t>& ours,
          const std::vector<uint8_t>& theirs, int width, int height, const std::string& diffPath) {
  const demo::Difference d = demo::compare(ours, theirs, kThreshold);
  std::string error;
  if (!diffPath.empty() && !raster::writePng(diffPath, width, height, d.image, error)) std::fprintf(stderr, "%s\n", error.c_str());
  const bool ok = d.psnr >= tolerance.minPsnr && d.fractionOff <= tolerance.maxFractionOff;
  std::printf("against %s: PSNR %.2f dB (need >= %.0f), %.3f%% of pixels off by more than %d/255 (need <= %.1f%%): %s\n",
              against, d.psnr, tolerance.minPsnr, 100.0 * d.fractionOff, kThreshold, 100.0 * tolerance.maxFractionOff,
              ok ? "agree" : "DIFFER");
  return ok ? 0 : 1;
}

// shaders/precision_bug.frag twice, side by side: as a desktop computes it
// (every value highp) and with lanevm's precision emulation (mediump at half
// precision, LVM_PROGRAM_EMULATE_PRECISION). Returns the mean difference of
// the two halves, in 8-bit steps.
double precisionDemo(const std::string& samples, int width, int height, const std::string& out) {
  lanevm::Context context(0);
  raster::Renderer renderer(context);
  raster::Framebuffer fb(2 * width, height);
  const float black[4] = {0, 0, 0, 1};
  fb.clear(black);
  const std::string shaders = samples + "/rasterizer/shaders/";
  const std::string vs = demo::readFile(shaders + "precision_bug.vert"), fs = demo::readFile(shaders + "precision_bug.frag");
  const float quad[16] = {-1, -1, 0, 1, 1, -1, 0, 1, -1, 1, 0, 1, 1, 1, 0, 1};
  for (int half = 0; half < 2; ++half) {
    lanevm::Program program(context, lanevm::Shader::glsl(vs, "precision_bug.vert"),
                            lanevm::Shader::glsl(fs, "precision_bug.frag"), LVM_MODE_AUTO,
                            half ? LVM_PROGRAM_EMULATE_PRECISION : 0);
    lanevm::State state(program);
    state.input(LVM_STAGE_VERTEX, "a_position", quad, sizeof quad);
    raster::RenderState render;
    render.viewport = {half * width, 0, width, height};
    renderer.draw(state, program, render, {raster::Primitive::TriangleStrip, 0, 4, nullptr}, fb);
  }
  renderer.finish();
  std::string error;
  if (!out.empty() && !fb.writePng(out, error)) throw std::runtime_error(error);
  double sum = 0;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      for (int c = 0; c < 3; ++c) sum += std::abs(int(fb.pixel(x, y)[c]) - int(fb.pixel(x + width, y)[c]));
  return sum / (3.0 * width * height);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("The demo scene on lanevm's software rasterizer");
  int width = 960, height = 540, frames = 0;  // frames 0: 5 timed, or 1 drawn
  uint32_t threads = 0;
  std::string out, backend, mesaOut, compareMesa, reference, samples = LANEVM_SAMPLES_DIR;
  bool bench = false;
  app.add_option("--width", width, "picture width")->check(CLI::Range(8, 8192));
  app.add_option("--height", height, "picture height")->check(CLI::Range(8, 8192));
  app.add_option("--out", out, "write the picture to this PNG");
  app.add_option("--threads", threads, "threads (0: one a core)");
  app.add_option("--backend", backend, "lanevm backend (default: the best)");
  app.add_flag("--bench", bench,
               "time the frame at 960x540 and 1920x1080, on one thread and on all, beside Mesa's llvmpipe");
  app.add_option("--frames", frames, "frames timed with --bench, the best kept; else frames drawn (for a profiler)")
      ->check(CLI::Range(1, 1000));
  app.add_option("--mesa", mesaOut, "also draw the scene with Mesa's llvmpipe to this PNG");
  app.add_option("--compare-mesa", compareMesa, "compare with Mesa's picture; write the difference image here");
  app.add_option("--compare", reference, "compare with this reference PNG");
  app.add_option("--samples", samples, "the samples/ directory");
  std::string precisionOut;
  app.add_option("--precision-demo", precisionOut,
                 "draw a shader with a precision bug as a desktop and as a mobile GPU computes it, side by side, "
                 "to this PNG; exit 1 if the two halves do not differ");
  uint32_t compareThreads = 0;
  app.add_option("--compare-threads", compareThreads,
                 "draw the scene on one thread and on this many; exit 1 unless colour and depth are the same bits");
  bool serveMesa = false;  // the child that --bench times llvmpipe in
  app.add_flag("--serve-mesa-frames", serveMesa)->group("");
  CLI11_PARSE(app, argc, argv);
  try {
#if LANEVM_DEMO_MESA
    if (serveMesa) return demo::serveMesaFrames(demo::makeDemoScene(width, height, samples));
#endif
    if (!precisionOut.empty()) {
      const double difference = precisionDemo(samples, width / 2, height, precisionOut);
      std::printf("%s: highp on the left, mediump emulated on the right; they differ by %.1f/255 on average\n",
                  precisionOut.c_str(), difference);
      return difference > 2.0 ? 0 : 1;
    }
    const demo::Scene scene = demo::makeDemoScene(width, height, samples);
    const char* backendName = backend.empty() ? nullptr : backend.c_str();
    lanevm::Context context(threads, backendName);
    demo::LanevmScene lanevmScene(context, scene);
    raster::Renderer renderer(context);
    raster::Framebuffer fb(width, height);
    for (int f = 0; f < (bench || !frames ? 1 : frames); ++f) {
      renderer.resetStats();
      lanevmScene.render(renderer, fb);
    }
    std::string error;
    if (!out.empty()) {
      if (!fb.writePng(out, error)) {
        std::fprintf(stderr, "lanevm-demo: %s\n", error.c_str());
        return 1;
      }
      const raster::Stats& s = renderer.stats();
      std::printf("%s: %dx%d, %zu draws, %zu vertices, %zu primitives, %zu fragments, on %s\n", out.c_str(), width,
                  height, scene.draws.size(), s.vertices, s.primitives, s.fragments, context.backend().c_str());
    }
    if (bench) benchmark("/proc/self/exe", samples, backendName, frames ? frames : 5);
    int status = 0;
    if (compareThreads > 0) {
      raster::Framebuffer one(width, height), many(width, height);
      for (auto [threadCount, fbp] : {std::pair{1u, &one}, std::pair{compareThreads, &many}}) {
        lanevm::Context c(threadCount, backendName);
        demo::LanevmScene s(c, scene);
        raster::Renderer r(c);
        s.render(r, *fbp);
      }
      bool same = one.colors() == many.colors();
      for (int y = 0; same && y < height; ++y)
        for (int x = 0; same && x < width; ++x) same = std::memcmp(&one.depth(x, y), &many.depth(x, y), 4) == 0;
      std::printf("1 thread against %u: %s\n", compareThreads, same ? "the same bits" : "DIFFER");
      status |= same ? 0 : 1;
    }
    if (!reference.empty()) {
      int w = 0, h = 0;
      std::vector<uint8_t> rgba;
      if (!raster::readPng(reference, w, h, rgba, error)) {
        std::fprintf(stderr, "lanevm-demo: %s\n", error.c_str());
        return 1;
      }
      if (w != width || h != height) {
        std::fprintf(stderr, "lanevm-demo: %s is %dx%d, not %dx%d\n", reference.c_str(), w, h, width, height);
        return 1;
      }
      status |= check(reference.c_str(), kAgainstReference, fb.colors(), rgba, width, height, "");
    }
    if (!mesaOut.empty() || !compareMesa.empty()) {
#if LANEVM_DEMO_MESA
      std::vector<uint8_t> rgba;
      const std::unique_ptr<demo::MesaScene> mesa = demo::MesaScene::open(scene, error);
      if (!mesa) {
        std::printf("skipped: Mesa cannot draw here (%s)\n", error.c_str());
        return status ? status : 77;
      }
      mesa->draw();
      if (!mesa->pixels(rgba, error)) {
        std::fprintf(stderr, "lanevm-demo: %s\n", error.c_str());
        return 1;
      }
      const std::string& renderer = mesa->renderer();
      if (!mesaOut.empty() && !raster::writePng(mesaOut, width, height, rgba, error)) {
        std::fprintf(stderr, "lanevm-demo: %s\n", error.c_str());
        return 1;
      }
      if (!compareMesa.empty()) status |= check(renderer.c_str(), kAgainstMesa, fb.colors(), rgba, width, height, compareMesa);
#else
      std::printf("skipped: built without EGL and GLES (Debian: libegl-dev libgles-dev libgl1-mesa-dri)\n");
      return status ? status : 77;
#endif
    }
    return status;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "lanevm-demo: %s\n", e.what());
    return 1;
  }
}
