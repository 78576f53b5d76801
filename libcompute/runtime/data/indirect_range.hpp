// indirect_range.hpp — iterate a container of owning pointers as references.
//
// Groups, attributes and data sets are held by unique_ptr so references stay stable; callers
// iterate them as plain references: `for (ObjectGroup& group : data_set.groups())`. (A small
// hand-written range rather than std::views::transform, which clang-tidy 14 cannot parse with
// libstdc++ 12.)
#pragma once

#include <cstddef>
#include <iterator>
#include <memory>
#include <utility>

namespace viper {

template <class Iterator, class Element>
class IndirectRange {
  public:
    class iterator {
      public:
        using value_type = Element;
        using difference_type = std::ptrdiff_t;
        using reference = Element&;
        iterator() = default;
        explicit iterator(Iterator position) : position_(position) {}
        Element& operator*() const { return target(*position_); }
        Element* operator->() const { return &target(*position_); }
        iterator& operator++() {
            ++position_;
            return *this;
        }
        iterator operator++(int) {
            auto previous = *this;
            ++position_;
            return previous;
        }
        friend bool operator==(const iterator&, const iterator&) = default;

      private:
        // A container element is either an owning pointer or a (key, owning pointer) pair.
        template <class Pointer>
        static Element& target(const Pointer& pointer) {
            return *pointer;
        }
        template <class Key, class Pointer>
        static Element& target(const std::pair<Key, Pointer>& entry) {
            return *entry.second;
        }
        Iterator position_{};
    };

    IndirectRange(Iterator first, Iterator last) : first_(first), last_(last) {}
    iterator begin() const { return iterator(first_); }
    iterator end() const { return iterator(last_); }
    std::size_t size() const { return static_cast<std::size_t>(std::distance(first_, last_)); }
    bool empty() const { return first_ == last_; }

  private:
    Iterator first_, last_;
};

// indirect(container) with Element deduced as the pointee, const when the container is.
template <class Element, class Container>
auto indirect(Container& container) {
    return IndirectRange<decltype(container.begin()), Element>(container.begin(), container.end());
}

}  // namespace viper
