// Diagnostics and results shared by every Ringside library.
//
// Errors are values: a function that can fail on input returns Result<T>, which holds either the
// value or an Error that says where (path:line:col) and why. The CLI maps Error::kind onto the exit
// codes of the command-line contract (1 bad input, 2 bad usage, 3 I/O failure).
#pragma once

#include <cassert>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <variant>

namespace ringside {

enum class ErrorKind {
  BadInput = 1,  // the data is malformed or not what the command needs
  Usage = 2,     // the caller asked for something impossible (bad option value, ...)
  Io = 3,        // a file could not be read or written
};

enum class Severity { Note, Warning, Error };

// One finding about a file: "path:line:col: severity: message". line/col are 1-based; 0 = unknown.
struct Diagnostic {
  std::string path;
  int line = 0;
  int column = 0;
  Severity severity = Severity::Error;
  std::string message;

  // Control characters and bytes that are not UTF-8 (from a hostile file or file name) are written
  // as \xNN, so a diagnostic can never drive the terminal or break a log's encoding.
  std::string format() const;
};

// `text` with control characters and invalid UTF-8 written as \xNN (valid UTF-8 is kept).
std::string printable(std::string_view text);
// Whether `text` is valid UTF-8 (what glTF and JSON strings must be).
bool valid_utf8(std::string_view text);

struct Error {
  ErrorKind kind = ErrorKind::BadInput;
  Diagnostic where;

  static Error input(std::string path, int line, int column, std::string message) {
    return Error{ErrorKind::BadInput, Diagnostic{std::move(path), line, column, Severity::Error,
                                                 std::move(message)}};
  }
  static Error io(std::string path, std::string message) {
    return Error{ErrorKind::Io, Diagnostic{std::move(path), 0, 0, Severity::Error,
                                           std::move(message)}};
  }
  static Error usage(std::string message) {
    return Error{ErrorKind::Usage, Diagnostic{"", 0, 0, Severity::Error, std::move(message)}};
  }
  // A usage error about one named file (an output that may not be written, say).
  static Error usage(std::string path, std::string message) {
    return Error{ErrorKind::Usage, Diagnostic{std::move(path), 0, 0, Severity::Error, std::move(message)}};
  }
  std::string format() const { return where.format(); }
};

// Either a value or an Error. Deliberately small: check ok(), then use value() or error().
template <class T>
class [[nodiscard]] Result {
 public:
  Result(T value) : v_(std::move(value)) {}
  Result(Error error) : v_(std::move(error)) {}

  bool ok() const { return std::holds_alternative<T>(v_); }
  explicit operator bool() const { return ok(); }
  T& value() & { assert(ok()); return std::get<T>(v_); }
  const T& value() const& { assert(ok()); return std::get<T>(v_); }
  T&& value() && { assert(ok()); return std::get<T>(std::move(v_)); }
  const Error& error() const { assert(!ok()); return std::get<Error>(v_); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }

 private:
  std::variant<T, Error> v_;
};

// Result for functions that produce nothing but may fail.
class [[nodiscard]] Status {
 public:
  Status() = default;
  Status(Error error) : error_(std::move(error)) {}
  bool ok() const { return !error_.has_value(); }
  explicit operator bool() const { return ok(); }
  const Error& error() const { assert(!ok()); return *error_; }

 private:
  std::optional<Error> error_;
};

}  // namespace ringside
