// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// Errors on the C++ side of the plugin boundary. A plugin throws avm::sdk::Error (or any
// std::exception); the family base classes catch everything at the boundary and turn it into
// an avm_status plus a message (guard()). The host turns a status back into an exception with
// throw_on_error(). Header-only.
#ifndef AVM_SDK_STATUS_H_
#define AVM_SDK_STATUS_H_

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>
#include <utility>

#include "avm/sdk/abi.h"

namespace avm::sdk {

// An error with the status it crosses the boundary as. The message names what was wrong
// (the parameter, sensor or timestamp).
class Error : public std::runtime_error {
 public:
  Error(avm_status status, const std::string& message)
      : std::runtime_error(message), status_(status) {}
  avm_status status() const { return status_; }

 private:
  avm_status status_;
};

inline Error invalid_argument(const std::string& message) {
  return Error(AVM_ERROR_INVALID_ARGUMENT, message);
}

inline const char* status_name(avm_status status) {
  switch (status) {
    case AVM_OK:
      return "ok";
    case AVM_ERROR_INVALID_ARGUMENT:
      return "invalid argument";
    case AVM_ERROR_RUNTIME:
      return "runtime error";
    case AVM_ERROR_CAPACITY:
      return "buffer too small";
    case AVM_ERROR_END_OF_DATA:
      return "end of data";
    case AVM_ERROR_UNSUPPORTED:
      return "unsupported";
    case AVM_ERROR_EXCEPTION:
      return "exception inside the plugin";
  }
  return "unknown status";
}

// Copies `message` into `error` (which may be null), truncating to its capacity.
inline void write_error(avm_error* error, const std::string& message) {
  if (error == nullptr) {
    return;
  }
  const size_t n = std::min(message.size(), size_t{AVM_ERROR_MESSAGE_CAPACITY - 1});
  std::memcpy(error->message, message.data(), n);
  error->message[n] = '\0';
}

// Runs `body` and maps every exception onto a status and message: the one place where C++
// exceptions stop before the C boundary.
template <typename Body>
avm_status guard(avm_error* error, Body&& body) noexcept {
  try {
    std::forward<Body>(body)();
    return AVM_OK;
  } catch (const Error& e) {
    write_error(error, e.what());
    return e.status();
  } catch (const std::exception& e) {
    write_error(error, e.what());
    return AVM_ERROR_EXCEPTION;
  } catch (...) {
    write_error(error, "unknown exception (not derived from std::exception)");
    return AVM_ERROR_EXCEPTION;
  }
}

// Host or client side: throws Error(status, "<what>: <message>") unless status is AVM_OK.
inline void throw_on_error(avm_status status, const avm_error& error, const std::string& what) {
  if (status == AVM_OK) {
    return;
  }
  std::string message = what + ": ";
  message += error.message[0] != '\0' ? error.message : status_name(status);
  throw Error(status, message);
}

}  // namespace avm::sdk

#endif  // AVM_SDK_STATUS_H_
