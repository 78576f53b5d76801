#include "viewer/console.hpp"

namespace viper::viewer {

std::optional<std::string> ConsoleLine::press(Key key) {
    switch (key) {
        case Key::Open:
            open_ = true;
            text_.clear();
            return std::nullopt;
        case Key::Escape:
            open_ = false;
            text_.clear();
            return std::nullopt;
        case Key::Backspace:
            if (open_ && !text_.empty())
                text_.pop_back();
            return std::nullopt;
        case Key::Enter:
            break;
    }
    if (!open_)
        return std::nullopt;
    open_ = false;
    std::string phrase = std::move(text_);
    text_.clear();
    if (phrase.find_first_not_of(' ') == std::string::npos)
        return std::nullopt;
    return phrase;
}

void ConsoleLine::type(char32_t character) {
    if (open_ && character >= 0x20 && character < 0x7f && text_.size() < kMaxLength)
        text_.push_back(static_cast<char>(character));
}

}  // namespace viper::viewer
