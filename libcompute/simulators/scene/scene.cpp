// scene.cpp — see scene.hpp and docs/scene-format.md.
//
// One pass over the JSON in file order: the version, the simulator, then for DEM each data set
// (its name and base here, its sections in dem/dem_scene.cpp), "active", and the run section.
// SPH scenes read their "sph" section in sph/sph_scene.cpp.
#include "libcompute/simulators/scene/scene.hpp"

#include <algorithm>
#include <fstream>
#include <span>
#include <sstream>
#include <utility>

#include "libcompute/runtime/error.hpp"
#include "libcompute/simulators/dem/dem_scene.hpp"
#include "libcompute/simulators/dem/dem_simulator.hpp"
#include "libcompute/simulators/output/frame_writer.hpp"
#include "libcompute/simulators/scene/json_reader.hpp"
#include "libcompute/simulators/sph/sph_scene.hpp"
#include "libcompute/simulators/sph/sph_simulator.hpp"

namespace viper::scene {

namespace {

// The simulators of "simulator" and the programs "run.program" may name for each (the
// simulators' program_named()).
constexpr std::string_view kSimulators[] = {"dem", "sph"};

bool is_one_of(std::string_view name, std::span<const std::string_view> names) {
    return std::find(names.begin(), names.end(), name) != names.end();
}

class Builder {
  public:
    Builder(const std::string& source, Scene& scene, const LoadOptions& options)
        : source_(source), scene_(scene), options_(options) {}

    void build(const JsonNode& root);

  private:
    DataSet build_data_set(const JsonNode& node, dem::SceneDataSet& state);
    void read_run(const JsonNode& node);
    void read_broadphase(const JsonNode& node, BroadphaseChoice& choice);
    std::map<std::string, std::string, std::less<>> read_species(const JsonNode& node) const;

