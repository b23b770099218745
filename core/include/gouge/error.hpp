// Errors thrown by the core. Every user-facing error says where it came from
// (file, line, column, key) so a scientist can fix the input without reading code.
#pragma once

#include <stdexcept>
#include <string>

namespace gouge {

// A position in an input: a scene file (1-based line/column), or another origin
// such as "command line --set".
struct SourceLoc {
  std::string file;  // file path or a description of the origin
  int line = 0;      // 1-based; 0 = unknown
  int column = 0;    // 1-based; 0 = unknown
  std::string str() const;
};

// Base of all gouge errors.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Bad input: a scene file, packing, checkpoint, or command line.
// what() is "file:line:col: key: message" so editors can jump to it.
class InputError : public Error {
 public:
  InputError(SourceLoc loc, std::string key, std::string message);
  const SourceLoc& loc() const { return loc_; }
  const std::string& key() const { return key_; }
  const std::string& message() const { return message_; }

 private:
  SourceLoc loc_;
  std::string key_;
  std::string message_;
};

}  // namespace gouge
