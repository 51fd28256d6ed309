#include "base/error.h"

namespace btfx {

std::string Error::describe() const {
  std::string out;
  if (!file.empty()) out += file + ": ";
  if (!field.empty()) out += field + ": ";
  out += message;
  return out;
}

Error inputError(std::string file, std::string field, std::string message) {
  return Error{ErrorKind::Input, std::move(file), std::move(field), std::move(message)};
}

Error runtimeError(std::string message) { return Error{ErrorKind::Runtime, {}, {}, std::move(message)}; }

} // namespace btfx
