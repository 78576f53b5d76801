// phrase_source.hpp — an input system that hears phrases (speech, a remote user): whatever
// `listen` returns becomes a phrase for the steering session when accepted, or an overlay
// message when not (thesis §5.3: low-confidence results are shown, not applied). It keeps the
// viewer free of the recogniser's libraries: `viper view` adapts speech::SpeechInput::poll to it.
//
//   viewer::PhraseSource speech("speech", [&input]() -> std::optional<viewer::Heard> {
//       auto r = input.poll();
//       if (!r) return std::nullopt;
//       return viewer::Heard{r->text, r->accepted, r->confidence, r->error};
//   });
#pragma once

#include <functional>
#include <optional>
#include <string>

#include "viewer/input.hpp"

namespace viper::viewer {

struct Heard {
    std::string text;
    bool accepted = false;
    double confidence = 0;  // 0..1
    std::string error;      // instead of text: the input failed
};

class PhraseSource final : public InputSource {
  public:
    // `listen` is called from the source's thread only and must not block for long.
    PhraseSource(std::string name, std::function<std::optional<Heard>()> listen);
    std::string name() const override { return name_; }
    std::optional<Update> read(std::uint64_t frame) override;

  private:
    std::string name_;
    std::function<std::optional<Heard>()> listen_;
};

}  // namespace viper::viewer