    const std::string& source_;
    Scene& scene_;
    const LoadOptions& options_;
    std::vector<dem::SceneDataSet> states_;
};

// ---- data sets and the scene ----

DataSet Builder::build_data_set(const JsonNode& node, dem::SceneDataSet& state) {
    node.check_keys(
        {"name", "base", "parameters", "domain", "planes", "materials", "groups", "labsphere"},
        "a data set");
    const JsonNode name_node = node.at("name");
    state.name = name_node.string();
    state.path = node.path();
    if (state.name.empty()) {
        name_node.fail("must not be empty");
    }
    for (const dem::SceneDataSet& other : states_) {
        if (other.name == state.name) {
            name_node.fail("duplicate data set name '" + state.name + "' (also " + other.path +
                           ")");
        }
    }

    std::optional<DataSet> built;
    if (const auto base = node.find("base")) {
        const std::string base_name = base->string();
        const auto found =
            std::find_if(states_.begin(), states_.end(),
                         [&](const dem::SceneDataSet& s) { return s.name == base_name; });
        if (found == states_.end()) {
            std::vector<std::string> earlier;
            for (const dem::SceneDataSet& s : states_) {
                earlier.push_back(s.name);
            }
            base->fail("unknown data set '" + base_name +
                       "' (a base must be defined earlier in the file; earlier data sets: " +
                       join(earlier) + ")");
        }
        if (const auto domain = node.find("domain")) {
            domain->fail(
                "a data set with a base inherits the base's domain and walls; add "
                "planes instead");
        }
        built.emplace(scene_.data_sets.get(base_name).deep_copy(state.name));
        state.materials = found->materials;
        state.domain = found->domain;
        state.balls = found->balls;
        state.ball_sources = found->ball_sources;
        if (const auto parameters = node.find("parameters")) {
            dem::override_parameters(*parameters, *built);
        }
    } else {
        built.emplace(dem::read_new_data_set(node, state));
    }
    dem::read_data_set_sections(node, *built, state, scene_, options_);
    return std::move(*built);
}

void Builder::read_broadphase(const JsonNode& node, BroadphaseChoice& choice) {
    node.check_keys({"method", "rebuild", "offset", "max_speed"}, "run.broadphase");
    if (const auto method = node.find("method")) {
        choice.method = method->string();
        const auto names = broadphase_names();
        if (std::find(names.begin(), names.end(), *choice.method) == names.end()) {
            method->fail("unknown method '" + *choice.method +
                         "' (known: " + broadphase_name_list() + ")");
        }
    }
    if (const auto rule = node.find("rebuild")) {
        choice.rebuild.rule = at_node(*rule, [&] { return parse_rebuild_rule(rule->string()); });
    }
    if (const auto offset = node.find("offset")) {
        choice.rebuild.offset_fraction = offset->float_value();
        if (!(*choice.rebuild.offset_fraction >= 0)) {
            offset->fail("must be >= 0 (a fraction of the largest radius)");
        }
    }
    if (const auto speed = node.find("max_speed")) {
        choice.rebuild.max_speed = speed->float_value();
        if (!(*choice.rebuild.max_speed > 0)) {
            speed->fail("must be > 0 (m/s)");
        }
    }
    if (choice.rebuild.rule == RebuildRule::fixed_skip && !choice.rebuild.max_speed) {
        node.fail("rebuild 'fixed_skip' needs 'max_speed' (the thesis's v_max, m/s)");
    }
}

// "run.output.species": {"glass": "Si", …}; every key a material of some data set, every label
// one token (it is a column of the extended XYZ rows).
std::map<std::string, std::string, std::less<>> Builder::read_species(const JsonNode& node) const {
    if (!node.is_object()) {
        node.fail("expected an object {\"material name\": \"species\", …}, got " + node.describe());
    }
    std::vector<std::string> known;
    for (const auto& [data_set, names] : scene_.material_names) {
        for (const std::string& name : names) {
            if (std::find(known.begin(), known.end(), name) == known.end()) {
                known.push_back(name);
            }
        }
    }
    std::map<std::string, std::string, std::less<>> species;
    for (const auto& [material, value] : node.json().items()) {
        const JsonNode label_node = node.at(material);
        if (std::find(known.begin(), known.end(), material) == known.end()) {
            label_node.fail("unknown material '" + material + "' (known materials: " + join(known) +
                            ")");
        }
        const std::string label = label_node.string();
        const bool token = !label.empty() && std::none_of(label.begin(), label.end(), [](char c) {
            const auto u = static_cast<unsigned char>(c);
            return u <= ' ' || u == 127 || c == '"' || c == '\'' || c == '\\';
        });
        if (!token) {
            label_node.fail("a species must be one word without quotes (such as \"Si\"), got " +
                            label_node.describe());
        }
        species.emplace(material, label);
    }
    return species;
}

void Builder::read_run(const JsonNode& node) {
    node.check_keys({"steps", "output", "checkpoint", "broadphase", "program"}, "run");
    RunSettings& run = scene_.run;
    if (const auto steps = node.find("steps")) {
        run.steps = steps->count();
    }
    if (const auto broadphase = node.find("broadphase")) {
        read_broadphase(*broadphase, run.broadphase);
    }
    if (const auto program = node.find("program")) {
        run.program = program->string();
        // The simulators' own tables of programs (their programs()).
        const bool sph = scene_.simulator == "sph";
        const auto& programs =
            sph ? sph::SphSimulator::named_programs() : dem::DemSimulator::named_programs();
        if (!find_program(programs, *run.program)) {
            program->fail(std::string(sph ? "unknown SPH program '" : "unknown program '") +
                          *run.program + "' (" + program_names(programs) + ")");
        }
    }
    if (const auto output = node.find("output")) {
        output->check_keys({"format", "every", "directory", "binary", "species"}, "run.output");
        OutputSettings settings;
        if (const auto format = output->find("format")) {
            settings.format = format->string();
            at_node(*format, [&] { return output::format_from_string(settings.format); });
        }
        settings.every = output->count("every", settings.every);
        settings.directory = output->string("directory", settings.directory);
        if (const auto binary = output->find("binary")) {
            settings.binary = binary->boolean();
        }
        if (const auto species = output->find("species")) {
            settings.species = read_species(*species);
        }
        run.output = settings;
    }
    if (const auto checkpoint = node.find("checkpoint")) {
        checkpoint->check_keys({"every", "path"}, "run.checkpoint");
        CheckpointSettings settings;
        settings.every = checkpoint->count("every", 0);
        const JsonNode path = checkpoint->at("path");
        settings.path = path.string();
        if (settings.path.empty()) {
            path.fail("must not be empty");
        }
        run.checkpoint = settings;
    }
}

void Builder::build(const JsonNode& root) {
    if (!root.is_object()) {
        root.fail("a scene is a JSON object {\"version\": 1, \"datasets\": [...]}, got " +
                  root.describe());
    }
    root.check_keys(
        {"version", "simulator", "name", "description", "active", "datasets", "sph", "run"},
        "a scene");
    const JsonNode version = root.at("version");
    const std::uint64_t v = version.count();
    if (v > static_cast<std::uint64_t>(kSceneFormatVersion)) {
        version.fail("version " + std::to_string(v) + " is newer than this viper supports (" +
                     std::to_string(kSceneFormatVersion) + ")");
    }
    if (v != static_cast<std::uint64_t>(kSceneFormatVersion)) {
        version.fail("must be " + std::to_string(kSceneFormatVersion) + " (got " +
                     version.describe() + ")");
    }
    scene_.name = root.string("name", std::filesystem::path(source_).stem().string());
    if (scene_.name.empty()) {
        scene_.name = "scene";
    }
    scene_.description = root.string("description", "");
    if (const auto simulator = root.find("simulator")) {
        scene_.simulator = simulator->string();
        if (!is_one_of(scene_.simulator, kSimulators)) {
            simulator->fail("unknown simulator '" + scene_.simulator + "' (" + join(kSimulators) +
                            ")");
        }
    }
    if (scene_.simulator == "sph") {  // one fluid data set from a generator (docs/sph.md)
        if (root.has("datasets") || root.has("active")) {
            root.fail("an SPH scene has an 'sph' section instead of 'datasets' and 'active'");
        }
        const JsonNode sph = root.at("sph");
        scene_.data_sets.add(at_node(sph, [&] { return sph::read_sph_section(sph, options_); }));
        if (const auto run = root.find("run")) {
            at_node(*run, [&] { read_run(*run); });
        }
        scene_.data_sets.active().capture_initial();
        return;
    }
    if (root.has("sph")) {
        root.fail("an 'sph' section needs \"simulator\": \"sph\"");
    }
    const JsonNode datasets = root.at("datasets");
    if (datasets.size() == 0) {
        datasets.fail("needs at least one data set");
    }
    for (const JsonNode& entry : datasets.elements()) {
        dem::SceneDataSet state;
        DataSet data_set = at_node(entry, [&] { return build_data_set(entry, state); });
        scene_.material_names[state.name] = state.materials;
        scene_.data_sets.add(std::move(data_set));
        states_.push_back(std::move(state));
    }
    if (const auto active = root.find("active")) {
        const std::string name = active->string();
        if (!scene_.data_sets.has(name)) {
            active->fail("unknown data set '" + name +
                         "' (data sets: " + join(scene_.data_sets.names()) + ")");
        }
        scene_.data_sets.switch_to(name);
    }
    if (const auto run = root.find("run")) {
        at_node(*run, [&] { read_run(*run); });
    }
    for (DataSet& data_set : scene_.data_sets.all()) {
        data_set.capture_initial();
    }
}

}  // namespace

std::uint32_t Scene::material_index(std::string_view data_set, std::string_view material) const {
    const auto set = material_names.find(data_set);
    if (set == material_names.end()) {
        throw Error("scene '" + name + "': no data set '" + std::string(data_set) +
                    "' (data sets: " + join(data_sets.names()) + ")");
    }
    const auto found = std::find(set->second.begin(), set->second.end(), material);
    if (found == set->second.end()) {
        throw Error("scene '" + name + "': data set '" + std::string(data_set) +
                    "' has no material '" + std::string(material) +
                    "' (known materials: " + join(set->second) + ")");
    }
    return static_cast<std::uint32_t>(found - set->second.begin());
}

std::map<std::string, std::vector<std::string>, std::less<>> frame_species(const Scene& scene) {
    const std::map<std::string, std::string, std::less<>> none;
    const auto& chosen = scene.run.output ? scene.run.output->species : none;
    std::map<std::string, std::vector<std::string>, std::less<>> species;
    for (const auto& [data_set, names] : scene.material_names) {
        std::vector<std::string>& labels = species[data_set];
        for (const std::string& name : names) {
            const auto found = chosen.find(name);
            labels.push_back(found != chosen.end() ? found->second : name);
        }
    }
    return species;
}

std::string summary(const Scene& scene) {
    std::string out = "scene '" + scene.name + "' (" + scene.source + ")";
    if (!scene.description.empty()) {
        out += ": " + scene.description;
    }
    out += "\n";
    const std::size_t active = scene.data_sets.size() > 0 ? scene.data_sets.active_index() : 0;
    std::size_t index = 0;
    for (const DataSet& set : scene.data_sets.all()) {
        out += "  data set '" + set.name() + "'" + (index++ == active ? " (active)" : "") +
               ": dt = " + text(set.parameters().as<float>("dt")) + " s";
        for (const ObjectGroup& group : set.groups()) {
            out += ", " + std::to_string(group.size()) + " " + group.name();
        }
        const auto names = scene.material_names.find(set.name());
        out += "; materials: " +
               (names == scene.material_names.end() ? std::string("none") : join(names->second)) +
               "\n";
    }
    for (const GeneratorReport& r : scene.reports) {
        out += "  " + r.path + " (" + r.data_set + "/" + r.group + "): " + r.type + " placed " +
               std::to_string(r.placed) + " of " + std::to_string(r.requested);
        if (r.type == "random_fill") {
            out += " in " + std::to_string(r.tries) + " tries";
        }
        if (r.placed_with_overlap > 0) {
            out += ", " + std::to_string(r.placed_with_overlap) + " overlapping (largest " +
                   text(r.max_overlap) + ")";
        }
        out += "\n";
    }
    for (const std::string& warning : scene.warnings) {
        out += "  warning: " + warning + "\n";
    }
    return out;
}

Scene parse_scene(std::string_view json, std::string_view source_name, const LoadOptions& options) {
    const std::string source(source_name);
    try {
        const Json document = parse_json(json, source);
        Scene scene;
        scene.source = source;
        const JsonNode root(document, "", source);
        at_node(root, [&] { Builder(source, scene, options).build(root); });
        return scene;
    } catch (const Error&) {
        throw;
    } catch (const std::bad_alloc&) {
        throw InputError(source + ": out of memory while reading the scene");
    }
}

Scene load_scene(const std::filesystem::path& path, const LoadOptions& options) {
    const std::string name = path.string();
    std::string content;
    try {
        std::error_code error;
        if (!std::filesystem::exists(path, error)) {
            throw InputError("cannot read scene file '" + name +
                             "': " + (error ? error.message() : std::string("no such file")));
        }
        if (std::filesystem::is_directory(path, error)) {
            throw InputError("cannot read scene file '" + name + "': it is a directory");
        }
        std::ifstream file(path, std::ios::binary);
        if (!file) {
            throw InputError("cannot read scene file '" + name +
                             "': permission denied or not a regular file");
        }
        std::ostringstream stream;
        stream << file.rdbuf();
        if (file.bad()) {
            throw InputError("cannot read scene file '" + name + "': read error");
        }
        content = std::move(stream).str();
    } catch (const Error&) {
        throw;
    } catch (const std::bad_alloc&) {
        throw InputError("cannot read scene file '" + name + "': too large for memory");
    } catch (const std::exception& error) {  // std::filesystem::filesystem_error and the like
        throw InputError("cannot read scene file '" + name + "': " + error.what());
    }
    return parse_scene(content, name, options);
}

Scene load_default_scene(const LoadOptions& options) {
    return parse_scene(default_scene_json(), "default scene", options);
}

}  // namespace viper::scene
