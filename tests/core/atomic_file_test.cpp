// Tests of src/core/util/atomic_file.h: whole files or none, through the writers too.
#include "core/util/atomic_file.h"

#include <gtest/gtest.h>

#include <csignal>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include "core/mesh/io.h"

#include "io_test_support.h"

namespace easytoy {
namespace {

using namespace easytoy::test;

class AtomicFileTest : public TempDirTest {};

TEST_F(AtomicFileTest, ReplacesTheFileWhole) {
    const fs::path file = dir_ / "a.txt";
    write_file_atomically(file, "first");
    EXPECT_EQ(slurp(file), "first");
    ::chmod(file.c_str(), 0640);
    write_file_atomically(file, std::string(200'000, 'x'));  // beyond one buffer
    EXPECT_EQ(slurp(file), std::string(200'000, 'x'));
    EXPECT_EQ(fs::status(file).permissions() & fs::perms::all, fs::perms(0640));  // kept
    EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1);
}

TEST_F(AtomicFileTest, IntoAMissingFolderFails) {
    const fs::path file = dir_ / "no" / "such" / "folder" / "cube.obj";
    const std::string msg = error_of<IoError>([&] { write_mesh(Mesh::from_soup(grid_cube(1)), file); });
    EXPECT_NE(msg.find(dir_.string()), std::string::npos) << msg;
    EXPECT_NE(msg.find("No such file or directory"), std::string::npos) << msg;
    // A path through a regular file.
    spit(dir_ / "plain", "x");
    EXPECT_NE(error_of<IoError>([&] { write_file_atomically(dir_ / "plain" / "x.stl", "y"); }).find("Not a directory"),
              std::string::npos);
    // A folder where the file should be.
    fs::create_directory(dir_ / "taken.glb");
    EXPECT_NE(error_of<IoError>([&] { write_file_atomically(dir_ / "taken.glb", "y"); }).find("Is a directory"),
              std::string::npos);
}

TEST_F(AtomicFileTest, IntoAReadOnlyFolderLeavesTheOldFile) {
    const fs::path folder = dir_ / "ro", file = folder / "cube.stl";
    fs::create_directory(folder);
    write_file_atomically(file, "old");
    ::chmod(folder.c_str(), 0555);
    // root ignores permission bits; sysfs refuses even root, so that folder stands in for it.
    const bool root = ::geteuid() == 0;
    const fs::path target = root ? fs::path("/sys/easytoy_cube.stl") : file;
    const std::string msg = error_of<IoError>([&] { write_mesh(Mesh::from_soup(grid_cube(1)), target); });
    EXPECT_NE(msg.find(target.string()), std::string::npos) << msg;
    EXPECT_TRUE(msg.find("Permission denied") != std::string::npos || msg.find("Read-only") != std::string::npos)
        << msg;
    EXPECT_EQ(slurp(file), "old");
}

TEST_F(AtomicFileTest, FailingMidwayLeavesTheOldFile) {
    const fs::path file = dir_ / "spot.ply";
    write_file_atomically(file, "old");
    // A full disk, simulated with a file-size limit: write() fails with EFBIG halfway.
    std::signal(SIGXFSZ, SIG_IGN);
    rlimit old_limit{};
    ::getrlimit(RLIMIT_FSIZE, &old_limit);
    rlimit small = old_limit;
    small.rlim_cur = 100'000;
    ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
    const std::string msg = error_of<IoError>([&] { write_mesh(read_mesh(kSpot).mesh, file); });
    ::setrlimit(RLIMIT_FSIZE, &old_limit);
    EXPECT_NE(msg.find("cannot write " + file.string() + ": File too large"), std::string::npos) << msg;
    EXPECT_EQ(slurp(file), "old");
    EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1);  // no temp left

    // A writer that throws: the same exception comes out, the old file stays.
    EXPECT_THROW(write_file_atomically(file,
                                       [](std::ostream& out) {
                                           out << "half";
                                           throw InvalidInput("writer gave up");
                                       }),
                 InvalidInput);
    EXPECT_EQ(slurp(file), "old");
    EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1);
}

}  // namespace
}  // namespace easytoy
