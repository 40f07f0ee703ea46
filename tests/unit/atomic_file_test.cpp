// SPDX-License-Identifier: Apache-2.0
// glint::AtomicFile and writeFileAtomically (glint/files.h): an output file appears complete or
// not at all, an existing one survives every failure, and no temporary is left behind.
#include <glint/error.h>
#include <glint/files.h>

#include "file_size_limit.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

std::vector<std::string> listDirectory(const fs::path& dir) {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir))
        names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

std::vector<unsigned char> bytesOf(const std::string& text) {
    return {text.begin(), text.end()};
}

using glint::test::FileSizeLimit;

class AtomicFileTest : public ::testing::Test {
  protected:
    void SetUp() override { dir_ = glint::test::makeTempDir(); }
    void TearDown() override {
        std::error_code ec;
        fs::remove_all(dir_, ec);
    }
    std::string path(const std::string& name) const { return (dir_ / name).string(); }

    fs::path dir_;
    const std::string precious_ = "an earlier render, not to be lost";
};

TEST_F(AtomicFileTest, WritesTheBytesAndLeavesNoTemporary) {
    const std::string text = "complete contents";
    glint::writeFileAtomically(path("out.png"), bytesOf(text));
    EXPECT_EQ(glint::test::readFile(path("out.png")), text);
    EXPECT_EQ(listDirectory(dir_), std::vector<std::string>{"out.png"});
}

TEST_F(AtomicFileTest, WritesAnEmptyFile) {
    glint::writeFileAtomically(path("empty.exr"), {});
    EXPECT_TRUE(fs::exists(path("empty.exr")));
    EXPECT_EQ(fs::file_size(path("empty.exr")), 0u);
}

TEST_F(AtomicFileTest, ExistingFileIsReplacedOnlyByCommit) {
    glint::test::writeFile(path("out.exr"), precious_);
    glint::AtomicFile file(path("out.exr"));
    const std::string part = "the first half";
    file.write(part.data(), part.size());
    // Until commit() the bytes are only in the hidden temporary beside the target.
    EXPECT_EQ(glint::test::readFile(path("out.exr")), precious_);
    const fs::path temporary = file.temporaryPath();
    EXPECT_EQ(temporary.parent_path(), dir_);
    EXPECT_EQ(temporary.filename().string().front(), '.');
    EXPECT_EQ(temporary.extension(), ".exr");
    EXPECT_EQ(glint::test::readFile(temporary.string()), part);

    const std::string rest = " and the second";
    file.write(rest.data(), rest.size());
    file.commit();
    EXPECT_EQ(glint::test::readFile(path("out.exr")), part + rest);
    EXPECT_EQ(listDirectory(dir_), std::vector<std::string>{"out.exr"});
}

TEST_F(AtomicFileTest, FailureWhileEncodingKeepsTheExistingFile) {
    // An output that throws between two writes (an encoder error) abandons its AtomicFile.
    glint::test::writeFile(path("out.png"), precious_);
    EXPECT_THROW(
        {
            glint::AtomicFile file(path("out.png"));
            const std::string part = "half an image";
            file.write(part.data(), part.size());
            throw std::runtime_error("the encoder failed");
        },
        std::runtime_error);
    EXPECT_EQ(glint::test::readFile(path("out.png")), precious_);
    EXPECT_EQ(listDirectory(dir_), std::vector<std::string>{"out.png"}) << "temporary left over";
}

TEST_F(AtomicFileTest, FailingWriteKeepsTheExistingFileAndRemovesTheTemporary) {
    constexpr rlim_t kLimit = 4096;
    const std::vector<unsigned char> big(16 * kLimit, 0x5a);
    glint::test::writeFile(path("out.tif"), precious_);
    try {
        FileSizeLimit limit(kLimit);
        glint::writeFileAtomically(path("out.tif"), big);
        FAIL() << "a write beyond the file size limit succeeded";
    } catch (const glint::Error& e) {
        EXPECT_EQ(e.loc().file, path("out.tif"));
        EXPECT_NE(e.message().find("cannot write"), std::string::npos) << e.message();
    }
    EXPECT_EQ(glint::test::readFile(path("out.tif")), precious_);
    EXPECT_EQ(listDirectory(dir_), std::vector<std::string>{"out.tif"}) << "temporary left over";
}

TEST_F(AtomicFileTest, FailingRenameKeepsTheTargetAndRemovesTheTemporary) {
    // rename() cannot put a file over a non-empty directory: the last step fails.
    fs::create_directory(path("out.exr"));
    glint::test::writeFile(path("out.exr/keep"), precious_);
    try {
        glint::writeFileAtomically(path("out.exr"), bytesOf("image"));
        FAIL() << "a file replaced a directory";
    } catch (const glint::Error& e) {
        EXPECT_NE(e.message().find("cannot rename"), std::string::npos) << e.message();
    }
    EXPECT_EQ(glint::test::readFile(path("out.exr/keep")), precious_);
    EXPECT_EQ(listDirectory(dir_), std::vector<std::string>{"out.exr"}) << "temporary left over";
}

TEST_F(AtomicFileTest, MissingDirectoryFailsBeforeAnythingIsWritten) {
    try {
        glint::AtomicFile file(path("no-such-dir/out.png"));
        FAIL() << "a temporary was created in a missing directory";
    } catch (const glint::Error& e) {
        EXPECT_EQ(e.loc().file, path("no-such-dir/out.png"));
        EXPECT_NE(e.message().find("cannot create temporary file"), std::string::npos)
            << e.message();
    }
    EXPECT_TRUE(listDirectory(dir_).empty());
}

TEST_F(AtomicFileTest, ConcurrentWritersOfOneTargetHaveTheirOwnTemporaries) {
    glint::AtomicFile first(path("out.jpg")), second(path("out.jpg"));
    EXPECT_NE(first.temporaryPath(), second.temporaryPath());
    first.write("1", 1);
    second.write("2", 1);
    first.commit();
    second.commit();
    // The last commit wins, whole; neither leaves a temporary.
    EXPECT_EQ(glint::test::readFile(path("out.jpg")), "2");
    EXPECT_EQ(listDirectory(dir_), std::vector<std::string>{"out.jpg"});
}

TEST_F(AtomicFileTest, TemporaryOfALongNameFitsTheFileNameLimit) {
    // 255 bytes is the file-name limit; the temporary adds a dot, the pid and a counter.
    const std::string name = std::string(251, 'n') + ".png";
    glint::writeFileAtomically(path(name), bytesOf("image"));
    EXPECT_EQ(listDirectory(dir_), std::vector<std::string>{name});
}

TEST_F(AtomicFileTest, WritingAfterCommitIsAnError) {
    glint::AtomicFile file(path("out.png"));
    file.commit();
    EXPECT_THROW(file.write("x", 1), glint::Error);
    EXPECT_EQ(glint::test::readFile(path("out.png")), "");
}

}  // namespace
