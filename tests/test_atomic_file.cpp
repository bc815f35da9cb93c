// The one atomic file writer (subsystems/common/atomic_file.h): a new file, a
// replaced one, many writers of one file at once, and failures that leave
// the target as it was and no temporary behind.
#include "subsystems/common/atomic_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "tests/scratch_files.h"

namespace catapult {
namespace {

namespace fs = std::filesystem;
using test_files::readFile;
using test_files::scratch;

// Names in the folder of path other than path's own.
std::vector<std::string> othersBeside(const fs::path& path) {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(path.parent_path()))
        if (e.path().filename() != path.filename()) names.push_back(e.path().filename().string());
    return names;
}

TEST(AtomicFile, WritesAndReplacesWholeWithNoTemporaryLeft) {
    const fs::path dir = scratch("atomic", "replace");
    fs::remove_all(dir);
    fs::create_directories(dir);
    const fs::path p = dir / "summary.json";
    writeFileAtomic(p.string(), "first\n");
    EXPECT_EQ(readFile(p.string()), "first\n");
    const std::string binary("a\0b\r\n", 5);
    writeFileAtomic(p.string(), binary);
    EXPECT_EQ(readFile(p.string()), binary);
    EXPECT_TRUE(othersBeside(p).empty());
}

TEST(AtomicFile, ConcurrentWritersOfOneFileLeaveOneWholeText) {
    const fs::path dir = scratch("atomic", "concurrent");
    fs::remove_all(dir);
    fs::create_directories(dir);
    const fs::path p = dir / "summary.csv";
    std::vector<std::thread> writers;
    for (int w = 0; w < 4; ++w)
        writers.emplace_back([&, w] {
            for (int i = 0; i < 50; ++i) writeFileAtomic(p.string(), std::string(1000 + w, char('a' + w)));
        });
    for (std::thread& t : writers) t.join();
    const std::string text = readFile(p.string());
    ASSERT_GE(text.size(), 1000u);
    const int w = int(text.size()) - 1000;
    EXPECT_EQ(text, std::string(1000 + w, char('a' + w))) << "a whole text of one writer";
    EXPECT_TRUE(othersBeside(p).empty());
}

TEST(AtomicFile, AFailedWriteNamesTheFileAndChangesNothing) {
    const fs::path dir = scratch("atomic", "failures");
    fs::remove_all(dir);
    fs::create_directories(dir);
    // No folder to write into.
    try {
        writeFileAtomic((dir / "missing" / "x.csv").string(), "text");
        ADD_FAILURE() << "no error";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("cannot write " + (dir / "missing" / "x.csv").string()),
                  std::string::npos)
            << e.what();
    }
    // The target is a folder that is not empty: the rename fails, the folder
    // stays as it was and the temporary is removed.
    const fs::path target = dir / "run";
    fs::create_directories(target / "inside");
    try {
        writeFileAtomic(target.string(), "text");
        ADD_FAILURE() << "no error";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("cannot rename"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find(" to " + target.string()), std::string::npos) << e.what();
    }
    EXPECT_TRUE(fs::is_directory(target / "inside"));
    std::vector<std::string> left;
    for (const auto& e : fs::directory_iterator(dir)) left.push_back(e.path().filename().string());
    EXPECT_EQ(left, std::vector<std::string>{"run"});
}

}  // namespace
}  // namespace catapult
