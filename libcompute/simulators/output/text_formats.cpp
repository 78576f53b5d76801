// text_formats.cpp — LAMMPS dump, extended XYZ and CSV frames (see frame_writer.hpp).
#include <array>

#include "libcompute/runtime/error.hpp"
#include "libcompute/simulators/output/atomic_file.hpp"
#include "libcompute/simulators/output/detail/frame_data.hpp"
#include "libcompute/simulators/output/frame_writer.hpp"

namespace viper::output {

namespace {

using detail::append_number;
using detail::Double3;

// Chemical symbols by atomic number − 1, for the species column of extended XYZ.
constexpr std::array<std::string_view, 118> kElements = {
    "H",  "He", "Li", "Be", "B",  "C",  "N",  "O",  "F",  "Ne", "Na", "Mg", "Al", "Si", "P",
    "S",  "Cl", "Ar", "K",  "Ca", "Sc", "Ti", "V",  "Cr", "Mn", "Fe", "Co", "Ni", "Cu", "Zn",
    "Ga", "Ge", "As", "Se", "Br", "Kr", "Rb", "Sr", "Y",  "Zr", "Nb", "Mo", "Tc", "Ru", "Rh",
    "Pd", "Ag", "Cd", "In", "Sn", "Sb", "Te", "I",  "Xe", "Cs", "Ba", "La", "Ce", "Pr", "Nd",
    "Pm", "Sm", "Eu", "Gd", "Tb", "Dy", "Ho", "Er", "Tm", "Yb", "Lu", "Hf", "Ta", "W",  "Re",
    "Os", "Ir", "Pt", "Au", "Hg", "Tl", "Pb", "Bi", "Po", "At", "Rn", "Fr", "Ra", "Ac", "Th",
    "Pa", "U",  "Np", "Pu", "Am", "Cm", "Bk", "Cf", "Es", "Fm", "Md", "No", "Lr", "Rf", "Db",
    "Sg", "Bh", "Hs", "Mt", "Ds", "Rg", "Cn", "Nh", "Fl", "Mc", "Lv", "Ts", "Og"};

// The DEM attributes the fixed-column formats need (Error naming a missing one).
struct DemColumns {
    const Attribute& velocity;
    const Attribute& angular_velocity;
    const Attribute& radius;
    const Attribute* mass;
    const Attribute* material;

    explicit DemColumns(const ObjectGroup& spheres)
        : velocity(detail::typed_attribute(spheres, "velocity", ElementType::Float3)),
          angular_velocity(
              detail::typed_attribute(spheres, "angular_velocity", ElementType::Float3)),
          radius(detail::typed_attribute(spheres, "radius", ElementType::Float)),
          mass(detail::optional_attribute(spheres, "mass", ElementType::Float)),
          material(detail::optional_attribute(spheres, "material", ElementType::UInt)) {}

