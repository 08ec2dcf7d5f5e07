// Process exit codes of the `inkwell` CLI (documented in --help and the README).
#pragma once

#include <inkwell/gbuffer/status.h>

namespace inkwell::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitUsage = 2;
inline constexpr int kExitInput = 3;
inline constexpr int kExitInternal = 4;

inline int exit_code(const Status& s) {
  switch (s.kind()) {
    case ErrorKind::None: return kExitOk;
    case ErrorKind::Usage: return kExitUsage;
    case ErrorKind::Input: return kExitInput;
    case ErrorKind::Internal: return kExitInternal;
  }
  return kExitInternal;
}

}  // namespace inkwell::cli
