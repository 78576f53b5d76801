// atomic_file_test.cpp — what a long run checks before its first write, the litter of killed
// runs it clears, and the lock that keeps one writer per output folder.
#include "libcompute/simulators/output/atomic_file.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <string>

#include "libcompute/runtime/error.hpp"
#include "simulators/output/output_test_support.hpp"

namespace viper::output {
namespace {

using test::read_text;
using test::TemporaryDirectory;
using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;
using ::testing::UnorderedElementsAre;

// Linux's pid_max is at most 2^22 = 4194304: no process ever has this id.
const std::string kEndedPid = "999999999";

// "<name>.tmp-<pid>", as write_file_atomically names its temporaries.
std::string temporary(std::string name, const std::string& pid) {
    return name.append(".tmp-").append(pid);
}

void touch(const std::filesystem::path& path) {
    std::ofstream(path) << "left behind";
}

std::vector<std::string> names_in(const std::filesystem::path& folder) {
    std::vector<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(folder))
        names.push_back(entry.path().filename().string());
    return names;
}

// ---- check_writable ----

TEST(CheckWritable, AcceptsANewFileInAnExistingFolderAndCreatesNothing) {
    TemporaryDirectory dir("check_writable_ok");
    check_writable(dir / "run.ckp");
    touch(dir / "old.ckp");
    check_writable(dir / "old.ckp");  // replaced by a rename, like any target
    EXPECT_THAT(names_in(dir.path()), UnorderedElementsAre("old.ckp"));
}

TEST(CheckWritable, RefusesAMissingFolderWithoutCreatingIt) {
    TemporaryDirectory dir("check_writable_missing");
    const auto path = dir / "no/such/run.ckp";
    EXPECT_THAT([&] { check_writable(path); },
                ThrowsMessage<Error>(AllOf(
                    HasSubstr("cannot write '" + path.string() + "'"),
                    HasSubstr("folder '" + (dir / "no/such").string() + "' does not exist"))));
    EXPECT_FALSE(std::filesystem::exists(dir / "no"));
}

TEST(CheckWritable, RefusesAFileInPlaceOfTheFolderAndAFolderInPlaceOfTheFile) {
    TemporaryDirectory dir("check_writable_kinds");
    touch(dir / "file");
    EXPECT_THAT(
        [&] { check_writable(dir / "file/run.ckp"); },
        ThrowsMessage<Error>(HasSubstr(": '" + (dir / "file").string() + "' is not a folder")));
    std::filesystem::create_directory(dir / "run.ckp");
    EXPECT_THAT([&] { check_writable(dir / "run.ckp"); },
                ThrowsMessage<Error>(HasSubstr("cannot write '" + (dir / "run.ckp").string() +
                                               "': it is a folder")));
}

TEST(CheckWritable, RefusesAFolderItMayNotWrite) {
    if (::geteuid() == 0)
        GTEST_SKIP() << "root may write any folder";
    TemporaryDirectory dir("check_writable_read_only");
    std::filesystem::create_directory(dir / "read-only");
    std::filesystem::permissions(
        dir / "read-only", std::filesystem::perms::owner_read | std::filesystem::perms::owner_exec);
    EXPECT_THAT([&] { check_writable(dir / "read-only/run.ckp"); },
                ThrowsMessage<Error>(HasSubstr("is not writable: Permission denied")));
    std::filesystem::permissions(dir / "read-only", std::filesystem::perms::owner_all);
}

// ---- remove_abandoned_temporaries ----

TEST(AbandonedTemporaries, OnlyThoseOfEndedProcessesAreRemoved) {
    TemporaryDirectory dir("abandoned");
    const std::string own = std::to_string(::getpid());
    const std::vector<std::string> files = {temporary("a_00000005.vtp", kEndedPid),
                                            temporary("run.ckp", kEndedPid),   // ended: removed
                                            "a_00000010.vtp.tmp-1",            // init runs: kept
                                            temporary("a_00000015.vtp", own),  // this process: kept
                                            "notes.tmp-x",
                                            "notes.tmp-",
                                            temporary("", kEndedPid),
                                            "a_00000000.vtp"};  // not temporaries
    for (const std::string& name : files)
        touch(dir / name);
    EXPECT_THAT(remove_abandoned_temporaries(dir.path()),
                UnorderedElementsAre(dir / temporary("a_00000005.vtp", kEndedPid),
                                     dir / temporary("run.ckp", kEndedPid)));
    EXPECT_THAT(names_in(dir.path()),
                UnorderedElementsAre("a_00000010.vtp.tmp-1", temporary("a_00000015.vtp", own),
                                     "notes.tmp-x", "notes.tmp-", temporary("", kEndedPid),
                                     "a_00000000.vtp"));
}

TEST(AbandonedTemporaries, APrefixLimitsThemToOneFilesTemporaries) {
    TemporaryDirectory dir("abandoned_prefix");
    touch(dir / temporary("run.ckp", kEndedPid));
    touch(dir / temporary("run.ckp.failed", kEndedPid));
    touch(dir / temporary("other.ckp", kEndedPid));
    EXPECT_THAT(remove_abandoned_temporaries(dir.path(), "run.ckp"),
                UnorderedElementsAre(dir / temporary("run.ckp", kEndedPid),
                                     dir / temporary("run.ckp.failed", kEndedPid)));
    EXPECT_THAT(names_in(dir.path()), UnorderedElementsAre(temporary("other.ckp", kEndedPid)));
}

TEST(AbandonedTemporaries, AMissingFolderHasNone) {
    TemporaryDirectory dir("abandoned_missing");
    EXPECT_TRUE(remove_abandoned_temporaries(dir / "absent").empty());
}

// ---- DirectoryLock ----

TEST(DirectoryLock, HoldsTheOwnersPidAndIsRemovedOnRelease) {
    TemporaryDirectory dir("lock_file");
    {
        const DirectoryLock lock(dir.path());
        EXPECT_EQ(lock.path(), dir / ".viper.lock");
        EXPECT_EQ(lock.unavailable(), "");  // held (the test folder's file system has locks)
        EXPECT_EQ(read_text(dir / ".viper.lock"), std::to_string(::getpid()) + "\n");
    }
    EXPECT_FALSE(std::filesystem::exists(dir / ".viper.lock"));
    const DirectoryLock again(dir.path());  // free once released
}

TEST(DirectoryLock, ASecondWriterIsRefusedNamingTheOwner) {
    TemporaryDirectory dir("lock_twice");
    const DirectoryLock first(dir.path());
    // flock(2) locks belong to an open file, so a second lock in this process conflicts as one
    // in another process would.
    const std::string pid = std::to_string(::getpid());
    EXPECT_THAT([&] { const DirectoryLock second(dir.path()); },
                ThrowsMessage<Error>(AllOf(
                    HasSubstr("output folder '" + dir.path().string() + "' is in use by process " +
                              pid + " ("),  // and its command line, from /proc
                    HasSubstr("which holds " + (dir / ".viper.lock").string()),
                    HasSubstr("two runs writing one folder would interleave their frames"),
                    HasSubstr("wait for it to end (tail --pid=" + pid + " -f /dev/null)"))));
    EXPECT_EQ(read_text(dir / ".viper.lock"), pid + "\n");  // the owner's record is untouched
}

TEST(DirectoryLock, AFolderThatCannotHoldTheLockIsNamed) {
    TemporaryDirectory dir("lock_missing");
    EXPECT_THAT([&] { const DirectoryLock lock(dir / "absent"); },
                ThrowsMessage<Error>(AllOf(
                    HasSubstr("cannot lock output folder '" + (dir / "absent").string() + "'"),
                    HasSubstr("No such file or directory"))));
}

}  // namespace
}  // namespace viper::output
