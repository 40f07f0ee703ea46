// SPDX-License-Identifier: Apache-2.0
// Errors that point at the input that caused them.
#pragma once

#include <glint/api.h>

#include <stdexcept>
#include <string>

namespace glint {

/// A place in an input file. `line` and `column` count from 1; 0 means unknown.
struct GLINT_API FileLoc {
    std::string file;
    int line = 0;
    int column = 0;
    /// "file:line:col" (or as much of it as is known).
    std::string toString() const;
};

/// The one exception type Glint reports to users. Its message is printed as
/// `file:line:col: error: message` and makes the program exit with status 2.
class GLINT_API Error : public std::runtime_error {
  public:
    Error(FileLoc loc, const std::string& message);
    const FileLoc& loc() const { return loc_; }
    /// The bare message without the location prefix.
    const std::string& message() const { return message_; }

  private:
    FileLoc loc_;
    std::string message_;
};

[[noreturn]] GLINT_API void throwError(const FileLoc& loc, const std::string& message);

}  // namespace glint
