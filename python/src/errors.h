// Status -> Python exceptions: inkwell.Error (a RuntimeError with .kind and .exit_code) and its
// subclasses UsageError and InputError (both also ValueError) and InternalError, each carrying
// the CLI's one-line message; and inkwell.Warning (a UserWarning) for the reader's guesses.
#pragma once

#include <inkwell/gbuffer/status.h>

#include <pybind11/pybind11.h>

#include <stdexcept>

namespace inkwell::python {

/// Thrown by the bindings for a failed Status; the translator turns it into the Python class of
/// its kind.
class StatusError : public std::runtime_error {
 public:
  explicit StatusError(const Status& s) : std::runtime_error(s.message()), kind_(s.kind()) {}
  ErrorKind kind() const { return kind_; }

 private:
  ErrorKind kind_;
};

/// Throws StatusError when `s` failed.
inline void check(const Status& s) {
  if (!s.ok()) throw StatusError(s);
}
template <class T>
T take(Expected<T>&& e) {
  if (!e) throw StatusError(e.status());
  return std::move(*e);
}

/// Defines the exception classes on `m` and registers the translator.
void register_errors(pybind11::module_& m);

}  // namespace inkwell::python
