// viewer_script_fuzzer.cpp — libFuzzer target for parse_script, the reader of the viewer's
// scripted input (`viper view --script FILE`, viewer/script_input.hpp: timed events as JSON
// lines). What it accepts is then played through ScriptInput, as the viewer would, and every
// update must be fit for a frame: frames in order and in range, finite moves, and a zoom whose
// product over the script stays within [1e-6, 1e6]; a violation aborts as a finding.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "fuzz/fuzz_contract.hpp"
#include "viewer/script_input.hpp"

namespace {

[[noreturn]] void finding(const char* what) {
    std::fprintf(stderr, "fuzz: FINDING: %s\n", what);
    std::abort();
}

bool finite(const viper::steering::Vec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    namespace viewer = viper::viewer;
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    viper::fuzz::expect_success_or_error([&] {
        auto events = viewer::parse_script(text, "fuzz.jsonl");
        if (events.size() > viewer::kMaxScriptEvents)
            finding("more events than kMaxScriptEvents");
        for (std::size_t i = 0; i < events.size(); ++i) {
            if (events[i].frame > viewer::kMaxScriptFrame)
                finding("an event's frame beyond kMaxScriptFrame");
            if (i > 0 && events[i].frame < events[i - 1].frame)
                finding("events not sorted by frame");
        }
        viewer::ScriptInput input(std::move(events));
        std::uint64_t frame = 0;
        double zoom = 1;
        while (auto update = input.read(frame)) {
            const auto& a = update->actions;
            if (update->not_before_frame < frame)
                finding("an update for an earlier frame");
            frame = update->not_before_frame;
            if (!std::isfinite(a.orbit_yaw) || !std::isfinite(a.orbit_pitch) ||
                !std::isfinite(a.zoom) || !(a.zoom > 0))
                finding("a move that is not finite");
            zoom *= a.zoom;
            // 1%: each factor is rounded to float; 100 000 of them drift far less.
            if (!(zoom >= 1e-6 * 0.99 && zoom <= 1e6 * 1.01))
                finding("the script's zooms multiply beyond [1e-6, 1e6]");
            if (a.body && (!finite(a.body->right_hand) || !finite(a.body->left_hand) ||
                           !finite(a.body->left_shoulder) || !finite(a.body->right_shoulder)))
                finding("a body that is not finite");
        }
    });
    return 0;
}
