// The .lvm file: a compiled program that loads without the compiler. One
// stage:
//
//   offset 0  "LVM1"                magic
//          4  u16 format version    (kLvmVersion)
//          6  u16 0                 reserved: must be 0
//          8  u32 payload bytes
//         12  u32 CRC-32 of the payload (IEEE polynomial, as zlib)
//         16  payload: the StageCode, field after field, little-endian;
//             strings and lists are a u32 count and their items.
//
// Or a linked program, its stages in order, vertex first:
//
//   offset 0  "LVMP"                magic
//          4  u16 format version    (kLvmVersion)
//          6  u16 0                 reserved: must be 0
//          8  u32 stages (1 or 2)
//         12  for each stage: u32 bytes, then a one-stage file as above
//
// Reading checks the magic, version, reserved bytes, sizes, checksum and
// every count against the bytes left, so a truncated or corrupt file is an
// error, never a crash. A program read from a file still goes through the
// verifier before it runs. A file holds the shader's source and line table
// for tools unless it was written stripped.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "vm/StageCode.h"

namespace lanevm::vm {

constexpr uint16_t kLvmVersion = 6;  // 2: the preshader; 3: uniform blocks; 4: interpolation and block layouts; 5: locations; 6: integer samplers
// The oldest format read: a version 4 file's variables have no declared locations.
constexpr uint16_t kOldestLvmVersion = 4;

std::vector<uint8_t> writeProgram(const StageCode& program);
bool readProgram(const std::vector<uint8_t>& bytes, StageCode& program, std::string& error);

// A linked program's file, from its stages in order.
std::vector<uint8_t> writeLinkedProgram(const std::vector<const StageCode*>& stages);
// Either kind of file: its stages, vertex before fragment, each at most once.
bool readLvmFile(const std::vector<uint8_t>& bytes, std::vector<StageCode>& stages, std::string& error);
// The program without what only tools read: the source text and its name,
// the line tables, the local variables' names. It runs the same.
StageCode stripped(StageCode program);

uint32_t crc32(const uint8_t* data, size_t size);

}  // namespace lanevm::vm
