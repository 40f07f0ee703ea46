// SPDX-License-Identifier: Apache-2.0
// A test's own temporary folder with an image cache of its own inside it.
#pragma once

#include "test_support.h"

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

namespace glint::test {

/// A fresh folder from makeTempDir(), removed with this object, whose cache/ is
/// $GLINT_CACHE_DIR meanwhile (restored after): a stale file that another run cached cannot
/// stand in for one the test writes.
class TempDirWithOwnCache {
  public:
    TempDirWithOwnCache() : dir_(makeTempDir()) {
        if (const char* old = std::getenv("GLINT_CACHE_DIR")) oldCache_ = old;
        setenv("GLINT_CACHE_DIR", (dir_ + "/cache").c_str(), 1);
    }
    ~TempDirWithOwnCache() {
        if (oldCache_)
            setenv("GLINT_CACHE_DIR", oldCache_->c_str(), 1);
        else
            unsetenv("GLINT_CACHE_DIR");
        std::error_code ec;
        std::filesystem::remove_all(dir_, ec);
    }
    TempDirWithOwnCache(const TempDirWithOwnCache&) = delete;
    TempDirWithOwnCache& operator=(const TempDirWithOwnCache&) = delete;

    const std::string& path() const { return dir_; }

  private:
    std::string dir_;
    std::optional<std::string> oldCache_;
};

}  // namespace glint::test
