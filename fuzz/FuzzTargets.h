// The fuzz targets' bodies, one call per input, shared by the libFuzzer
// drivers (fuzz_*.cpp, built with clang) and by the regression test that
// replays every saved input in the normal build (tests/test_fuzz_regressions.cpp).
// Each returns normally on any input; a crash, a sanitizer report or a hang
// past the loop budget is the finding.
#pragma once

#include <cstddef>
#include <cstdint>

namespace lanevm::fuzz {

// GLSL source (the first byte picks the stage and mode) through the whole
// compiler; what compiles is verified, written to .lvm and read back.
void compileSource(const uint8_t* data, size_t size);

// GLSL source (the first byte picks the stage) through lanevm's preprocessor
// alone: what it accepts must hold no directive but the ones it passes on
// for glslang (#version, #extension, #pragma, #line), each alone on its line.
void preprocessSource(const uint8_t* data, size_t size);

// Bytes as a .lvm file: read, verify, and if the verifier accepts, run on
// every backend the CPU has with a small loop budget and random data.
void runBytecode(const uint8_t* data, size_t size);

// Bytes as `lanevm run`'s DATA.json for the fixed-function shader: parse and
// set every uniform and attribute it names, then run.
void setRunData(const uint8_t* data, size_t size);

// Bytes as a sequence of C API calls with arguments taken from the bytes:
// programs, states, uniforms, inputs, outputs, textures, draws, limits and
// destruction in any order. Buffers are the target's own; every size given
// is true of the buffer given, which is the API's contract with its caller.
// Every call must return a status, never crash or read past a buffer.
void callApi(const uint8_t* data, size_t size);

}  // namespace lanevm::fuzz
