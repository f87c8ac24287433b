// The .lvm file: a compiled program that loads without the compiler.
//
//   offset 0  "LVM1"                magic
//          4  u16 format version    (kLvmVersion)
//          6  u16 0                 reserved
//          8  u32 payload bytes
//         12  u32 CRC-32 of the payload (IEEE polynomial, as zlib)
//         16  payload: the Program, field after field, little-endian;
//             strings and lists are a u32 count and their items.
//
// Reading checks the magic, version, size, checksum and every count against
// the bytes left, so a truncated or corrupt file is an error, never a crash.
// A program read from a file still goes through the verifier before it runs.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "vm/Program.h"

namespace lanevm::vm {

constexpr uint16_t kLvmVersion = 5;  // 2: the preshader; 3: uniform blocks; 4: interpolation and block layouts; 5: locations
// The oldest format read: a version 4 file's variables have no declared locations.
constexpr uint16_t kOldestLvmVersion = 4;

std::vector<uint8_t> writeProgram(const Program& program);
bool readProgram(const std::vector<uint8_t>& bytes, Program& program, std::string& error);

uint32_t crc32(const uint8_t* data, size_t size);

}  // namespace lanevm::vm
