// dem_step_reference — writes the scene of docs/examples/pyopencl/dem_step.py and what
// DemSimulator makes of it, for the test that runs the script against the installed kernels.
//
//   dem_step_reference <out.json>
//
// The scene: 64 spheres of two materials on a lattice closer than their diameters (contacts from
// the first step: normal and tangential forces, torques), random velocities (seeded), gravity,
// six walls. It runs the fused program (the kernel sequence the script drives; the default thesis
// program gives the same bits) for kSteps steps and writes the initial state, the contact table,
// the step parameters and the final state; floats are written so that they read back exactly.
#include <cstdio>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "libcompute/runtime/error.hpp"
#include "libcompute/runtime/opencl/context.hpp"
#include "libcompute/simulators/dem/dem_data.hpp"
#include "libcompute/simulators/dem/dem_simulator.hpp"

namespace {

using namespace viper;
using namespace viper::dem;
using nlohmann::json;

constexpr unsigned kSteps = 400;
constexpr unsigned kChunk = 50;  // steps between looks at the contacts

DataSets lattice_scene() {
    StepParameters parameters;
    parameters.dt = 1e-4;
    parameters.gravity = {0, -9.81, 0};
    parameters.domain_min = {0, 0, 0};
    parameters.domain_max = {4, 4, 4};
    DataSets sets;
    auto& set = make_dem_data_set(sets.add("pyopencl"), parameters);
    add_material(set, {1000.f, 1e6f, 2e3f, 5e3f, 0.4f});
    add_material(set, {2500.f, 4e6f, 4e3f, 1e4f, 0.6f});
    add_box_walls(set, {0, 0, 0}, {4, 4, 4}, 1);
    std::mt19937_64 random(7);
    auto uniform = [&] { return double(random() >> 11) * 0x1.0p-53; };
    for (unsigned i = 0; i < 64; ++i) {
        Sphere s;
        s.radius = 0.45 + 0.05 * uniform();
        const unsigned x = i % 4, y = i / 4 % 4, z = i / 16;  // lattice cell
        s.position = {0.5 + 0.95 * x, 0.5 + 0.95 * y, 0.5 + 0.95 * z};
        for (int c = 0; c < 3; ++c) {
            s.velocity[c] = 4.0 * (uniform() - 0.5);
            s.angular_velocity[c] = 2.0 * (uniform() - 0.5);
        }
        s.material = i % 2;
        add_sphere(set, s);
    }
    return sets;
}

template <class T>
json components(const T& v, bool with_w) {
    json out = {v.x, v.y, v.z};
    if constexpr (requires { v.w; }) {
        if (with_w)
            out.push_back(v.w);
    }
    return out;
}

json column(const ObjectGroup& group, const char* name) {
    const Attribute& a = group.attribute(name);
    json out = json::array();
    for (std::size_t i = 0; i < a.size(); ++i) {
        switch (a.type()) {
            case ElementType::Float3:
                out.push_back(components(a.at<Float3>(i), false));
                break;
            case ElementType::Quaternion:
                out.push_back(components(a.at<Quaternion>(i), true));
                break;
            case ElementType::Float:
                out.push_back(a.at<float>(i));
                break;
            case ElementType::UInt:
                out.push_back(a.at<std::uint32_t>(i));
                break;
            default:
                throw Error(std::string("attribute '") + name + "' has an unexpected type");
        }
    }
    return out;
}

json spheres_state(const ObjectGroup& spheres) {
    json out;
    for (const char* name : {"position", "position_low", "velocity", "angular_velocity",
                             "orientation", "force", "torque", "radius", "mass", "material"})
        out[name] = column(spheres, name);
    return out;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: dem_step_reference <out.json>\n");
        return 2;
    }
    try {
        ComputeContext context;
        DataSets sets = lattice_scene();
        const DataSet& initial = sets.active();
        json scene;
        scene["format"] = "viper dem_step 1";
        scene["steps"] = kSteps;
        const auto& parameters = initial.parameters();
        scene["params"] = {
            {"dt", parameters.as<float>("dt")},
            {"gravity", components(parameters.as<Float3>("gravity"), false)},
            {"external_force", components(parameters.as<Float3>("external_force"), false)}};
        const auto materials = static_cast<std::uint32_t>(initial.materials().size());
        json pairs = json::array();
        for (std::uint32_t a = 0; a < materials; ++a) {
            for (std::uint32_t b = 0; b < materials; ++b) {
                const auto p = combine(material(initial, a), material(initial, b));
                pairs.push_back({p.stiffness, p.normal_damping, p.tangential_damping, p.friction});
            }
        }
        scene["material_count"] = materials;
        scene["pairs"] = pairs;
        scene["spheres"] = spheres_state(initial.group(kSpheres));
        const auto& walls = initial.group(kWalls);
        scene["walls"] = {{"point", column(walls, "point")},
                          {"normal", column(walls, "normal")},
                          {"material", column(walls, "material")}};

        DemOptions options;
        options.program = "fused";
        DemSimulator simulator(context, std::move(sets), options);
        unsigned most_touching = 0;
        for (unsigned done = 0; done < kSteps; done += kChunk) {
            simulator.run_iterations(kChunk);
            simulator.copy_to_host();
            const auto& overlap =
                simulator.data_sets().active().group(kSpheres).attribute("max_overlap");
            unsigned touching = 0;
            for (std::size_t i = 0; i < overlap.size(); ++i)
                touching += overlap.at<float>(i) > 0.f ? 1u : 0u;
            most_touching = std::max(most_touching, touching);
        }
        scene["expected"] = spheres_state(simulator.data_sets().active().group(kSpheres));
        scene["spheres_in_contact"] = most_touching;
        std::ofstream(argv[1]) << scene.dump() << "\n";
        std::printf("dem_step_reference: %u steps of %zu spheres, up to %u in contact, on %s\n",
                    kSteps, simulator.data_sets().active().group(kSpheres).size(), most_touching,
                    context.device().name.c_str());
        return 0;
    } catch (const Error& error) {
        std::fprintf(stderr, "dem_step_reference: %s\n", error.what());
        return 1;
    }
}
