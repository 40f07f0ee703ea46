// SPDX-License-Identifier: Apache-2.0
// Files a plugin reaches through the core: the data Glint installs, and output files written all
// or nothing.
#pragma once

#include <glint/api.h>

#include <cstddef>
#include <string>
#include <system_error>
#include <vector>

namespace glint {

/// The directory of data files Glint installs (share/glint), found relative to the core library;
/// in a build tree, the build tree's share/glint (the build tree mirrors the install tree).
GLINT_API std::string dataDirectory();
/// The directory holding the loaded core library (libglint.so), where the host looks for the
/// plugin directory and dataDirectory() for share/glint.
GLINT_API std::string coreLibraryDirectory();

/// A directory for files Glint derives from its inputs and may keep between runs (MIP-mapped
/// textures, images embedded in scene files), `name` under the cache root: $GLINT_CACHE_DIR,
/// else $XDG_CACHE_HOME/glint, else ~/.cache/glint, else the system's temporary directory's
/// glint-cache (also used when the home's cache cannot be created). Created when missing;
/// throws glint::Error when it cannot be.
GLINT_API std::string cacheDirectory(const std::string& name);

/// A file written all or nothing, as every Output must write (output.h). The bytes go to a hidden
/// temporary beside the target, ".<stem>.tmp-<pid>-<n><ext>": in the same directory so that the
/// final rename is atomic, hidden from listings, unique across threads and processes. Only
/// commit() makes them visible, after flushing them to disk (so that a crash cannot leave an
/// empty file under the target's name). Until then an existing file at the target is untouched,
/// and destroying an uncommitted AtomicFile (an error, an exception while encoding) removes the
/// temporary. Every failing system call throws glint::Error located at the target.
class GLINT_API AtomicFile {
  public:
    /// Creates the temporary for `target`; the target itself is not touched.
    explicit AtomicFile(std::string target);
    ~AtomicFile();
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    /// Appends `size` bytes to the temporary.
    void write(const void* data, size_t size);
    /// Flushes the temporary to disk and renames it onto the target, replacing any file there.
    /// Nothing may be written afterwards.
    void commit();

    const std::string& target() const { return target_; }
    const std::string& temporaryPath() const { return temporary_; }

  private:
    [[noreturn]] void fail(const std::string& what, std::error_code error) const;

    std::string target_;
    std::string temporary_;
    int fd_ = -1;
    bool committed_ = false;
};

/// Writes `bytes` to `target` all or nothing: an AtomicFile written once and committed.
GLINT_API void writeFileAtomically(const std::string& target,
                                   const std::vector<unsigned char>& bytes);

}  // namespace glint
