// Autosave and crash recovery: the recovery files of a program that ended without closing are
// found (and only those), load back exactly, and a clean exit leaves nothing behind.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/doc/command_registry.h"
#include "core/doc/document.h"
#include "core/doc/project_file.h"
#include "core/doc/recovery.h"
#include "core/mesh/validate.h"
#include "core/util/errors.h"

using namespace easytoy;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

fs::path temp_dir(const std::string& name) {
    fs::path p = fs::temp_directory_path() / ("easytoy_recovery_test_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(p);
    fs::create_directories(p);
    return p;
}

void step(Document& doc, const json& s) {
    StepContext ctx;
    doc.execute(CommandRegistry::builtin().make(s, doc, ctx));
}

void two_spheres(Document& doc) {
    step(doc, {{"op", "primitive"}, {"id", "a"}, {"shape", "sphere"}, {"center", {0, 0, 0}}, {"size", {20, 20, 20}}});
    step(doc, {{"op", "primitive"}, {"id", "b"}, {"shape", "sphere"}, {"center", {30, 0, 0}}, {"size", {10, 10, 10}}});
}

//! A child process that writes a recovery file and then dies without any clean-up, as kill -9
//! or a crash would leave things.
void crash_after_autosave(const fs::path& dir, const std::string& original) {
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
        Document doc;
        two_spheres(doc);
        auto* writer = new RecoveryWriter(dir);  // never destroyed: nothing is cleaned up
        writer->write(doc, original);
        ::_exit(0);
    }
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
}

}  // namespace

TEST(Recovery, ARunningProgramsFileIsNotOfferedAndACleanExitLeavesNothing) {
    const fs::path dir = temp_dir("running");
    {
        Document doc;
        two_spheres(doc);
        RecoveryWriter writer(dir);
        writer.write(doc, "/somewhere/toy.etoy");
        EXPECT_TRUE(fs::exists(writer.project_file()));
        EXPECT_TRUE(find_orphaned_recoveries(dir).empty()) << "our own lock is held";
        writer.discard();
        EXPECT_FALSE(fs::exists(writer.project_file()));
        writer.write(doc, "");
    }
    EXPECT_TRUE(fs::is_empty(dir)) << "the destructor removes the files and the lock";
    EXPECT_TRUE(find_orphaned_recoveries(dir).empty());
}

TEST(Recovery, AKilledProgramsDesignIsFoundAndLoadsBackExactly) {
    const fs::path dir = temp_dir("killed");
    crash_after_autosave(dir, "/home/maker/teddy.etoy");
    const auto found = find_orphaned_recoveries(dir);
    ASSERT_EQ(found.size(), 1u);
    EXPECT_EQ(found[0].original_path, "/home/maker/teddy.etoy");
    EXPECT_EQ(found[0].objects, 2u);

    Document expected;
    two_spheres(expected);
    Document doc;
    load_recovery(doc, found[0]);
    EXPECT_TRUE(doc.modified()) << "a recovered design is not saved anywhere yet";
    ASSERT_EQ(doc.objects().size(), 2u);
    for (const SceneObject& o : doc.objects()) EXPECT_TRUE(validate(o.world_mesh()).ok) << o.id;
    // Meshes are bit-exact: the project bytes (camera aside, both default) are equal.
    EXPECT_EQ(project_to_bytes(doc), project_to_bytes(expected));

    discard_recovery(found[0]);
    EXPECT_TRUE(find_orphaned_recoveries(dir).empty());
    EXPECT_TRUE(fs::is_empty(dir)) << "the dead program's lock file goes too";
}

TEST(Recovery, APidReusedByANewProgramKeepsTheOldDesign) {
    const fs::path dir = temp_dir("reuse");
    // A dead program that had our pid left its files under our name.
    Document doc;
    two_spheres(doc);
    const std::string stem = "recovery-" + std::to_string(::getpid());
    {
        RecoveryWriter first(dir);
        first.write(doc, "old.etoy");
        fs::copy_file(first.project_file(), dir / "keep.etoy");
        fs::copy_file(dir / (stem + ".json"), dir / "keep.json");
    }
    fs::rename(dir / "keep.etoy", dir / (stem + ".etoy"));
    fs::rename(dir / "keep.json", dir / (stem + ".json"));
    RecoveryWriter second(dir);
    const auto found = find_orphaned_recoveries(dir);
    ASSERT_EQ(found.size(), 1u);
    EXPECT_EQ(found[0].original_path, "old.etoy");
}

TEST(Recovery, HalfWrittenOrForeignMetadataIsIgnored) {
    const fs::path dir = temp_dir("foreign");
    std::ofstream(dir / "recovery-999999.json") << "{\"original_path\": ";  // cut short
    std::ofstream(dir / "recovery-999999.etoy") << "not a zip";
    std::ofstream(dir / "notes.json") << "{}";
    EXPECT_TRUE(find_orphaned_recoveries(dir).empty());
    EXPECT_TRUE(find_orphaned_recoveries(dir / "missing").empty());
}

TEST(Recovery, AnUnusableFolderIsAClearError) {
    const fs::path dir = temp_dir("unusable");
    std::ofstream(dir / "file") << "x";
    try {
        RecoveryWriter w(dir / "file" / "sub");
        FAIL() << "expected IoError";
    } catch (const IoError& e) {
        EXPECT_NE(std::string(e.what()).find("recovery folder"), std::string::npos) << e.what();
    }
}

TEST(Recovery, AWriteOvertakenByADiscardWritesNothing) {
    const fs::path dir = temp_dir("overtaken");
    Document doc;
    two_spheres(doc);
    RecoveryWriter writer(dir);
    const ProjectSnapshot snapshot = snapshot_of(doc);  // taken before the user saved
    const std::uint64_t generation = writer.generation();
    writer.discard();                                     // the save
    writer.write(snapshot, "", generation);               // the worker finishes late
    EXPECT_FALSE(writer.has_file());
    EXPECT_FALSE(fs::exists(writer.project_file()));
    writer.write(snapshot, "", writer.generation());
    EXPECT_TRUE(fs::exists(writer.project_file()));
}
