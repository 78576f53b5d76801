// atomic_file.hpp — replace a file so that it is either the old or the complete new version, and
// keep one writer per output folder.
//
// The content goes to a temporary file beside the target ("<name>.tmp-<pid>"), which is then
// renamed over the target: readers and crashes never see a partial file, and an existing file
// survives any failure (full disk, bad permissions). With Durability::Sync the data and the
// directory entry are also flushed to the disk (fsync) before returning, so a checkpoint
// survives a power cut; frames skip that cost. A process killed between the two leaves its
// temporary behind; remove_abandoned_temporaries clears those of processes that have ended.
#pragma once

#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace viper::output {

enum class Durability { Rename, Sync };

// Throws Error naming `path` and the system's reason on failure; the target is then unchanged.
void write_file_atomically(const std::filesystem::path& path, std::span<const std::byte> bytes,
                           Durability durability = Durability::Rename);
void write_file_atomically(const std::filesystem::path& path, std::string_view text,
                           Durability durability = Durability::Rename);

// Error (naming `path` and the reason) unless write_file_atomically(path) can be expected to
// succeed: its folder exists, is a folder and may be written, and `path` is not a folder. Creates
// nothing: for a path given at the start of a long run, checked before its first write.
void check_writable(const std::filesystem::path& path);

// Removes the "<name>.tmp-<pid>" files in `folder` whose <name> starts with `name_prefix` (empty:
// any) and whose process no longer runs; those of running processes (this one included) stay.
// Returns the files removed. Meant for a folder this process owns (DirectoryLock) or for the
// temporaries of one file it alone writes.
std::vector<std::filesystem::path> remove_abandoned_temporaries(const std::filesystem::path& folder,
                                                                std::string_view name_prefix = {});

// An advisory lock on an output folder for as long as the object lives: flock(2) on
// <folder>/.viper.lock, a file holding the owner's process id. A second writer, in this process
// or another, is refused with an Error naming the owner's pid and command line; the lock ends
// with its process, however that ends, and the file is removed on release. On a file system
// without locks (flock fails with ENOLCK, EOPNOTSUPP or ENOSYS) the folder is written unlocked
// and unavailable() says why, for the caller to warn. (POSIX; on other systems no lock is
// taken, and unavailable() says so.)
class DirectoryLock {
  public:
    explicit DirectoryLock(const std::filesystem::path& folder);
    ~DirectoryLock();
    DirectoryLock(const DirectoryLock&) = delete;
    DirectoryLock& operator=(const DirectoryLock&) = delete;

    static constexpr std::string_view kFileName = ".viper.lock";
    const std::filesystem::path& path() const { return path_; }
    // Empty while the lock is held; else why the folder could not be locked.
    const std::string& unavailable() const { return unavailable_; }

  private:
    std::filesystem::path path_;
    int descriptor_ = -1;
    std::string unavailable_;
};

}  // namespace viper::output
