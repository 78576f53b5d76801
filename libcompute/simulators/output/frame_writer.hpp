// frame_writer.hpp — snapshots of a DEM sphere group for ParaView, OVITO, ASE and spreadsheets.
//
// Formats (one file per frame, named <directory>/<scene>_<step, 8+ digits>.<ext>):
//   vtp     VTK XML PolyData, appended raw binary (default) or ASCII, plus <scene>.pvd, a
//           collection indexing every frame with its time so ParaView opens the series at once.
//           Points are the sphere centres in Float64; every other attribute of the group is
//           point data (radius, velocity, angular_velocity, material, mass, force, …); field
//           data TimeValue and Step.
//   lammps  LAMMPS text dump: ITEM: TIMESTEP / NUMBER OF ATOMS / BOX BOUNDS ff ff ff /
//           ATOMS id type x y z vx vy vz radius omegax omegay omegaz diameter mass (OVITO,
//           LAMMPS tools, the columns of granular dumps); id = index + 1, type = material + 1.
//   xyz     extended XYZ (OVITO, ASE): Lattice, Origin, Properties=species:S:1:pos:R:3:
//           velo:R:3:radius:R:1:angular_velocity:R:3:mass:R:1:material:I:1, Time, Step,
//           pbc="F F F". species is the label chosen for the sphere's material
//           (WriterOptions::species: in viper run the material's name, or the symbol the scene's
//           run.output.species gives it, since ASE reads only chemical symbols), else the
//           chemical symbol of atomic number material + 1 (H, He, Li, …); material has the index.
//   csv     a header row, then one row per sphere: id (the index, from 0), x, y, z, then every
//           other attribute (vectors as name_x, name_y, name_z[, name_w]).
// docs/output-formats.md lists every column. Positions are the exact centres position +
// position_low in double (dem::centre); all numbers, the times of TimeValue and the .pvd
// included, are written in the shortest form that reads back to the same float or double.
//
// Every file is written to a temporary file and renamed over the target, so a crash or a full
// disk never leaves a torn frame and never destroys an earlier one. Writers read the data set
// without locking: call them between iterations (the simulator's control sequence) or hold the
// attributes' locks. The box of lammps and xyz is the data set's domain_min/domain_max when
// they are finite (|x| < 1e29), else the spheres' bounding box.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "libcompute/runtime/data/data_set.hpp"

namespace viper::output {

enum class Format : std::uint8_t { Vtp, LammpsDump, ExtendedXyz, Csv };

std::string_view to_string(Format format);  // "vtp", "lammps", "xyz", "csv"
std::string_view extension(Format format);  // ".vtp", ".dump", ".xyz", ".csv"
// Accepts the names above and "vtk", "dump", "extxyz" (any case); Error listing the valid ones.
Format format_from_string(std::string_view name);

struct FrameInfo {
    std::uint64_t step = 0;
    double time = 0;
};

struct WriterOptions {
    std::string group = "spheres";  // the sphere ObjectGroup to write
    bool binary = true;             // vtp: appended raw binary (false: ASCII)
    // xyz: per data set name, the species of each material index (scene::frame_species gives
    // the scene's choice); a material without one gets the element of atomic number index + 1.
    std::map<std::string, std::vector<std::string>, std::less<>> species = {};
};

// ---- one file per call ----
void write_vtp(const std::filesystem::path& path, const ObjectGroup& spheres,
               const FrameInfo& frame, bool binary = true);
void write_lammps_dump(const std::filesystem::path& path, const DataSet& data_set,
                       const ObjectGroup& spheres, const FrameInfo& frame);
// `species[m]`: the species of material m (docs/output-formats.md).
void write_extended_xyz(const std::filesystem::path& path, const DataSet& data_set,
                        const ObjectGroup& spheres, const FrameInfo& frame,
                        const std::vector<std::string>& species = {});
void write_csv(const std::filesystem::path& path, const ObjectGroup& spheres);

// One frame listed in a .pvd collection; `file` relative to the .pvd's folder.
struct PvdEntry {
    double time = 0;
    std::string file;
};
void write_pvd(const std::filesystem::path& path, const std::vector<PvdEntry>& entries);
// The entries of an existing .pvd written by write_pvd (empty when the file does not exist).
std::vector<PvdEntry> read_pvd(const std::filesystem::path& path);

// ---- series ----
class FrameWriter {
  public:
    virtual ~FrameWriter() = default;
    // Writes the configured group of `data_set` as one frame; returns the file written.
    virtual std::filesystem::path write(const DataSet& data_set, const FrameInfo& frame) = 0;
    virtual Format format() const = 0;
    // <directory>/<scene>_<step>.<ext>, the step zero-padded to 8 digits (more when larger).
    virtual std::filesystem::path frame_path(std::uint64_t step) const = 0;
    virtual const std::filesystem::path& directory() const = 0;
    // The file that opens the whole series (vtp: <directory>/<scene>.pvd); empty for the other
    // formats, whose frames are opened as a numbered sequence.
    virtual std::filesystem::path series_path() const = 0;
    // The temporaries of killed runs removed from the folder at the start (atomic_file.hpp).
    virtual const std::vector<std::filesystem::path>& removed_leftovers() const = 0;
    // Empty while the folder is locked; else why it could not be (DirectoryLock::unavailable).
    virtual const std::string& lock_unavailable() const = 0;
};

// Creates `directory` if needed (Error naming it otherwise) and keeps it locked while the writer
// lives (DirectoryLock, atomic_file.hpp): a second writer of the same folder, in this process or
// another, is refused naming the process that writes it, so two runs never interleave their
// frames or their .pvd. With the lock held it removes the "*.tmp-<pid>" files that runs killed
// mid-write left there (those of running processes stay). `scene_name` is made safe for file
// names (characters other than letters, digits, '-', '_' and '.' become '_'). The vtp writer
// keeps <directory>/<scene>.pvd current after every frame; it starts from the entries of an
// existing .pvd, so a run resumed from a checkpoint extends the series (a frame of a step
// written again replaces the old entry).
std::unique_ptr<FrameWriter> make_writer(Format format, const std::filesystem::path& directory,
                                         std::string_view scene_name,
                                         const WriterOptions& options = {});

}  // namespace viper::output