    std::uint32_t material_of(std::size_t i) const {
        return material ? detail::component<std::uint32_t>(*material, i, 0) : 0;
    }
    float mass_of(std::size_t i) const {
        return mass ? detail::component<float>(*mass, i, 0) : 0.f;
    }
};

// The species of material `index`: its entry of `species` made a single token (whitespace and
// quotes would split the column), else the chemical symbol of atomic number index + 1.
std::string species_label(const std::vector<std::string>& species, std::size_t index) {
    if (index < species.size() && !species[index].empty()) {
        std::string label = species[index];
        for (char& c : label) {
            const auto u = static_cast<unsigned char>(c);
            if (u <= ' ' || c == '"' || c == '\'' || c == '\\' || u == 127) {
                c = '_';
            }
        }
        return label;
    }
    return index < kElements.size() ? std::string(kElements[index]) : "X";
}

void append_vector(std::string& out, const Attribute& attribute, std::size_t i) {
    for (std::size_t c = 0; c < 3; ++c) {
        out += ' ';
        append_number(out, detail::component<float>(attribute, i, c));
    }
}

void append_centre(std::string& out, const Double3& centre) {
    for (const double v : centre) {
        out += ' ';
        append_number(out, v);
    }
}

}  // namespace

void write_lammps_dump(const std::filesystem::path& path, const DataSet& data_set,
                       const ObjectGroup& spheres, const FrameInfo& frame) {
    const DemColumns columns(spheres);
    const std::vector<Double3> centre = detail::centres(spheres);
    const detail::Box box = detail::frame_box(data_set, spheres, centre);
    std::string out;
    out.reserve(64 + centre.size() * 160);
    out += "ITEM: TIMESTEP\n";
    append_number(out, frame.step);
    out += "\nITEM: NUMBER OF ATOMS\n";
    append_number(out, centre.size());
    out += "\nITEM: BOX BOUNDS ff ff ff\n";
    for (std::size_t c = 0; c < 3; ++c) {
        append_number(out, box.min[c]);
        out += ' ';
        append_number(out, box.max[c]);
        out += '\n';
    }
    out += "ITEM: ATOMS id type x y z vx vy vz radius omegax omegay omegaz diameter mass\n";
    for (std::size_t i = 0; i < centre.size(); ++i) {
        append_number(out, i + 1);
        out += ' ';
        append_number(out, static_cast<std::uint64_t>(columns.material_of(i)) + 1);
        append_centre(out, centre[i]);
        append_vector(out, columns.velocity, i);
        out += ' ';
        const float radius = detail::component<float>(columns.radius, i, 0);
        append_number(out, radius);
        append_vector(out, columns.angular_velocity, i);
        out += ' ';
        append_number(out, 2 * radius);  // exact: doubling a float only changes its exponent
        out += ' ';
        append_number(out, columns.mass_of(i));
        out += '\n';
    }
    write_file_atomically(path, out);
}

void write_extended_xyz(const std::filesystem::path& path, const DataSet& data_set,
                        const ObjectGroup& spheres, const FrameInfo& frame,
                        const std::vector<std::string>& species) {
    const DemColumns columns(spheres);
    const std::vector<Double3> centre = detail::centres(spheres);
    const detail::Box box = detail::frame_box(data_set, spheres, centre);
    std::string out;
    out.reserve(256 + centre.size() * 160);
    append_number(out, centre.size());
    out += "\nLattice=\"";
    for (std::size_t row = 0; row < 3; ++row) {
        for (std::size_t c = 0; c < 3; ++c) {
            if (row + c > 0) {
                out += ' ';
            }
            append_number(out, row == c ? box.max[c] - box.min[c] : 0.0);
        }
    }
    out += "\" Origin=\"";
    for (std::size_t c = 0; c < 3; ++c) {
        if (c > 0) {
            out += ' ';
        }
        append_number(out, box.min[c]);
    }
    out +=
        "\" Properties=species:S:1:pos:R:3:velo:R:3:radius:R:1:angular_velocity:R:3:"
        "mass:R:1:material:I:1 Time=";
    append_number(out, frame.time);
    out += " Step=";
    append_number(out, frame.step);
    out += " pbc=\"F F F\"\n";
    std::vector<std::string> labels;  // per material index
    for (std::size_t m = 0; m < data_set.materials().size(); ++m) {
        labels.push_back(species_label(species, m));
    }
    for (std::size_t i = 0; i < centre.size(); ++i) {
        const std::uint32_t material = columns.material_of(i);
        out += material < labels.size() ? labels[material] : species_label(species, material);
        append_centre(out, centre[i]);
        append_vector(out, columns.velocity, i);
        out += ' ';
        append_number(out, detail::component<float>(columns.radius, i, 0));
        append_vector(out, columns.angular_velocity, i);
        out += ' ';
        append_number(out, columns.mass_of(i));
        out += ' ';
        append_number(out, material);
        out += '\n';
    }
    write_file_atomically(path, out);
}

void write_csv(const std::filesystem::path& path, const ObjectGroup& spheres) {
    const std::vector<Double3> centre = detail::centres(spheres);
    const auto attributes = detail::data_attributes(spheres);
    std::string out = "id,x,y,z";
    for (const Attribute* attribute : attributes) {
        const std::size_t components = component_count(attribute->type());
        for (std::size_t c = 0; c < components; ++c) {
            out += ',' + attribute->name();
            if (components > 1) {
                out += '_';
                out += component_letter(c);
            }
        }
    }
    out += '\n';
    for (std::size_t i = 0; i < centre.size(); ++i) {
        append_number(out, i);
        for (const double v : centre[i]) {
            out += ',';
            append_number(out, v);
        }
        for (const Attribute* attribute : attributes) {
            for (std::size_t c = 0; c < component_count(attribute->type()); ++c) {
                out += ',';
                detail::append_component(out, *attribute, i, c);
            }
        }
        out += '\n';
    }
    write_file_atomically(path, out);
}

}  // namespace viper::output
