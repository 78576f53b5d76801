// language_cases.hpp — the phrase table of the command language tests: phrases a user types or
// says and the commands they mean (issue 15 §1), for each vocabulary of language_vocabularies.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "language_vocabularies.hpp"
#include "libcompute/steering/command.hpp"

namespace viper::steering::cases {

inline constexpr std::uint64_t kSeed = 7;  // ParseOptions::seed of every case

struct Case {
    std::string phrase;
    Command expected;
    // Uses a typed-only word ("dt", "sph", "deselect", a key that has spoken names such as
    // "domain max" for "domain maximum", a comma in a data set's name): not in the JSGF.
    bool typed = false;
};

inline Modify modify(Target target, std::string name, Op op, std::vector<double> m) {
    return Modify{target, std::move(name), op, std::move(m)};
}
inline Modify parameter(std::string name, Op op, std::vector<double> m) {
    return modify(Target::Parameter, std::move(name), op, std::move(m));
}
inline Modify attribute(std::string name, Op op, std::vector<double> m) {
    return modify(Target::Attribute, std::move(name), op, std::move(m));
}
inline Modify material(std::string name, Op op, std::vector<double> m) {
    return modify(Target::MaterialAttribute, std::move(name), op, std::move(m));
}
inline Select select(std::string type, std::optional<std::uint64_t> count = std::nullopt,
                     std::optional<Filter> filter = std::nullopt, bool random = false) {
    return Select{std::move(type), count, random, random ? kSeed : 0, std::move(filter)};
}
inline Filter with(std::string name, Comparison c, double value, int component = -1,
                   Target target = Target::Attribute) {
    return Filter{target, std::move(name), component, c, value};
}
inline AddObjects add(std::string type, std::uint64_t count, std::uint32_t tries = 32) {
    return AddObjects{std::move(type), count, kSeed, tries};
}
inline Pointer pointer(PointerMode mode) {
    return Pointer{mode, Target::Parameter, ""};
}
inline Pointer fine_tune(Target target, std::string name) {
    return Pointer{PointerMode::FineTune, target, std::move(name)};
}

constexpr auto kSmaller = Comparison::Smaller;
constexpr auto kLarger = Comparison::Larger;
constexpr auto kEqual = Comparison::Equal;

// Against vocabularies::dem_words(): data sets "pour" (active) and "drop", spheres (selectable,
// addable) and walls (type plane), the DEM parameters and material attributes.
inline const std::vector<Case>& dem_cases() {
    static const std::vector<Case> c = {
        // ---- lifecycle (§5.3) ----
        {"start", Start{}},
        {"run", Start{}},
        {"go", Start{}},
        {"resume the simulation", Start{}},
        {"continue", Start{}},
        {"please start", Start{}},
        {"start please", Start{}},
        {"Start.", Start{}},
        {"START the simulation", Start{}},
        {"pause", Pause{}},
        {"halt", Pause{}},
        {"pause the simulation", Pause{}},
        {"stop the simulation", Pause{}},
        {"step", Step{1}},
        {"step once", Step{1}},
        {"step 10", Step{10}},
        {"step ten times", Step{10}},
        {"step twenty five steps", Step{25}},
        {"do five steps", Step{5}},
        {"run one hundred steps", Step{100}},
        {"step two thousand and twelve times", Step{2012}},
        {"reset", Reset{}},
        {"restart the simulation", Reset{}},
        {"exit", Exit{}},
        {"quit", Exit{}},
        {"switch to data set drop", SwitchDataSet{"drop"}},
        {"switch to drop", SwitchDataSet{"drop"}},
        {"switch to the data set pour", SwitchDataSet{"pour"}},
        {"switch to dataset drop", SwitchDataSet{"drop"}},
        {"switch_to data_set drop", SwitchDataSet{"drop"}, true},
        {"switch to next data set", SwitchDataSet{}},
        {"next data set", SwitchDataSet{}},
        {"switch to data set next", SwitchDataSet{}},
        {"switch to the next dataset", SwitchDataSet{}},
        // ---- selection (§6.1) ----
        {"select none", SelectNone{}},
        {"select nothing", SelectNone{}},
        {"deselect all", SelectNone{}, true},
        {"deselect", SelectNone{}, true},
        {"clear the selection", SelectNone{}},
        {"select all", select("")},
        {"select everything", select("")},
        {"select all spheres", select("sphere")},
        {"select all the spheres", select("sphere")},
        {"select every sphere", select("sphere")},
        {"select the spheres", select("sphere")},
        {"select spheres", select("sphere")},
        {"select all balls", select("sphere")},
        {"select all objects", select("")},
        {"select objects", select("")},
        {"select sixteen of the spheres", select("sphere", 16)},
        {"select 16 spheres", select("sphere", 16)},
        {"select the first ten spheres", select("sphere", 10)},
        {"select 16 SPHERES", select("sphere", 16)},
        {"select one sphere", select("sphere", 1)},
        {"select zero spheres", select("sphere", 0)},
        {"select 16 random spheres", select("sphere", 16, {}, true)},
        {"select sixteen random objects", select("", 16, {}, true)},
        {"select 5 random of the spheres", select("sphere", 5, {}, true)},
        {"select sixteen of the spheres with radius larger than one",
         select("sphere", 16, with("radius", kLarger, 1))},
        {"select 16 spheres with radius larger than 1",
         select("sphere", 16, with("radius", kLarger, 1))},
        {"select all spheres with radius smaller than 0.5",
         select("sphere", {}, with("radius", kSmaller, 0.5))},
        {"select spheres whose radius is less than zero point two five",
         select("sphere", {}, with("radius", kSmaller, 0.25))},
        {"select all spheres with velocity dot y smaller than minus one",
         select("sphere", {}, with("velocity", kSmaller, -1, 1))},
        {"select all spheres with velocity.y smaller than -1",
         select("sphere", {}, with("velocity", kSmaller, -1, 1))},
        {"select spheres with velocity greater than 2",
         select("sphere", {}, with("velocity", kLarger, 2))},
        {"select 10 spheres where position dot z is bigger than 0",
         select("sphere", 10, with("position", kLarger, 0, 2))},
        {"select all spheres with material equal to 0",
         select("sphere", {}, with("material", kEqual, 0))},
        {"select all spheres with material density equal to 1000",
         select("sphere", {}, with("density", kEqual, 1000, -1, Target::MaterialAttribute))},
        {"select spheres with density higher than 500",
         select("sphere", {}, with("density", kLarger, 500, -1, Target::MaterialAttribute))},
        {"select all objects with radius larger than 1",
         select("", {}, with("radius", kLarger, 1))},
        {"select 3 random spheres with mass lower than 2",
         select("sphere", 3, with("mass", kSmaller, 2), true)},
        {"select all spheres with orientation dot w equal to 1",
         select("sphere", {}, with("orientation", kEqual, 1, 3))},
        {"select all spheres with friction equal to zero",
         select("sphere", {}, with("friction", kEqual, 0, -1, Target::MaterialAttribute))},
        {"select the spheres with spin larger than 10",
         select("sphere", {}, with("angular_velocity", kLarger, 10))},
        // ---- modification (§6.5) ----
        {"double the time step", parameter("dt", Op::Mul, {2})},
        {"please double the time step", parameter("dt", Op::Mul, {2})},
        {"double dt", parameter("dt", Op::Mul, {2}), true},
        {"double delta t", parameter("dt", Op::Mul, {2})},
        {"double the time_step", parameter("dt", Op::Mul, {2}), true},
        {"halve the time step", parameter("dt", Op::Div, {2})},
        {"halve the radius", attribute("radius", Op::Div, {2})},
        {"double the material density", material("density", Op::Mul, {2})},
        {"double density", material("density", Op::Mul, {2})},
        {"double gravity", parameter("gravity", Op::Mul, {2})},
        {"double gravity dot y", parameter("gravity.y", Op::Mul, {2})},
        {"set the time step to 0.001", parameter("dt", Op::Assign, {0.001})},
        {"set dt to 1e-4", parameter("dt", Op::Assign, {1e-4}), true},
        {"set dt 0.002", parameter("dt", Op::Assign, {0.002}), true},
        {"set the time step equal to zero point zero zero one",
         parameter("dt", Op::Assign, {0.001})},
        {"set the radius to 0.1", attribute("radius", Op::Assign, {0.1})},
        {"set gravity dot y to -5", parameter("gravity.y", Op::Assign, {-5})},
        {"set gravity.y to minus nine point eight one",
         parameter("gravity.y", Op::Assign, {-9.81})},
        {"set gravity to 0, 0, 0", parameter("gravity", Op::Assign, {0, 0, 0})},
        {"set gravity to (0, -9.81, 0)", parameter("gravity", Op::Assign, {0, -9.81, 0})},
        {"set gravity to zero comma minus nine point eight one comma zero",
         parameter("gravity", Op::Assign, {0, -9.81, 0})},
        {"set velocity to 1, 2, 3", attribute("velocity", Op::Assign, {1, 2, 3})},
        {"set the velocity to 0", attribute("velocity", Op::Assign, {0})},
        {"set material to 1", attribute("material", Op::Assign, {1})},
        {"set the material friction to 0.3", material("friction", Op::Assign, {0.3})},
        {"set friction to 0.5", material("friction", Op::Assign, {0.5})},
        {"set the time step to 50 percent", parameter("dt", Op::Mul, {50.0 / 100})},
        {"set dt to 50%", parameter("dt", Op::Mul, {50.0 / 100}), true},
        {"set orientation to 0, 0, 0, 1", attribute("orientation", Op::Assign, {0, 0, 0, 1})},
        {"set external force to 1, 0, 0", parameter("external_force", Op::Assign, {1, 0, 0})},
        {"set external_force.x to 3", parameter("external_force.x", Op::Assign, {3}), true},
        {"set domain max dot y to 10", parameter("domain_max.y", Op::Assign, {10}), true},
        {"set the domain maximum to 5, 5, 5", parameter("domain_max", Op::Assign, {5, 5, 5})},
        {"set the spin to 0, 0, 1", attribute("angular_velocity", Op::Assign, {0, 0, 1})},
        {"increase the time step by 10 percent", parameter("dt", Op::Mul, {1 + 10.0 / 100})},
        {"increase dt by 10 percent", parameter("dt", Op::Mul, {1 + 10.0 / 100}), true},
        {"increase the time step by 0.001", parameter("dt", Op::Add, {0.001})},
        {"raise the radius by 0.1", attribute("radius", Op::Add, {0.1})},
        {"decrease the time step by 20 percent", parameter("dt", Op::Mul, {1 - 20.0 / 100})},
        {"decrease gravity dot y by 1", parameter("gravity.y", Op::Sub, {1})},
        {"lower the friction by 0.1", material("friction", Op::Sub, {0.1})},
        {"reduce the stiffness by fifty percent", material("stiffness", Op::Mul, {1 - 50.0 / 100})},
        {"increase the time step to 0.002", parameter("dt", Op::Assign, {0.002})},
        {"decrease the radius to 0.25", attribute("radius", Op::Assign, {0.25})},
        {"multiply the time step by 3", parameter("dt", Op::Mul, {3})},
        {"multiply velocity dot y by 2", attribute("velocity.y", Op::Mul, {2})},
        {"multiply the velocity by minus one", attribute("velocity", Op::Mul, {-1})},
        {"multiply the radius by 150 percent", attribute("radius", Op::Mul, {150.0 / 100})},
        {"divide the time step by 4", parameter("dt", Op::Div, {4})},
        {"divide the material density by 2", material("density", Op::Div, {2})},
        {"divide gravity by 10", parameter("gravity", Op::Div, {10})},
        {"add 2 to velocity dot y", attribute("velocity.y", Op::Add, {2})},
        {"add 0.5 to the radius", attribute("radius", Op::Add, {0.5})},
        {"add 10 percent to the stiffness", material("stiffness", Op::Mul, {1 + 10.0 / 100})},
        {"add one to the material", attribute("material", Op::Add, {1})},
        {"subtract one from gravity dot y", parameter("gravity.y", Op::Sub, {1})},
        {"subtract 5 percent from the time step", parameter("dt", Op::Mul, {1 - 5.0 / 100})},
        {"subtract 0.1 from the mass", attribute("mass", Op::Sub, {0.1})},
        {"set the maximum overlap to 0", attribute("max_overlap", Op::Assign, {0})},
        // ---- objects (§6.6) ----
        {"add ten spheres", add("sphere", 10)},
        {"add a sphere", add("sphere", 1)},
        {"add one ball", add("sphere", 1)},
        {"add 5 more spheres", add("sphere", 5)},
        {"add 3 new objects", add("", 3)},
        {"add an object", add("", 1)},
        {"add 100 spheres with at most 10 tries", add("sphere", 100, 10)},
        {"remove selected", RemoveSelected{}},
        {"remove the selected objects", RemoveSelected{}},
        {"delete the selection", RemoveSelected{}},
        {"delete selected", RemoveSelected{}},
        // ---- colouring (§6.2) ----
        {"visualize velocity", Visualize{Target::Attribute, "velocity", {}, {}}},
        {"visualize the radius from 0 to 1", Visualize{Target::Attribute, "radius", 0.0, 1.0}},
        {"visualize velocity dot y from minus one to one",
         Visualize{Target::Attribute, "velocity.y", -1.0, 1.0}},
        {"color by material", Visualize{Target::Attribute, "material", {}, {}}},
        {"colour by density", Visualize{Target::MaterialAttribute, "density", {}, {}}},
        {"visualize material density", Visualize{Target::MaterialAttribute, "density", {}, {}}},
        {"visualize radius to 2", Visualize{Target::Attribute, "radius", {}, 2.0}},
        {"visualize force from 0", Visualize{Target::Attribute, "force", 0.0, {}}},
        {"visualize the selected", Visualize{Target::Attribute, "selected", {}, {}}},
        {"visualise the velocity", Visualize{Target::Attribute, "velocity", {}, {}}, true},
        {"visualize nothing", Visualize{}},
        {"visualize none", Visualize{}},
        {"color by nothing", Visualize{}},
        // ---- gravity (§6.4) ----
        {"enable gravity", Gravity{GravityChange::Enable}},
        {"disable the gravity", Gravity{GravityChange::Disable}},
        {"freeze gravity", Gravity{GravityChange::Freeze}},
        {"unfreeze gravity", Gravity{GravityChange::Unfreeze}, true},
        {"thaw gravity", Gravity{GravityChange::Unfreeze}},
        {"release the gravity", Gravity{GravityChange::Unfreeze}},
        {"turn gravity off", Gravity{GravityChange::Disable}},
        {"turn on gravity", Gravity{GravityChange::Enable}},
        {"turn the gravity on", Gravity{GravityChange::Enable}},
        {"gravity follows camera on", GravityFollowsCamera{true}},
        {"gravity follows camera", GravityFollowsCamera{true}},
        {"gravity follows the camera off", GravityFollowsCamera{false}},
        {"the gravity follows the camera", GravityFollowsCamera{true}},
        {"gravity follow camera off", GravityFollowsCamera{false}},
        // ---- print, materials ----
        {"print dt", Print{Target::Parameter, "dt"}, true},
        {"print the time step", Print{Target::Parameter, "dt"}},
        {"what is the time step", Print{Target::Parameter, "dt"}},
        {"print gravity dot y", Print{Target::Parameter, "gravity.y"}},
        {"print the radius", Print{Target::Attribute, "radius"}},
        {"print material density", Print{Target::MaterialAttribute, "density"}},
        {"what is the velocity dot x", Print{Target::Attribute, "velocity.x"}},
        {"summarize materials", SummarizeMaterials{}},
        {"summarize the materials", SummarizeMaterials{}},
        {"summarise materials", SummarizeMaterials{}, true},
        // ---- the pointer (§6.3-§6.5) ----
        {"push", pointer(PointerMode::Push)},
        {"move boundary", pointer(PointerMode::MoveBoundary)},
        {"move the boundary", pointer(PointerMode::MoveBoundary)},
        {"fine tune gravity", fine_tune(Target::Parameter, "gravity")},
        {"fine tune the time step", fine_tune(Target::Parameter, "dt")},
        {"fine tune the radius", fine_tune(Target::Attribute, "radius")},
        {"fine tune material friction", fine_tune(Target::MaterialAttribute, "friction")},
        {"fine tune gravity dot x", fine_tune(Target::Parameter, "gravity.x")},
        {"stop", pointer(PointerMode::None)},
        {"camera two hands", pointer(PointerMode::CameraTwoHands)},
        {"camera one hand", pointer(PointerMode::CameraOneHand)},
        {"camera mode shoulders", pointer(PointerMode::CameraShoulders)},
        {"use two hands for the camera", pointer(PointerMode::CameraTwoHands)},
        {"use one hand for camera", pointer(PointerMode::CameraOneHand)},
        {"use the shoulders for the camera", pointer(PointerMode::CameraShoulders)},
        // ---- help ----
        {"help", Help{}},
        {"help me", Help{}},
        {"what can i say", Help{}},
        {"Help!", Help{}},
    };
    return c;
}

// Against vocabularies::sph_words(): one fluid group, the SPH parameters.
inline const std::vector<Case>& sph_cases() {
    static const std::vector<Case> c = {
        {"select all sph particles", select("sph_particle"), true},
        {"select 100 s p h particles", select("sph_particle", 100)},
        {"select all fluid particles with density larger than 1000",
         select("sph_particle", {}, with("density", kLarger, 1000))},
        {"select 10 random particles with pressure smaller than 0",
         select("sph_particle", 10, with("pressure", kSmaller, 0), true)},
        {"double the viscosity", parameter("viscosity", Op::Mul, {2})},
        {"set the rest density to 1000", parameter("rest_density", Op::Assign, {1000})},
        {"increase the smoothing length by 5 percent",
         parameter("smoothing_length", Op::Mul, {1 + 5.0 / 100})},
        {"halve the particle mass", parameter("particle_mass", Op::Div, {2})},
        {"set equation of state to 1", parameter("equation_of_state", Op::Assign, {1})},
        {"set clamp negative pressure to 0", parameter("clamp_negative_pressure", Op::Assign, {0})},
        {"print the density", Print{Target::Attribute, "density"}},
        {"fine tune the gas constant", fine_tune(Target::Parameter, "gas_constant")},
        {"add 10 particles", add("sph_particle", 10)},
        {"add 5 sph particles", add("sph_particle", 5), true},
        {"add 2 objects", add("", 2)},
        {"visualize pressure", Visualize{Target::Attribute, "pressure", {}, {}}},
        {"set the gravity to 0, -1, 0", parameter("gravity", Op::Assign, {0, -1, 0})},
        {"switch to data set dam break", SwitchDataSet{"dam break"}},
    };
    return c;
}

// Against vocabularies::labsphere_words(): spheres, wedges and sinks, the boundary parameters.
inline const std::vector<Case>& labsphere_cases() {
    static const std::vector<Case> c = {
        {"select all wedges", select("wedge")},
        {"select all sinks with strength larger than 0",
         select("sink", {}, with("strength", kLarger, 0))},
        {"select 2 spheres with captured equal to 0",
         select("sphere", 2, with("captured", kEqual, 0))},
        {"select all objects with radius smaller than 0.2",
         select("", {}, with("radius", kSmaller, 0.2))},
        {"select everything", select("")},
        {"set the double sphere inner radius to 0.3",
         parameter("double_sphere_inner_radius", Op::Assign, {0.3})},
        {"double the double sphere outer radius",
         parameter("double_sphere_outer_radius", Op::Mul, {2})},
        {"set the double sphere center to 0, 0, 0",
         parameter("double_sphere_centre", Op::Assign, {0, 0, 0})},
        {"visualize captured", Visualize{Target::Attribute, "captured", {}, {}}},
        {"print captured count", Print{Target::Attribute, "captured_count"}},
        {"set the corner a dot z to 1", attribute("corner_a.z", Op::Assign, {1})},
        {"add 4 spheres", add("sphere", 4)},
        {"switch to labyrinth", SwitchDataSet{"labyrinth"}},
    };
    return c;
}

// Against vocabularies::hand_words(): names given by hand, with their spoken forms.
inline const std::vector<Case>& hand_cases() {
    static const std::vector<Case> c = {
        {"select all boxes", select("box")},
        {"select boxes with size dot z larger than 1",
         select("box", {}, with("size", kLarger, 1, 2))},
        {"set colour to 3", attribute("colour_index", Op::Assign, {3})},
        {"set the colour index to 2", attribute("colour_index", Op::Assign, {2}), true},
        {"set the number of colours to 16", parameter("colour_bins", Op::Assign, {16})},
        {"set colour bins to 8", parameter("colour_bins", Op::Assign, {8}), true},
        {"double the bounciness", material("restitution", Op::Mul, {2})},
        {"set charge to -3", attribute("charge", Op::Assign, {-3})},
        {"subtract 2 from the charge", attribute("charge", Op::Sub, {2})},
        {"set spin to 1, 2", attribute("spin", Op::Assign, {1, 2})},
        {"set spin dot y to 1", attribute("spin.y", Op::Assign, {1})},
        {"set rotation to 0, 0, 0, 1", parameter("rotation", Op::Assign, {0, 0, 0, 1})},
        {"switch to data set lab wet", SwitchDataSet{"lab, wet"}},
        {"switch to data set lab, wet", SwitchDataSet{"lab, wet"}, true},
        {"switch to lab two", SwitchDataSet{"lab 2"}},
        {"switch to data set lab 2", SwitchDataSet{"lab 2"}},
        {"switch to pour", SwitchDataSet{"Pour"}},
        {"add 3 spheres", add("sphere", 3)},
    };
    return c;
}

struct Table {
    const char* name;
    Vocabulary (*words)();
    const std::vector<Case>& (*cases)();
};
inline const std::vector<Table>& tables() {
    static const std::vector<Table> t = {
        {"DEM", vocabularies::dem_words, dem_cases},
        {"SPH", vocabularies::sph_words, sph_cases},
        {"LabSphere", vocabularies::labsphere_words, labsphere_cases},
        {"hand-made", vocabularies::hand_words, hand_cases}};
    return t;
}

}  // namespace viper::steering::cases
