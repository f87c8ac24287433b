#include "tools/Inspect.h"

#include <cinttypes>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <vector>

#include <nlohmann/json.hpp>

namespace lanevm::tools {

namespace {

std::vector<std::string> sourceLines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::string trimmed(const std::string& s) {
  const size_t start = s.find_first_not_of(" \t");
  return start == std::string::npos ? std::string() : s.substr(start);
}

std::string percent(double ratio) {
  char text[16];
  std::snprintf(text, sizeof text, "%.0f%%", ratio * 100.0);
  return text;
}

// A draw on the prepared state, with the error on stderr.
bool drawAll(PreparedDraw& draw, const std::string& file) {
  try {
    draw.state->draw(draw.loaded->stage, 0, draw.data.count());
    return true;
  } catch (const Error& e) {
    std::fprintf(stderr, "%s: error: %s\n", file.c_str(), e.what());
    return false;
  }
}

// The profile beside each line's source, which the profile's JSON holds.
void printProfile(const nlohmann::json& p, const std::string& file) {
  std::printf("%s on %s (%" PRIu64 " lanes): %" PRIu64 " draw(s), %" PRIu64 " batches, %" PRIu64 " invocations\n",
              file.c_str(), p["backend"].get<std::string>().c_str(), p["lanes"].get<uint64_t>(),
              p["draws"].get<uint64_t>(), p["batches"].get<uint64_t>(), p["invocations"].get<uint64_t>());
  std::printf("%" PRIu64 " instructions run by batches, lane utilisation %s\n\n", p["executed"].get<uint64_t>(),
              percent(p["utilisation"]).c_str());
  std::printf("hottest lines   executed  lanes active\n");
  for (const auto& l : p["lines"]) {
    const uint32_t line = l["line"];
    const std::string text = trimmed(l["source"].get<std::string>());
    std::printf("  %5s %10" PRIu64 "  %5s   %s\n", line ? std::to_string(line).c_str() : "-",
                l["executed"].get<uint64_t>(), percent(l["utilisation"]).c_str(), text.c_str());
  }
  if (!p["branches"].empty()) {
    std::printf("\nbranches        uniform (draws)   coherent (batches)   divergent\n");
    std::printf("  line  offset     taken  not        taken   not\n");
    for (const auto& b : p["branches"])
      std::printf("  %4u  %6u  %8" PRIu64 " %4" PRIu64 "   %10" PRIu64 " %5" PRIu64 "   %9" PRIu64 "   %s\n",
                  b["line"].get<uint32_t>(), b["offset"].get<uint32_t>(), b["uniform_taken"].get<uint64_t>(),
                  b["uniform_not_taken"].get<uint64_t>(), b["coherent_taken"].get<uint64_t>(),
                  b["coherent_not_taken"].get<uint64_t>(), b["divergent"].get<uint64_t>(),
                  b["opcode"].get<std::string>().c_str());
  }
  if (!p["loops"].empty()) {
    std::printf("\nloops           entries  invocations   trips: min    mean   max   budget hit\n");
    for (const auto& l : p["loops"]) {
      const auto& t = l["trips"];
      std::printf("  line %4u  %10" PRIu64 "  %11" PRIu64, l["line"].get<uint32_t>(), l["batch_entries"].get<uint64_t>(),
                  l["invocations"].get<uint64_t>());
      if (t.is_null()) std::printf("              -");
      else std::printf("  %10" PRIu64 " %7.2f %5" PRIu64, t["min"].get<uint64_t>(), t["mean"].get<double>(), t["max"].get<uint64_t>());
      std::printf("   %" PRIu64 "\n", l["budget_hit"].get<uint64_t>());
    }
  }
  std::printf("\nopcodes         executed  lanes active\n");
  for (const auto& o : p["opcodes"]) {
    const double lanes = double(p["lanes"].get<uint64_t>()) * o["executed"].get<double>();
    std::printf("  %-12s %10" PRIu64 "  %5s\n", o["opcode"].get<std::string>().c_str(), o["executed"].get<uint64_t>(),
                percent(lanes > 0 ? o["active_lanes"].get<double>() / lanes : 0).c_str());
  }
}

// A traced value as GLSL writes it: 0.5, (1, 0, 0), true.
std::string valueText(const lvm_trace_value& v) {
  const std::string type = lvm_type_name(v.type);
  std::string out = v.word_count > 1 ? "(" : "";
  for (uint32_t i = 0; i < v.word_count; ++i) {
    char text[32];
    const uint32_t w = v.words[i];
    if (type.rfind("bool", 0) == 0 || type.rfind("bvec", 0) == 0) std::snprintf(text, sizeof text, "%s", w ? "true" : "false");
    else if (type.rfind("int", 0) == 0 || type.rfind("ivec", 0) == 0) std::snprintf(text, sizeof text, "%d", int32_t(w));
    else if (type.rfind("uint", 0) == 0 || type.rfind("uvec", 0) == 0) std::snprintf(text, sizeof text, "%u", w);
    else {
      float f;
      std::memcpy(&f, &w, 4);
      std::snprintf(text, sizeof text, "%.7g", double(f));
    }
    out += (i ? ", " : "") + std::string(text);
  }
  return out + (v.word_count > 1 ? ")" : "");
}

struct TracePrinter {
  const std::vector<std::string>& source;
  const char* what;  // "vertex" or "fragment"
  size_t invocation;
  uint32_t skippedFrom = 0, skippedTo = 0;
  size_t skipped = 0, lines = 0;

