#pragma once
// btfx's error type for bad input and runtime failures, shared by every library.
// Bad input (a missing file, a malformed field, a hostile byte stream) is ErrorKind::Input and the
// command exits 2; a failure of the machine (no Vulkan device, a full disk) is ErrorKind::Runtime and
// exits 1. Programmer mistakes are assert()s, not Errors.
#include <stdexcept>
#include <string>
#include <utility>
#include <variant>

namespace btfx {

enum class ErrorKind { Input, Runtime };

struct Error {
  ErrorKind kind = ErrorKind::Runtime;
  std::string file;    // the file at fault, or empty
  std::string field;   // the field, record or byte offset at fault, or empty
  std::string message; // what is wrong, in words a user can act on

  // "file: field: message", leaving out what is empty.
  std::string describe() const;
  int exitCode() const { return kind == ErrorKind::Input ? 2 : 1; }
};

Error inputError(std::string file, std::string field, std::string message);
Error runtimeError(std::string message);

// Thrown where unwinding is simpler than returning (deep inside a parser or a Vulkan call chain);
// the command line catches it at the top and prints describe().
class Failure : public std::runtime_error {
public:
  explicit Failure(Error error) : std::runtime_error(error.describe()), error_(std::move(error)) {}
  const Error& error() const { return error_; }

private:
  Error error_;
};

// A value or an Error. Result<void> is spelled Result<Ok>.
struct Ok {};

template <typename T>
class Result {
public:
  Result(T value) : v_(std::move(value)) {}
  Result(Error error) : v_(std::move(error)) {}

  bool ok() const { return v_.index() == 0; }
  explicit operator bool() const { return ok(); }
  T& value() & { return get(); }
  const T& value() const& { return const_cast<Result*>(this)->get(); }
  T&& value() && { return std::move(get()); }
  const Error& error() const { return std::get<1>(v_); }
  // The value, or throws Failure with the error.
  T take() && { return std::move(get()); }

private:
  T& get() {
    if (!ok()) throw Failure(std::get<1>(v_));
    return std::get<0>(v_);
  }
  std::variant<T, Error> v_;
};

} // namespace btfx
