// Status and Expected<T>: inkwell's error path (STYLE.md §4).
//
// Three kinds of failure:
//  - Usage:    the caller asked for something malformed (bad flag, bad graph key).
//  - Input:    the user's data or environment is wrong (missing file, no normal pass).
//  - Internal: one of our own contracts broke; INKWELL_CHECK reports those.
// A message always carries its location first ("shot.exr: no normal pass ...").
// Third-party exceptions are caught at module boundaries and become Input or
// Internal statuses with context; they never cross a public function.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <utility>
#include <variant>

namespace inkwell {

enum class ErrorKind { None, Usage, Input, Internal };

class [[nodiscard]] Status {
 public:
  Status() = default;
  static Status usage_error(std::string message) { return {ErrorKind::Usage, std::move(message)}; }
  static Status input_error(std::string message) { return {ErrorKind::Input, std::move(message)}; }
  static Status internal_error(std::string message) { return {ErrorKind::Internal, std::move(message)}; }

  bool ok() const { return m_kind == ErrorKind::None; }
  explicit operator bool() const { return ok(); }
  ErrorKind kind() const { return m_kind; }
  const std::string& message() const { return m_message; }

  /// Same error with "prefix: " in front of the message (adds a location).
  Status with_context(const std::string& prefix) const {
    if (ok()) return *this;
    return {m_kind, prefix + ": " + m_message};
  }

 private:
  Status(ErrorKind kind, std::string message) : m_kind(kind), m_message(std::move(message)) {}
  ErrorKind m_kind = ErrorKind::None;
  std::string m_message;
};

/// A value or the Status that explains why there is none.
template <class T>
class [[nodiscard]] Expected {
 public:
  Expected(T value) : m_value(std::move(value)) {}  // NOLINT: implicit by design
  Expected(Status status) : m_status(std::move(status)) {  // NOLINT
    if (m_status.ok()) m_status = Status::internal_error("Expected built from an ok Status");
  }
  bool ok() const { return m_value.has_value(); }
  explicit operator bool() const { return ok(); }
  const Status& status() const { return m_status; }
  T& value() & { return *m_value; }
  const T& value() const& { return *m_value; }
  T&& value() && { return std::move(*m_value); }
  T* operator->() { return &*m_value; }
  const T* operator->() const { return &*m_value; }
  T& operator*() & { return *m_value; }
  const T& operator*() const& { return *m_value; }

 private:
  std::optional<T> m_value;
  Status m_status;
};

[[noreturn]] inline void check_failed(const char* expr, const char* file, int line, const std::string& what) {
  std::fprintf(stderr, "inkwell internal error: %s:%d: check '%s' failed%s%s\n", file, line, expr,
               what.empty() ? "" : ": ", what.c_str());
  std::abort();
}

}  // namespace inkwell

/// Always-on contract check for our own invariants (never for user input).
#define INKWELL_CHECK(cond, what)                                                         \
  do {                                                                                   \
    if (!(cond)) ::inkwell::check_failed(#cond, __FILE__, __LINE__, std::string(what)); \
  } while (0)

/// Propagate a non-ok Status out of the calling function.
#define INKWELL_TRY(expr)                 \
  do {                                    \
    ::inkwell::Status inkwell_s_ = (expr); \
    if (!inkwell_s_.ok()) return inkwell_s_; \
  } while (0)
