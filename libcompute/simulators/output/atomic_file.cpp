// atomic_file.cpp — see atomic_file.hpp.
#include "libcompute/simulators/output/atomic_file.hpp"

#include <cerrno>
#include <charconv>
#include <cstring>
#include <fstream>
#include <string>
#include <system_error>

#include "libcompute/runtime/error.hpp"

#if defined(__unix__) || defined(__APPLE__)
#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <csignal>
#define VIPER_POSIX_FILES 1
#else
#include <process.h>
#endif

namespace viper::output {

namespace {

Error failure(const std::filesystem::path& path, const std::string& what, int error_number) {
    return Error("cannot write '" + path.string() + "': " + what + ": " +
                 std::strerror(error_number) + " (the previous file, if any, is unchanged)");
}

constexpr std::string_view kTemporaryMarker = ".tmp-";

long own_pid() {
#ifdef VIPER_POSIX_FILES
    return static_cast<long>(::getpid());
#else
    return static_cast<long>(::_getpid());
#endif
}

std::filesystem::path temporary_path(const std::filesystem::path& path) {
    std::filesystem::path temporary = path;
    temporary += std::string(kTemporaryMarker) + std::to_string(own_pid());
    return temporary;
}

#ifdef VIPER_POSIX_FILES
// The pid of a temporary file name "<name>.tmp-<pid>" whose <name> starts with `prefix`; 0 for
// any other name.
long temporary_owner(std::string_view file_name, std::string_view prefix) {
    const auto marker = file_name.rfind(kTemporaryMarker);
    if (marker == std::string_view::npos || marker == 0 || !file_name.starts_with(prefix) ||
        marker < prefix.size())
        return 0;
    const std::string_view digits = file_name.substr(marker + kTemporaryMarker.size());
    long pid = 0;
    const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), pid);
    if (digits.empty() || error != std::errc{} || end != digits.data() + digits.size() || pid <= 0)
        return 0;
    return pid;
}

bool process_runs(long pid) {
    // EPERM: it runs, as another user.
    return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
}

// The pid a lock file holds; 0 before its owner has written it.
long lock_owner(int descriptor) {
    char text[32] = {};
    const ssize_t length = ::pread(descriptor, text, sizeof text - 1, 0);
    long pid = 0;
    if (length <= 0 || std::from_chars(text, text + length, pid).ec != std::errc{} || pid <= 0)
        return 0;
    return pid;
}

// "viper run scene.json --out frames", where /proc shows it; empty elsewhere.
std::string command_line(long pid) {
    std::ifstream file("/proc/" + std::to_string(pid) + "/cmdline", std::ios::binary);
    std::string command, argument;
    while (std::getline(file, argument, '\0'))
        command += (command.empty() ? "" : " ") + argument;
    return command;
}

Error folder_in_use(const std::filesystem::path& folder, const std::filesystem::path& lock,
                    long pid) {
    std::string owner = "another process";
    std::string wait = "wait for it to end";
    if (pid > 0) {
        owner = "process " + std::to_string(pid);
        const std::string command = command_line(pid);
        if (!command.empty())
            owner += " (" + command + ")";
        wait = "wait for it to end (tail --pid=" + std::to_string(pid) + " -f /dev/null)";
    }
    return Error("output folder '" + folder.string() + "' is in use by " + owner +
                 ", which holds " + lock.string() +
                 ": two runs writing one folder would interleave their frames; " + wait +
                 " or write to another folder");
}
#endif

}  // namespace

void write_file_atomically(const std::filesystem::path& path, std::span<const std::byte> bytes,
                           Durability durability) {
    const std::filesystem::path temporary = temporary_path(path);
#ifdef VIPER_POSIX_FILES
    const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) {
        throw failure(path, "cannot create '" + temporary.string() + "'", errno);
    }
    const auto abandon = [&](const std::string& what) {
        const int error_number = errno;
        ::close(fd);
        ::unlink(temporary.c_str());
        return failure(path, what, error_number);
    };
    const std::byte* data = bytes.data();
    std::size_t left = bytes.size();
    while (left > 0) {
        const ssize_t written = ::write(fd, data, left);
        if (written < 0) {
            if (errno == EINTR) {
                continue;
            }
            throw abandon("write failed");
        }
        data += written;
        left -= static_cast<std::size_t>(written);
    }
    if (durability == Durability::Sync && ::fsync(fd) != 0) {
        throw abandon("fsync failed");
    }
    if (::close(fd) != 0) {
        const int error_number = errno;
        ::unlink(temporary.c_str());
        throw failure(path, "close failed", error_number);
    }
    if (::rename(temporary.c_str(), path.c_str()) != 0) {
        const int error_number = errno;
        ::unlink(temporary.c_str());
        throw failure(path, "rename from '" + temporary.string() + "' failed", error_number);
    }
    if (durability == Durability::Sync) {
        // Make the rename itself durable: flush the directory entry.
        const std::filesystem::path folder =
            path.parent_path().empty() ? std::filesystem::path(".") : path.parent_path();
        const int dir = ::open(folder.c_str(), O_RDONLY | O_CLOEXEC);
        if (dir >= 0) {
            ::fsync(dir);
            ::close(dir);
        }
    }
