#include "tools/CommandSupport.h"

#include <cstdio>
#include <fstream>
#include <sstream>

#include <CLI/CLI.hpp>

namespace lanevm::tools {

bool readFile(const std::string& path, std::string& text) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream s;
  s << in.rdbuf();
  text = s.str();
  return true;
}

bool writeFile(const std::string& path, const void* data, size_t size) {
  std::ofstream out(path, std::ios::binary);
  out.write(static_cast<const char*>(data), std::streamsize(size));
  if (out) return true;
  std::fprintf(stderr, "%s: error: cannot write the file\n", path.c_str());
  return false;
}

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}


namespace {

// The stage a file's extension names: .vert, .vs, .frag, .fs.
std::optional<lvm_stage> stageOfName(const std::string& file) {
  if (endsWith(file, ".vert") || endsWith(file, ".vs")) return LVM_STAGE_VERTEX;
  if (endsWith(file, ".frag") || endsWith(file, ".fs")) return LVM_STAGE_FRAGMENT;
  return std::nullopt;
}

}  // namespace

bool applyLimits(Context& context, const std::vector<std::string>& limits) {
  for (const auto& l : limits) {
    const size_t eq = l.find('=');
    int64_t value = 0;
    try {
      if (eq == std::string::npos) throw std::invalid_argument(l);
      size_t used = 0;
      value = std::stoll(l.substr(eq + 1), &used);
      if (used != l.size() - eq - 1) throw std::invalid_argument(l);
    } catch (const std::exception&) {
      std::fprintf(stderr, "lanevm: --limit takes NAME=VALUE, not '%s'\n", l.c_str());
      return false;
    }
    try {
      context.setLimit(l.substr(0, eq).c_str(), value);
    } catch (const Error& e) {
      std::fprintf(stderr, "lanevm: --limit %s: %s\n", l.c_str(), e.what());
      return false;
    }
  }
  return true;
}

lvm_mode programMode(const SourceOptions& o) {
  return o.strict ? LVM_MODE_STRICT : o.relaxed ? LVM_MODE_RELAXED : LVM_MODE_AUTO;
}

uint32_t programFlags(const SourceOptions& o) {
  return (o.noOptimize ? LVM_PROGRAM_NO_OPTIMIZE : 0) | (o.noPreshader ? LVM_PROGRAM_NO_PRESHADER : 0) |
         (o.printAfter.empty() ? 0 : LVM_PROGRAM_TRACE) | (o.profile == "webgl1" ? LVM_PROGRAM_WEBGL1 : 0) |
         (o.precision == "emulate" ? LVM_PROGRAM_EMULATE_PRECISION : 0) | o.extraFlags;
}

std::optional<Loaded> load(Context& context, const std::string& file, const SourceOptions& o, int& code) {
  std::string bytes;
  if (!readFile(file, bytes)) {
    std::fprintf(stderr, "%s: error: cannot read the file\n", file.c_str());
    code = 1;
    return std::nullopt;
  }
  const bool lvm = endsWith(file, ".lvm");
  lvm_stage stage = LVM_STAGE_VERTEX;
  if (lvm) {
    uint32_t stages = 0;
    if (lvm_lvm_stages(bytes.data(), bytes.size(), &stages) != LVM_OK) {
      std::fprintf(stderr, "%s: error: %s\n", file.c_str(), lvm_last_error());
      code = 1;
      return std::nullopt;
    }
    // A linked program's file goes in as the vertex shader, as one stage's of its stage.
    if (!(stages & (1u << LVM_STAGE_VERTEX))) stage = LVM_STAGE_FRAGMENT;
  } else if (o.stage == "vert" || o.stage == "frag") {
    stage = o.stage == "vert" ? LVM_STAGE_VERTEX : LVM_STAGE_FRAGMENT;
  } else if (auto s = stageOfName(file)) {
    stage = *s;
  } else {
    std::fprintf(stderr, "lanevm: cannot tell the stage of %s: name it .vert or .frag, or give --stage\n", file.c_str());
    code = 2;
    return std::nullopt;
  }
  const Shader shader = lvm ? Shader::lvm(bytes.data(), bytes.size(), file) : Shader::glsl(bytes, file);
  try {
    Program program = stage == LVM_STAGE_VERTEX ? Program(context, shader, {}, programMode(o), programFlags(o))
                                                : Program(context, {}, shader, programMode(o), programFlags(o));
    std::fputs(program.log().c_str(), stderr);  // warnings
    return Loaded{std::move(program), stage, lvm ? std::string() : std::move(bytes)};
  } catch (const Error& e) {
    std::string message = e.what();
    if (e.status() == LVM_ERROR_INVALID_PROGRAM) message = file + ": error: " + message + "\n";
    std::fputs(message.c_str(), stderr);
    code = 1;
    return std::nullopt;
  }
}

void addSourceOptions(CLI::App* command, SourceOptions& o) {
  command->add_option("--stage", o.stage, "Shader stage, when the extension does not say")
      ->check(CLI::IsMember({"vert", "frag"}));
  auto* strictFlag =
      command->add_flag("--strict", o.strict, "Enforce GLSL ES 1.00 Appendix A (default for #version 100)");
  command->add_flag("--relaxed", o.relaxed, "Accept while/do-while and general loops and indexing")
      ->excludes(strictFlag);
  command->add_option("--profile", o.profile, "gles (OpenGL ES's GLSL, the default) or webgl1 (GLSL ES 1.00 as WebGL 1.0 restricts it)")
      ->check(CLI::IsMember({"gles", "webgl1"}));
  command->add_option("--precision", o.precision,
                      "default (every value highp) or emulate (mediump and lowp rounded to half precision)")
      ->check(CLI::IsMember({"default", "emulate"}));
  command->add_flag("--no-optimize", o.noOptimize, "Only inline calls; keep glslang's SPIR-V otherwise");
  command->add_flag("--no-preshader", o.noPreshader, "Compute uniform expressions per invocation, not once per draw");
  command->add_option("--limit", o.limits,
                      "A resource limit, NAME=VALUE (gl_MaxVertexUniformVectors=4096, maxTemporaryRegisters=8192)");
}

bool prepareDraw(const DrawOptions& o, PreparedDraw& draw, int& code) {
  try {
    draw.context.emplace(o.threads, o.backend.empty() ? nullptr : o.backend.c_str());
    draw.context->setLimit("maxLoopIterations", int64_t(o.maxIterations));
  } catch (const Error& e) {
    std::fprintf(stderr, "lanevm: %s\n", e.what());
    code = 2;
    return false;
  }
  if (!applyLimits(*draw.context, o.source.limits)) {
    code = 2;
    return false;
  }
  draw.loaded = load(*draw.context, o.file, o.source, code);
  if (!draw.loaded) return false;
  std::string text, error;
  if (!readFile(o.dataFile, text)) {
    std::fprintf(stderr, "%s: error: cannot read the file\n", o.dataFile.c_str());
    code = 1;
    return false;
  }
  constexpr size_t kMaxCount = size_t(1) << 24;
  draw.state = std::make_unique<State>(draw.loaded->program);
  if (!draw.data.read(text, *draw.context, draw.loaded->program, *draw.state, draw.loaded->stage, kMaxCount, error)) {
    std::fprintf(stderr, "%s: error: %s\n", o.dataFile.c_str(), error.c_str());
    code = 1;
    return false;
  }
  return true;
}

}  // namespace lanevm::tools
