// particle_files.hpp — particles read from files other programs (and viper's own writers) make:
// the "from_file" generator of scenes (docs/scene-format.md).
//
//   lammps_data  LAMMPS data file, atom_style sphere: the header's "N atoms", then
//                "Atoms # sphere" rows  id type diameter density x y z [ix iy iz]  and an
//                optional "Velocities" section  id vx vy vz omegax omegay omegaz
//   lammps_dump  LAMMPS text dump, the first snapshot: ITEM: NUMBER OF ATOMS, BOX BOUNDS, ATOMS
//                with named columns: x y z (or xu yu zu, or scaled xs ys zs / xsu ysu zsu in an
//                orthogonal box), radius or diameter, vx vy vz, omegax omegay omegaz; others
//                (id, type, mass, …) are skipped
//   xyz          extended XYZ, the first frame: the count, a comment line whose Properties key
//                (default species:S:1:pos:R:3) names the columns: pos (R:3), radius (R:1), velo
//                or vel (R:3), angular_velocity or omega (R:3); others are skipped
//   csv          a header row, then one row per particle: x, y, z, radius (or diameter), vx vy vz
//                (or velocity_x …), wx wy wz (or omegax …, angular_velocity_x …); others skipped
//
// Written for files from anywhere: a declared count is checked against the file's size before
// anything is allocated for it, every number must be finite, and every error is a viper::Error
// "<source>:<line>: <column or field>: <reason>".
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string_view>
#include <vector>

namespace viper::scene {

enum class ParticleFileFormat : std::uint8_t { LammpsData, LammpsDump, ExtendedXyz, Csv };

std::string_view to_string(ParticleFileFormat format);  // "lammps_data", "lammps_dump", …
// The names above (any case) and "data", "dump", "extxyz"; Error listing the valid ones.
ParticleFileFormat particle_file_format_from_string(std::string_view name);
// By extension: .data .lmp → lammps_data; .dump .lammpstrj → lammps_dump; .xyz .extxyz → xyz;
// .csv → csv. Error naming the file otherwise.
ParticleFileFormat particle_file_format_of(const std::filesystem::path& path);

// The particles of a file, in file order. The optional columns are empty when the file has
// none (radii then come from elsewhere, velocities are zero).
struct ParticleFile {
    std::vector<std::array<double, 3>> positions;
    std::vector<double> radii;
    std::vector<std::array<double, 3>> velocities;
    std::vector<std::array<double, 3>> angular_velocities;
};

// The pure parser (no file access; what a fuzz target drives): `source_name` names the text in
// error messages.
ParticleFile parse_particle_file(std::string_view text, std::string_view source_name,
                                 ParticleFileFormat format);
// Reads `path` (Error naming it when it cannot be read) and parses it in `format`, or in the
// format its extension names.
ParticleFile read_particle_file(const std::filesystem::path& path,
                                std::optional<ParticleFileFormat> format = {});

}  // namespace viper::scene
