// pvd_fuzzer.cpp — libFuzzer target for read_pvd, which reads the .pvd collection a previous run
// left in the output folder (a frame series continues it). read_pvd takes a path, so each input
// is written to an anonymous in-memory file (memfd) and read through /proc/self/fd: nothing is
// left on disk, whichever way the fuzzer exits.
#include <sys/mman.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "fuzz/fuzz_contract.hpp"
#include "libcompute/simulators/output/frame_writer.hpp"

namespace {

struct InputFile {
    int fd = memfd_create("viper_fuzz_pvd", 0);
    std::filesystem::path path = "/proc/self/fd/" + std::to_string(fd);
};

const InputFile& input_file() {
    static const InputFile file;
    if (file.fd < 0) {
        std::perror("fuzz_pvd: memfd_create");
        std::abort();
    }
    return file;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const InputFile& file = input_file();
    if (ftruncate(file.fd, 0) != 0 ||
        (size > 0 && pwrite(file.fd, data, size, 0) != static_cast<ssize_t>(size))) {
        std::perror("fuzz_pvd: writing the input");
        std::abort();
    }
    viper::fuzz::expect_success_or_error(
        [&] { static_cast<void>(viper::output::read_pvd(file.path)); });
    return 0;
}
