// atomic_file.cpp — see atomic_file.hpp.
#include "libcompute/simulators/output/atomic_file.hpp"

#include <cerrno>
#include <cstring>
#include <string>
#include <system_error>

#include "libcompute/runtime/error.hpp"

#if defined(__unix__) || defined(__APPLE__)
#include <fcntl.h>
#include <unistd.h>
#define VIPER_POSIX_FILES 1
#else
#include <process.h>
#include <fstream>
#endif

namespace viper::output {

namespace {

Error failure(const std::filesystem::path& path, const std::string& what, int error_number) {
    return Error("cannot write '" + path.string() + "': " + what + ": " +
                 std::strerror(error_number) + " (the previous file, if any, is unchanged)");
}

std::filesystem::path temporary_path(const std::filesystem::path& path) {
#ifdef VIPER_POSIX_FILES
    const long pid = static_cast<long>(::getpid());
#else
    const long pid = static_cast<long>(::_getpid());
#endif
    std::filesystem::path temporary = path;
    temporary += ".tmp-" + std::to_string(pid);
    return temporary;
}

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

}  // namespace viper::output
