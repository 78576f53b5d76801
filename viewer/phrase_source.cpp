#include "viewer/phrase_source.hpp"

#include <cmath>
#include <cstdio>
#include <utility>

namespace viper::viewer {

PhraseSource::PhraseSource(std::string name, std::function<std::optional<Heard>()> listen)
    : name_(std::move(name)), listen_(std::move(listen)) {}

std::optional<InputSource::Update> PhraseSource::read(std::uint64_t) {
    const std::optional<Heard> heard = listen_ ? listen_() : std::nullopt;
    if (!heard)
        return std::nullopt;
    Update update;
    if (!heard->error.empty()) {
        update.actions.messages.push_back(name_ + ": " + heard->error);
    } else if (heard->text.empty()) {
        return std::nullopt;  // nothing in the grammar was heard
    } else if (heard->accepted) {
        update.actions.phrases.push_back(heard->text);
    } else {
        char confidence[32];
        std::snprintf(confidence, sizeof confidence, "%.2f",
                      std::isfinite(heard->confidence) ? heard->confidence : 0.0);
        update.actions.messages.push_back(name_ + " heard '" + heard->text + "' (confidence " +
                                          confidence + "): not applied");
    }
    return update;
}

}  // namespace viper::viewer
