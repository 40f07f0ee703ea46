// SPDX-License-Identifier: Apache-2.0
#include <glint/error.h>

namespace glint {

std::string FileLoc::toString() const {
    std::string s = file.empty() ? std::string("<input>") : file;
    if (line > 0) {
        s += ':' + std::to_string(line);
        if (column > 0) s += ':' + std::to_string(column);
    }
    return s;
}

Error::Error(FileLoc loc, const std::string& message)
    : std::runtime_error(loc.toString() + ": error: " + message),
      loc_(std::move(loc)),
      message_(message) {}

void throwError(const FileLoc& loc, const std::string& message) {
    throw Error(loc, message);
}

}  // namespace glint
