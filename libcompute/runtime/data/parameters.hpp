// parameters.hpp — the named simulation and visualization parameters of one data set.
//
// A parameter (thesis §2.3) is an attribute with exactly one element: the time step (Float), the
// gravity (Float3), the number of colour bins (UInt). Being an Attribute it has a type, device
// buffer flags and ids, a dirty range, views ("gravity.y") and the type-dispatching operations of
// thesis §6.5, so "double the time step" is apply("time_step", Op::Mul, 2.0f). All parameters of
// a data set live in one map sorted by name.
#pragma once

#include <cstddef>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "libcompute/runtime/data/attribute.hpp"
#include "libcompute/runtime/data/indirect_range.hpp"
#include "libcompute/runtime/data/value.hpp"

namespace viper {

class ViewCache;

class Parameters {
  public:
    Parameters();
    ~Parameters();
    Parameters(Parameters&&) noexcept;
    Parameters& operator=(Parameters&&) noexcept;
    Parameters(const Parameters&) = delete;
    Parameters& operator=(const Parameters&) = delete;

    // Independent copy of every parameter (Attribute::deep_copy); shared mutexes stay shared.
    Parameters deep_copy() const;

    // A new parameter whose default and current value is `initial`. Names must be unique,
    // non-empty and without '.' (reserved for views). The reference stays valid.
    Attribute& add(std::string name, const Value& initial, BufferFlags flags = BufferFlags::None);
    bool has(std::string_view name) const;  // also views: has("gravity.y")
    // The parameter or a cached view ("gravity.y"); throws Error listing the known parameters.
    Attribute& get(std::string_view name);
    const Attribute& get(std::string_view name) const;

    Value value(std::string_view name) const { return get(name).get(0); }
    // The value as T; T must be the parameter's type (Error otherwise), e.g.
    // as<float>("time_step").
    template <class T>
    T as(std::string_view name) const {
        return get(name).at<T>(0);
    }
    void set(std::string_view name, const Value& value) { get(name).set(0, value); }
    // v = v (op) modifier, see Attribute::apply.
    void apply(std::string_view name, Op op, const Value& modifier) {
        get(name).apply(op, modifier, 0, 1);
    }

    std::size_t size() const { return parameters_.size(); }
    // All parameters sorted by name (views are not listed).
    auto all() { return indirect<Attribute>(parameters_); }
    auto all() const { return indirect<const Attribute>(parameters_); }
    std::vector<std::string> names() const;

    void capture_initial();
    bool has_initial() const;  // every parameter has an initial state
    void reset_to_initial();   // Error if a parameter was never captured; all dirty
    void mark_all_dirty();
    void clear_dirty();

  private:
    Attribute* find_base(std::string_view name) const;

    std::map<std::string, std::unique_ptr<Attribute>, std::less<>> parameters_;
    std::unique_ptr<ViewCache> views_;
};

}  // namespace viper
