// The runtime's errors: thrown inside the runtime, turned into a status and
// a message at the C boundary (CApi.cpp), never past it.
#pragma once

#include <stdexcept>
#include <string>

#include "lanevm/lanevm.h"

namespace lanevm::runtime {

class ApiError : public std::runtime_error {
 public:
  ApiError(lvm_status status, const std::string& message) : std::runtime_error(message), status_(status) {}
  lvm_status status() const { return status_; }

 private:
  lvm_status status_;
};

[[noreturn]] inline void fail(lvm_status status, const std::string& message) { throw ApiError(status, message); }

}  // namespace lanevm::runtime
