// `viper view`: a DEM or SPH scene (a JSON file, or the embedded default) simulated in its own
// thread and shown live in an OpenGL window (thesis §4.1); headless with --frames/--screenshot
// under Xvfb (docs/viewer.md). It needs a screen, so it lives with the viewer; the compute
// subcommands are in libcompute/cli.
#include <CLI/CLI.hpp>

#include <charconv>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "libcompute/cli/option_checks.hpp"
#include "libcompute/cli/simulation.hpp"
#include "libcompute/cli/subcommands.hpp"
#include "libcompute/runtime/error.hpp"
#include "libcompute/simulators/output/atomic_file.hpp"
#include "libcompute/simulators/scene/scene.hpp"
#include "libcompute/steering/language.hpp"
#include "libcompute/steering/record.hpp"
#include "libcompute/steering/session.hpp"
#include "libcompute/steering/speech/speech.hpp"
#include "viewer/input.hpp"
#include "viewer/phrase_source.hpp"
#include "viewer/script_input.hpp"
#include "viewer/sky_box.hpp"
#include "viewer/viewer.hpp"
#include "viewer/window.hpp"

namespace viper::cli {

namespace {

// The neighbour search and the program are chosen as `viper run` chooses them (simulation.hpp).
struct ViewOptions : SimulationChoices {
    std::string scene;  // empty: the embedded default scene
    std::uint64_t frames = 0;
    std::string screenshot;
    std::optional<std::string> size;  // default: kDefaultSize, shrunk to fit the screen
    std::string effects = "shadows,environment,texture,planes,overlay,halo,fluid";
    std::string stereo = "off";
    std::string device;
    std::string colour;  // attribute to colour by
    std::optional<float> colour_min, colour_max;
    std::string sky_box;  // directory of six faces (viewer/sky_box.hpp); empty: the built-in sky
    bool paused = false;
    std::string script;   // scripted input (JSON lines, viewer/script_input.hpp)
    std::string record;   // the applied steering commands (JSON lines, for viper run --replay)
    bool speech = false;  // listen to the microphone (docs/speech.md)
    std::string speech_device;              // its device; empty: the default input
    std::vector<std::string> speech_files;  // or hear these WAV files (16 kHz mono), in order
};

// Speech as an input system: the recogniser (microphone or files) restricted to the grammar of
// the simulation's words; what it hears goes to the session like a typed phrase, and what it
// is unsure of is shown, not applied (viewer/phrase_source.hpp).
std::unique_ptr<steering::speech::SpeechInput> make_speech(const ViewOptions& options,
                                                           const Simulator& simulator) {
    if (!options.speech && options.speech_files.empty())
        return nullptr;
    const std::string grammar = steering::jsgf(steering::vocabulary_of(simulator.data_sets()));
    if (!options.speech_files.empty()) {
        std::vector<std::filesystem::path> files(options.speech_files.begin(),
                                                 options.speech_files.end());
        return std::make_unique<steering::speech::FileSpeech>(grammar, std::move(files));
    }
    return std::make_unique<steering::speech::MicrophoneSpeech>(
        grammar, steering::speech::RecogniserOptions{}, options.speech_device);
}

constexpr std::pair<int, int> kDefaultSize{1280, 720};

// "1280x720" (or 1280X720): two whole numbers ≥ 1 that fit an int.
std::pair<int, int> parse_size(const std::string& text) {
    const auto refuse = [&text] {
        return Error("--size '" + text + "': expected WIDTHxHEIGHT in pixels, e.g. 1280x720");
    };
    const auto separator = text.find_first_of("xX");
    if (separator == std::string::npos)
        throw refuse();
    const auto whole_number = [&](std::size_t begin, std::size_t end) {
        int value = 0;
        const char* first = text.data() + begin;
        const char* last = text.data() + end;
        const auto [stop, error] = std::from_chars(first, last, value);
        if (begin == end || *first == '-' || *first == '+' || error != std::errc{} ||
            stop != last || value <= 0)
            throw refuse();
        return value;
    };
    return {whole_number(0, separator), whole_number(separator + 1, text.size())};
}

// The window's size: --size, refused when larger than the display and its OpenGL draw (rather
// than a raw X error); without --size the default, shrunk to the screen for a visible window.
std::pair<int, int> choose_size(const ViewOptions& options, bool visible) {
    if (!options.size) {
        const viewer::WindowSizeLimit limit = viewer::window_size_limit(visible);
        return {std::min(kDefaultSize.first, limit.width),
                std::min(kDefaultSize.second, limit.height)};
    }
    const auto [width, height] = parse_size(*options.size);
    try {
        viewer::check_window_size({.width = width, .height = height, .visible = visible});
    } catch (const Error& error) {
        throw Error("--size " + *options.size + ": " + error.what() +
                    (visible ? "; headless (--frames N) windows need not fit the screen" : ""));
    }
    return {width, height};
}

void view(const ViewOptions& options) {
    const bool headless = options.frames > 0;
    if (options.size)
        parse_size(*options.size);  // a malformed size before anything is loaded
    if (!options.screenshot.empty()) {
        try {  // an unwritable path before the frames, not after them
            output::check_writable(options.screenshot);
        } catch (const Error& error) {
            throw Error("--screenshot " + options.screenshot + ": " + error.what());
        }
    }

    // A bad script before anything is loaded, naming its line and field.
    std::vector<viewer::ScriptEvent> script;
    if (!options.script.empty())
        script = viewer::read_script(options.script);

    viewer::ViewerOptions viewer_options;
    viewer_options.echo_messages = true;  // replies and errors on stderr as well
    viewer_options.settings.effects = viewer::parse_effects(options.effects);
    viewer_options.settings.stereo = viewer::parse_stereo_mode(options.stereo);
    viewer_options.settings.colouring = {options.colour, options.colour_min.value_or(0.f),
                                         options.colour_max.value_or(1.f)};
    viewer_options.settings.sky_box = options.sky_box;
    viewer_options.frames = options.frames;
    viewer_options.screenshot = options.screenshot;
    viewer_options.start_simulation = !options.paused;
    viewer_options.present = !headless;

    scene::Scene loaded = load_scene_for_simulation(options.scene, /*quiet=*/false);
    std::cerr << scene::summary(loaded);
    for (const auto& warning : loaded.warnings)
        std::cerr << "warning: " << warning << "\n";
    if (!options.sky_box.empty())
        viewer::sky_box_face_paths(options.sky_box);  // a missing face before anything is built

    // The window first: without a display there is no point in building the simulation.
    const auto [width, height] = choose_size(options, !headless);
    viewer_options.width = headless ? width : 0;
    viewer_options.height = headless ? height : 0;
    viewer::Window window({.width = width,
                           .height = height,
                           .title = "viper — " + loaded.name,
                           .visible = !headless});
    std::cerr << "OpenGL: " << window.renderer_name() << "\n";

    ComputeContext context({.device = options.device, .profiling = false});
    std::cerr << "device: " << context.device().name << "\n";
    // The scene's simulator (docs/scene-format.md): DEM, or SPH whose particles are drawn as
    // a fluid, or as spheres of radius h/2 coloured by any attribute (--colour density).
    SimulationPlan plan = plan_simulation(loaded, options);
    std::cerr << "simulation: " << describe(plan) << "\n";
    // Every steering command applied, with its step: `viper run scene --replay FILE` repeats the
    // steered run (docs/steering.md).
    std::unique_ptr<steering::CommandLog> log;
    if (!options.record.empty()) {
        log = std::make_unique<steering::CommandLog>(options.record, plan.scene_hash);
        std::cerr << "steering: recording to " << options.record << "\n";
    }
    const auto simulation = start_simulation(context, std::move(plan));
    Simulator& simulator = *simulation;
    // Whatever fails while the simulator's thread runs, the thread is stopped and its own
    // failure, if any, reported before the error goes on to main.
    try {
        simulator.start_thread();
        // Headless runs read no keyboard, mouse or gamepad: only the script, if any.
        std::vector<std::unique_ptr<viewer::InputSource>> sources;
        if (!options.script.empty())
            sources.push_back(std::make_unique<viewer::ScriptInput>(std::move(script)));
        const auto speech = make_speech(options, simulator);  // outlives the input's threads
        if (speech) {
            std::cerr << "speech: listening ("
                      << (options.speech_files.empty() ? "microphone" : "files")
                      << "; docs/speech.md)\n";
            sources.push_back(std::make_unique<viewer::PhraseSource>(
                "speech", [heard = speech.get()]() -> std::optional<viewer::Heard> {
                    auto r = heard->poll();
                    if (!r)
                        return std::nullopt;
                    return viewer::Heard{r->text, r->accepted, r->confidence, r->error};
                }));
        }
        std::unique_ptr<viewer::Input> input =
            headless ? std::make_unique<viewer::PolledInput>(std::move(sources))
                     : viewer::make_window_input(window, std::move(sources));
        steering::Session session(simulator, log.get());
        viewer_options.session = &session;
        viewer::Viewer live(window, simulator, *input, viewer_options);
        live.run();
        const auto& stats = live.stats();
        std::cerr << "viewer: " << stats.frames << " frames, " << stats.uploads << " uploads\n";
    } catch (...) {
        try {
            simulator.stop();
        } catch (const std::exception& error) {
            std::cerr << "simulator: " << error.what() << "\n";
        }
        throw;
    }
    simulator.stop();
    std::printf("view: %llu steps simulated%s%s\n",
                static_cast<unsigned long long>(simulator.steps()),
                options.screenshot.empty() ? "" : ", screenshot ", options.screenshot.c_str());
}

void add_view_command(CLI::App& app) {
    auto options = std::make_shared<ViewOptions>();
    auto* command = app.add_subcommand(
        "view", "Simulate a DEM or SPH scene and show it live (default: the embedded scene)");
    command->add_option("scene", options->scene, "Scene file (JSON, docs/scene-format.md)")
        ->check(CLI::ExistingFile);
    command
        ->add_option("--frames", options->frames,
                     "Headless: render this many frames offscreen, then exit")
        ->check(count_in(0, kMaxCount));
    command->add_option("--screenshot", options->screenshot, "PNG of the last frame");
    command->add_option("--size", options->size,
                        "Image size WIDTHxHEIGHT (default 1280x720, or the screen if smaller); at "
                        "most what OpenGL draws, and for a window the screen");
    command->add_option("--effects", options->effects,
                        "all, none, or a list of shadows,environment,texture,planes,overlay,"
                        "ssao,halo,fluid (default: all but ssao)");
    command->add_option("--stereo", options->stereo,
                        "Stereo: off, side-by-side, top-bottom, anaglyph");
    command->add_option("-d,--device", options->device, "OpenCL device for the simulation");
    command->add_option("--colour", options->colour,
                        "Colour by this attribute (magnitude for vectors), e.g. velocity");
    command->add_option("--colour-min", options->colour_min, "Value shown blue (default 0)")
        ->check(finite_number());
    command->add_option("--colour-max", options->colour_max, "Value shown red (default 1)")
        ->check(finite_number());
    command->add_option("--sky-box", options->sky_box,
                        "Directory of six sky box faces px, nx, py, ny, pz, nz (or right, left, "
                        "top, bottom, front, back) .png/.jpg; default: the built-in sky");
    add_simulation_options(*command, *options);
    command->add_flag("--paused", options->paused, "Start with the simulation paused");
    command
        ->add_option("--script", options->script,
                     "Scripted input: JSON lines of timed events ({\"frame\": 10, \"say\": "
                     "\"select all spheres\"}, key, hand, orbit, zoom, screenshot, quit; "
                     "docs/viewer.md)")
        ->check(CLI::ExistingFile);
    command->add_option("--record", options->record,
                        "Log every applied steering command with its step (JSON lines) for "
                        "viper run --replay");
    auto* speech = command->add_flag("--speech", options->speech,
                                     "Listen for spoken commands on the microphone (PocketSphinx, "
                                     "docs/speech.md)");
    command
        ->add_option("--speech-device", options->speech_device,
                     "The microphone's device (default: the default input)")
        ->needs(speech);
    command
        ->add_option("--speech-file", options->speech_files,
                     "Hear spoken commands from WAV files (16 kHz mono) instead, in order")
        ->check(CLI::ExistingFile)
        ->excludes(speech);
    command->callback([options] { view(*options); });
}

const Subcommand registered{30, add_view_command};

}  // namespace

}  // namespace viper::cli
