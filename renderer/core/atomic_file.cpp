// SPDX-License-Identifier: Apache-2.0
#include <glint/error.h>
#include <glint/files.h>

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdint>
#include <filesystem>
#include <system_error>
#include <utility>

namespace fs = std::filesystem;

namespace glint {

namespace {

/// A temporary name beside `target`: "dir/out.png" -> "dir/.out.tmp-<pid>-<n>.png". The counter
/// keeps concurrent writes from one process apart, the pid those of several processes; the
/// extension stays last so that tools that look at it still recognise the file.
fs::path temporaryPathFor(const fs::path& target) {
    static std::atomic<uint64_t> counter{0};
    const std::string tag = ".tmp-" + std::to_string(::getpid()) + "-" +
                            std::to_string(counter.fetch_add(1)) + target.extension().string();
    std::string stem = target.stem().string();
    // A target name near the file-name limit must not fail only because its temporary is longer.
    const size_t room = NAME_MAX - 1 - tag.size();
    if (stem.size() > room) stem.resize(room);
    return target.parent_path() / ("." + stem + tag);
}

std::error_code lastError() {
    return {errno, std::generic_category()};
}

}  // namespace

AtomicFile::AtomicFile(std::string target)
    : target_(std::move(target)), temporary_(temporaryPathFor(fs::path(target_)).string()) {
    constexpr mode_t kMode = 0666;  // narrowed by the umask, as for any new file
    // O_EXCL: a name collision (a stale temporary of a dead process that had our pid) fails
    // instead of two writers sharing one file. A constructor that throws runs no destructor, so
    // a file that is not ours is never removed.
    fd_ = ::open(temporary_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, kMode);
    if (fd_ < 0) fail("cannot create temporary file '" + temporary_ + "'", lastError());
}

AtomicFile::~AtomicFile() {
    if (fd_ >= 0) ::close(fd_);
    if (!committed_) {
        std::error_code ignored;  // nothing to report to from a destructor; the target is intact
        fs::remove(temporary_, ignored);
    }
}

void AtomicFile::fail(const std::string& what, std::error_code error) const {
    throw Error(FileLoc{target_}, what + ": " + error.message());
}

void AtomicFile::write(const void* data, size_t size) {
    if (committed_)
        fail("cannot write '" + temporary_ + "' after it was committed",
             std::make_error_code(std::errc::bad_file_descriptor));
    const auto* bytes = static_cast<const unsigned char*>(data);
    for (size_t done = 0; done < size;) {
        const ssize_t n = ::write(fd_, bytes + done, size - done);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) fail("cannot write '" + temporary_ + "'", lastError());
        done += size_t(n);
    }
}

void AtomicFile::commit() {
    if (committed_) return;
    if (::fsync(fd_) != 0) fail("cannot flush '" + temporary_ + "' to disk", lastError());
    // close() can still report a deferred write error (NFS, quotas); the descriptor is gone
    // either way, so the destructor must not close it again.
    if (::close(std::exchange(fd_, -1)) != 0)
        fail("cannot close '" + temporary_ + "'", lastError());
    std::error_code ec;
    fs::rename(temporary_, target_, ec);
    if (ec) fail("cannot rename '" + temporary_ + "' onto the output", ec);
    committed_ = true;
}

void writeFileAtomically(const std::string& target, const std::vector<unsigned char>& bytes) {
    AtomicFile file(target);
    file.write(bytes.data(), bytes.size());
    file.commit();
}

}  // namespace glint
