// console.hpp — the console line of the viewer's overlay (issue 15 §3): Enter or ':' opens it,
// characters are typed into it, Backspace erases, Enter submits the phrase (to the steering
// session), Esc cancels. Keyboard-independent, so it is tested without a window.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

namespace viper::viewer {

class ConsoleLine {
  public:
    enum class Key { Open, Enter, Escape, Backspace };
    static constexpr std::size_t kMaxLength = 200;  // characters; more are not taken

    bool is_open() const { return open_; }
    const std::string& text() const { return text_; }

    // Open: opens an empty line. Enter: the line's phrase when open and not blank, and closes.
    // Escape: closes without a phrase. Backspace: erases the last character.
    std::optional<std::string> press(Key key);
    // Printable ASCII only (the command language's words, digits and signs); others ignored.
    void type(char32_t character);

  private:
    bool open_ = false;
    std::string text_;
};

}  // namespace viper::viewer
