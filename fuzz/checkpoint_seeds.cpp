// checkpoint_seeds.cpp — writes the checkpoint fuzzer's seeds with serialize_checkpoint, so they
// always follow the current format: one checkpoint per scene of the scene corpus that loads and
// gives a small file (DEM, SPH and LabSphere data sets, several data sets, materials, initial
// states), and one without data sets. Each is checked to read back to the same bytes. The
// corpus's hand_*.json scenes are there to give seeds: one that is refused or too large fails.
//
//   fuzz_checkpoint_seeds <scene corpus dir> <output dir>
#include <algorithm>
#include <cstddef>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "libcompute/runtime/error.hpp"
#include "libcompute/simulators/output/checkpoint.hpp"
#include "libcompute/simulators/scene/scene.hpp"

namespace {

namespace fs = std::filesystem;
using viper::output::CheckpointMeta;

// Larger seeds slow every execution down (libFuzzer's -max_len follows the largest seed).
constexpr std::size_t kMaxSeedBytes = std::size_t{16} * 1024;

std::string read_text(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

// Serializes, checks the bytes read back and serialize again to themselves, writes the file.
bool write_seed(const fs::path& path, const viper::DataSets& data_sets,
                const CheckpointMeta& meta) {
    const std::vector<std::byte> bytes = viper::output::serialize_checkpoint(data_sets, meta);
    if (bytes.size() > kMaxSeedBytes) {
        return false;
    }
    const viper::output::Checkpoint back =
        viper::output::deserialize_checkpoint(bytes, path.string());
    if (viper::output::serialize_checkpoint(back.data_sets, back.meta) != bytes) {
        throw viper::Error(path.string() + ": does not read back to the same bytes");
    }
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes.data()),
              static_cast<std::streamsize>(bytes.size()));
    return true;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 3) {
        std::cerr << "usage: fuzz_checkpoint_seeds <scene corpus dir> <output dir>\n";
        return 2;
    }
    try {
        const fs::path scenes = argv[1];
        const fs::path out = argv[2];
        fs::remove_all(out);
        fs::create_directories(out);
        std::vector<fs::path> files(fs::directory_iterator(scenes), fs::directory_iterator{});
        std::sort(files.begin(), files.end());
        int written = 0;
        int refused = 0;
        int too_large = 0;
        std::uint64_t step = 0;
        for (const fs::path& file : files) {
            const bool must_give_seed = file.filename().string().starts_with("hand_");
            viper::scene::Scene scene;
            try {
                scene = viper::scene::parse_scene(read_text(file), file.filename().string());
            } catch (const viper::Error& error) {
                if (must_give_seed) {
                    throw;
                }
                ++refused;  // a seed that tests a refusal
                continue;
            }
            ++step;
            const CheckpointMeta meta{
                .step = step * 1000,
                .time = static_cast<double>(step) * 0.125,
                .values = {{"scene", file.stem().string()}, {"simulator", scene.simulator}}};
            if (write_seed(out / (file.stem().string() + ".ckp"), scene.data_sets, meta)) {
                ++written;
            } else if (must_give_seed) {
                throw viper::Error(file.string() + ": its checkpoint is over " +
                                   std::to_string(kMaxSeedBytes) + " bytes");
            } else {
                ++too_large;
            }
        }
        write_seed(out / "no_data_sets.ckp", viper::DataSets{}, CheckpointMeta{});
        ++written;
        std::cout << "fuzz_checkpoint_seeds: " << written << " seeds in " << out.string() << " ("
                  << files.size() << " scenes: " << refused << " refused, " << too_large
                  << " with checkpoints over " << kMaxSeedBytes << " bytes)\n";
        return written > 1 ? 0 : 1;
    } catch (const std::exception& e) {
        std::cerr << "fuzz_checkpoint_seeds: " << e.what() << '\n';
        return 1;
    }
}
