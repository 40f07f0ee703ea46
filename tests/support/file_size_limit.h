// SPDX-License-Identifier: Apache-2.0
// A scoped cap on the size of files this process writes, for tests of failing writes.
#pragma once

#include <sys/resource.h>

#include <csignal>

namespace glint::test {

/// Caps the size of any file this process writes, so that write() fails part-way with EFBIG:
/// the one I/O failure a test running as root can force. SIGXFSZ is ignored so that the call
/// reports the error instead of the signal killing the test.
class FileSizeLimit {
  public:
    explicit FileSizeLimit(rlim_t bytes) {
        ::getrlimit(RLIMIT_FSIZE, &saved_);
        savedHandler_ = std::signal(SIGXFSZ, SIG_IGN);
        rlimit limit = saved_;
        limit.rlim_cur = bytes;
        ::setrlimit(RLIMIT_FSIZE, &limit);
    }
    ~FileSizeLimit() {
        ::setrlimit(RLIMIT_FSIZE, &saved_);
        std::signal(SIGXFSZ, savedHandler_);
    }
    FileSizeLimit(const FileSizeLimit&) = delete;
    FileSizeLimit& operator=(const FileSizeLimit&) = delete;

  private:
    rlimit saved_{};
    void (*savedHandler_)(int) = nullptr;
};

}  // namespace glint::test