  void flushSkipped() {
    if (!skipped) return;
    std::printf("  ... %zu line visit(s), lines %u-%u: skipped for %s %zu (masked off; other lanes ran them)\n", skipped,
                skippedFrom, skippedTo, what, invocation);
    skipped = 0;
  }
  void line(const lvm_trace_line& l) {
    ++lines;
    if (!l.active) {
      if (!skipped) skippedFrom = skippedTo = l.line;
      skippedFrom = std::min(skippedFrom, l.line);
      skippedTo = std::max(skippedTo, l.line);
      ++skipped;
      return;
    }
    flushSkipped();
    std::string head = "  line " + std::to_string(l.line);
    if (l.iteration) head += " [iteration " + std::to_string(l.iteration) + "]";
    std::string text = l.line && l.line <= source.size() ? trimmed(source[l.line - 1]) : "";
    std::printf("%-26s %s\n", head.c_str(), text.c_str());
    if (l.branch >= 0) std::printf("%-26s   -> %s\n", "", l.branch ? "true: the then side" : "false: the else side");
    for (uint32_t i = 0; i < l.value_count; ++i)
      std::printf("%-26s   %s = %s\n", "", l.values[i].name, valueText(l.values[i]).c_str());
  }
};

}  // namespace

int runProfile(const DrawOptions& o, bool json) {
  PreparedDraw draw;
  int code = 0;
  if (!prepareDraw(o, draw, code)) return code;
  try {
    Profile profile(draw.loaded->program, draw.loaded->stage);
    draw.state->profile(draw.loaded->stage, &profile);
    if (!drawAll(draw, o.file)) return 1;
    const std::string text = profile.json();
    if (json) std::fputs((text + "\n").c_str(), stdout);
    else printProfile(nlohmann::json::parse(text), o.file);
    return 0;
  } catch (const Error& e) {
    std::fprintf(stderr, "lanevm: %s\n", e.what());
    return 2;
  }
}

int runTrace(const DrawOptions& o, size_t invocation) {
  PreparedDraw draw;
  int code = 0;
  if (!prepareDraw(o, draw, code)) return code;
  if (invocation >= draw.data.count()) {
    std::fprintf(stderr, "lanevm: --vertex %zu: the draw has %zu invocations\n", invocation, draw.data.count());
    return 2;
  }
  const std::vector<std::string> source = sourceLines(draw.loaded->source);
  const bool vertex = draw.loaded->stage == LVM_STAGE_VERTEX;
  TracePrinter printer{source, vertex ? "vertex" : "fragment", invocation};
  try {
    draw.state->trace(draw.loaded->stage, invocation, [&](const lvm_trace_line& l) { printer.line(l); });
    std::printf("%s %zu of %s on %s:\n", printer.what, invocation, o.file.c_str(), draw.context->backend().c_str());
    if (!drawAll(draw, o.file)) return 1;
    printer.flushSkipped();
    return 0;
  } catch (const Error& e) {
    std::fprintf(stderr, "lanevm: %s\n", e.what());
    return 2;
  }
}

}  // namespace lanevm::tools
