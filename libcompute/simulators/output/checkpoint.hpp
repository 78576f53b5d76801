// checkpoint.hpp — the whole simulation state in one versioned, lossless binary file.
//
// A checkpoint holds every data set (parameters, materials, every object group with every base
// attribute: name, element type, buffer flags, default value, the raw bytes of its elements,
// which attributes share a mutex, and the initial state captured for resets), which data set
// is active, and simulator metadata (step, simulated time, a free-form string map). Restoring
// reproduces every byte of every attribute, so a run continues bit-identically (docs/dem.md
// keeps F and T in the sphere group for exactly this). Views are not stored: they are made
// again on demand from the base attributes. Device buffer ids and dirty ranges are not stored
// either: after loading, every attribute is fully dirty and has no device buffer yet.
//
// File layout (this comment is the format's specification; integers and doubles are in the
// writer's byte order, which the marker lets a reader check):
//   header, 32 bytes:
//     0  char[8]  magic "VIPERCKP"
//     8  u32      format version (kCheckpointVersion)
//    12  u32      byte-order marker 0x01020304
//    16  u64      payload size in bytes
//    24  u64      FNV-1a 64 checksum of the payload
//   payload:
//     meta:      u64 step, f64 time, u32 n, n × (string key, string value)
//     u32 number of data sets, u32 active index (0xffffffff when there are none)
//     per data set: string name,
//                   u32 n, n × attribute (the parameters, sorted by name),
//                   group (the materials),
//                   u32 n, n × group
//     group:     string name, u8 object type, u64 size, u8 has initial state, u64 initial size,
//                u32 n, n × attribute
//     attribute: string name, u8 element type, u8 flags, 16 bytes default value,
//                u32 mutex leader (index of the first attribute sharing this one's mutex),
//                u64 elements, u64 byte count, bytes, u8 has initial state,
//                [u64 initial elements, u64 byte count, bytes]
//     string:    u32 length, bytes (UTF-8)
// Loading refuses, with a message naming the file and the problem: a file that is not a
// checkpoint, a newer version, another byte order, a truncated file (naming what was being
// read: "expected 1600 bytes of attribute 'spheres.velocity' of data set 'pour', found 1000"),
// a checksum mismatch and anything inconsistent in the payload. Values that are well formed but
// impossible (dt <= 0, a NaN position) are validate_checkpoint's to refuse.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "libcompute/runtime/data/data_set.hpp"

namespace viper::output {

inline constexpr std::uint32_t kCheckpointVersion = 1;
inline constexpr std::size_t kCheckpointHeaderSize = 32;

struct CheckpointMeta {
    std::uint64_t step = 0;
    double time = 0;                            // simulated time (s)
    std::map<std::string, std::string> values;  // free-form, for the simulator
    friend bool operator==(const CheckpointMeta&, const CheckpointMeta&) = default;
};

struct Checkpoint {
    DataSets data_sets;
    CheckpointMeta meta;
};

// Writes atomically (temporary file, fsync, rename): an existing checkpoint at `path` is
// replaced only by a complete new one. Throws Error naming the path on failure.
void save_checkpoint(const std::filesystem::path& path, const DataSets& data_sets,
                     const CheckpointMeta& meta);
Checkpoint load_checkpoint(const std::filesystem::path& path);

// The same in memory (tests, sending state over a network); `source` names the bytes in errors.
std::vector<std::byte> serialize_checkpoint(const DataSets& data_sets, const CheckpointMeta& meta);
Checkpoint deserialize_checkpoint(std::span<const std::byte> bytes, std::string_view source);

// ---- what a simulator's run records in the meta values, and checks on a restart ----
inline constexpr const char* kMetaSimulator = "simulator";       // "dem" (the default) or "sph"
inline constexpr const char* kMetaScene = "scene";               // the scene's name
inline constexpr const char* kMetaSceneSource = "scene_source";  // the file it was read from
inline constexpr const char* kMetaSceneHash = "scene_hash";      // scene_content_hash()

// FNV-1a 64 (hex) of the data sets as serialize_checkpoint writes them: the scene's canonical
// content (what it built, whatever the file's formatting), the same on every run of the scene.
std::string scene_content_hash(const DataSets& data_sets);

// Loading checks a checkpoint's structure; this checks its values with the rules a scene obeys
// (dem::validate_dem_data_set, sph::validate_sph_data_set, by meta "simulator"): a finite,
// non-negative time, a step count a run can reach (< 2^53), and every data set. Error starting
// with `source`, naming the data set, group, attribute and element.
void validate_checkpoint(const Checkpoint& checkpoint, std::string_view source);

}  // namespace viper::output