#else
    (void)durability;
    {
        std::ofstream file(temporary, std::ios::binary | std::ios::trunc);
        if (!file) {
            throw failure(path, "cannot create '" + temporary.string() + "'", errno);
        }
        file.write(reinterpret_cast<const char*>(bytes.data()),
                   static_cast<std::streamsize>(bytes.size()));
        file.close();
        if (!file) {
            const int error_number = errno;
            std::error_code ignored;
            std::filesystem::remove(temporary, ignored);
            throw failure(path, "write failed", error_number);
        }
    }
    std::error_code error;
    std::filesystem::rename(temporary, path, error);
    if (error) {
        std::error_code ignored;
        std::filesystem::remove(temporary, ignored);
        throw Error("cannot write '" + path.string() + "': rename failed: " + error.message() +
                    " (the previous file, if any, is unchanged)");
    }
#endif
}

void write_file_atomically(const std::filesystem::path& path, std::string_view text,
                           Durability durability) {
    write_file_atomically(
        path,
        std::span<const std::byte>(reinterpret_cast<const std::byte*>(text.data()), text.size()),
        durability);
}

void check_writable(const std::filesystem::path& path) {
    const std::filesystem::path folder =
        path.parent_path().empty() ? std::filesystem::path(".") : path.parent_path();
    const auto refuse = [&path](const std::string& reason) {
        return Error("cannot write '" + path.string() + "': " + reason);
    };
    std::error_code error;
    const auto folder_status = std::filesystem::status(folder, error);
    if (error && folder_status.type() != std::filesystem::file_type::not_found)
        throw refuse("cannot look at folder '" + folder.string() + "': " + error.message());
    if (!std::filesystem::exists(folder_status))
        throw refuse("folder '" + folder.string() + "' does not exist");
    if (!std::filesystem::is_directory(folder_status))
        throw refuse("'" + folder.string() + "' is not a folder");
    if (std::filesystem::is_directory(std::filesystem::status(path, error)))
        throw refuse("it is a folder");
#ifdef VIPER_POSIX_FILES
    if (::access(folder.c_str(), W_OK | X_OK) != 0)
        throw refuse("folder '" + folder.string() + "' is not writable: " + std::strerror(errno));
#endif
}

std::vector<std::filesystem::path> remove_abandoned_temporaries(const std::filesystem::path& folder,
                                                                std::string_view name_prefix) {
    std::vector<std::filesystem::path> removed;
#ifdef VIPER_POSIX_FILES
    std::error_code error;
    for (const auto& entry : std::filesystem::directory_iterator(folder, error)) {
        std::error_code ignored;
        if (!entry.is_regular_file(ignored))
            continue;
        const std::string name = entry.path().filename().string();
        const long pid = temporary_owner(name, name_prefix);
        if (pid > 0 && !process_runs(pid) && std::filesystem::remove(entry.path(), ignored))
            removed.push_back(entry.path());
    }
#else
    // Without a portable way to ask whether a process runs, every temporary stays.
    (void)folder;
    (void)name_prefix;
#endif
    return removed;
}

DirectoryLock::DirectoryLock(const std::filesystem::path& folder)
    : path_(folder / std::string(kFileName)) {
#ifdef VIPER_POSIX_FILES
    const auto failure = [&](const std::string& what, int error_number) {
        return Error("cannot lock output folder '" + folder.string() + "': " + what + " '" +
                     path_.string() + "': " + std::strerror(error_number));
    };
    // The previous owner removes the file when it lets go, so a file locked here may already be
    // unlinked: then the lock is on a file nobody else will open, and the new one is tried.
    for (int attempt = 0; attempt < 100; ++attempt) {
        const int descriptor = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
        if (descriptor < 0)
            throw failure("cannot create", errno);
        if (::flock(descriptor, LOCK_EX | LOCK_NB) != 0) {
            const int error_number = errno;
            const long owner = error_number == EWOULDBLOCK ? lock_owner(descriptor) : 0;
            ::close(descriptor);
            if (error_number == ENOLCK || error_number == EOPNOTSUPP || error_number == ENOSYS) {
                // Nobody can hold a lock here: the file is only litter.
                ::unlink(path_.c_str());
                unavailable_ = "the file system of '" + folder.string() +
                               "' has no locks (flock: " + std::strerror(error_number) +
                               "): a second run into it would not be refused";
                return;
            }
            if (error_number != EWOULDBLOCK)
                throw failure("cannot flock", error_number);
            throw folder_in_use(folder, path_, owner);
        }
        struct stat opened {};
        struct stat named {};
        if (::fstat(descriptor, &opened) == 0 && ::stat(path_.c_str(), &named) == 0 &&
            opened.st_dev == named.st_dev && opened.st_ino == named.st_ino) {
            const std::string pid = std::to_string(own_pid()) + "\n";
            if (::ftruncate(descriptor, 0) != 0 ||
                ::pwrite(descriptor, pid.data(), pid.size(), 0) != ssize_t(pid.size())) {
                const int error_number = errno;
                ::unlink(path_.c_str());
                ::close(descriptor);
                throw failure("cannot write", error_number);
            }
            descriptor_ = descriptor;
            return;
        }
        ::close(descriptor);
    }
    throw Error("cannot lock output folder '" + folder.string() + "': " + path_.string() +
                " keeps being replaced");
#else
    unavailable_ = "folders are locked only on POSIX systems: a second run into '" +
                   folder.string() + "' would not be refused";
#endif
}

DirectoryLock::~DirectoryLock() {
#ifdef VIPER_POSIX_FILES
    if (descriptor_ >= 0) {
        // Unlinked while still locked: whoever opened it meanwhile sees it gone and retries.
        ::unlink(path_.c_str());
        ::close(descriptor_);
    }
#endif
}

}  // namespace viper::output
