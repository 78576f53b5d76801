// selection.cpp — select and select none (thesis §6.1).
//
// A filter reads one scalar per object with the conversion of §6.1: scalars as they are,
// vectors by their magnitude (Attribute::to_scalar's: x, y, z of a Float3; all four of a Float4
// or Quaternion) unless a component is named; a material attribute through the object's
// "material" index. Values of float type compare in float: the user's number is converted to
// float once and compared with the float value (a magnitude computed in double and rounded to
// float). A radius set from "0.1" holds float(0.1), which as a double is 0.10000000149, so a
// double comparison would find it "larger than 0.1" and never "equal to 0.1"; in float,
// smaller, equal and larger partition the values the way the user who typed 0.1 means them.
// Int and UInt values compare exactly as doubles.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <mutex>
#include <numeric>
#include <random>
#include <unordered_map>

#include "libcompute/runtime/data/names.hpp"
#include "libcompute/runtime/error.hpp"
#include "libcompute/steering/detail/operations.hpp"

namespace viper::steering::detail {

namespace {

std::string comparison_text(Comparison comparison) {
    switch (comparison) {
        case Comparison::Smaller:
            return "<";
        case Comparison::Larger:
            return ">";
        case Comparison::Equal:
            return "=";
    }
    return "?";
}

// Where the filtered scalar of object i lives: `count` components of `component_type` at
// bytes + i * stride + offset (count > 1: the magnitude of those components).
struct ScalarSource {
    const std::byte* bytes = nullptr;
    std::size_t stride = 0;
    std::size_t offset = 0;
    ElementType component_type = ElementType::Float;
    std::size_t count = 1;
};

// The attribute and component a filter names ("position" with component 0, or "position.x"),
// checked: Error naming the attribute, the owner and what would be valid.
ScalarSource source_of(const Attribute& base, int component, std::string_view owner) {
    ScalarSource s;
    s.bytes = base.bytes();
    s.stride = base.stride();
    s.component_type = component_type(base.type());
    const std::size_t components = component_count(base.type());
    if (component < 0) {
        s.count = components;
        return s;
    }
    if (components == 1)
        throw Error("'" + base.name() + "' of " + std::string(owner) +
                    " is a scalar: it has no component " +
                    component_letter(static_cast<std::size_t>(component)));
    if (static_cast<std::size_t>(component) >= components)
        throw Error("'" + base.name() + "' of " + std::string(owner) + " has " +
                    std::to_string(components) + " components: no component " +
                    std::to_string(component));
    s.offset = static_cast<std::size_t>(component) * 4;  // every component is 4 bytes
    s.count = 1;
    return s;
}

// The base attribute and component of `name` ("velocity.x" → velocity, 0), combining a view
// name with Filter::component (both naming a component: Error).
struct Named {
    const Attribute* base = nullptr;
    int component = -1;
};
Named named(const ObjectGroup& group, const std::string& name, int component) {
    if (const auto view = split_view_name(name); view && group.has_attribute(view->base)) {
        if (component >= 0)
            throw Error("'" + name + "' names a component already; drop the 'dot' part");
        return {&group.attribute(view->base), static_cast<int>(view->component)};
    }
    return {&group.attribute(name), component};
}

template <class C>
C load(const std::byte* p) {
    C value;
    std::memcpy(&value, p, sizeof(C));
    return value;
}

// The typed scan: out[i] = 1 where the value of object i compares true, else 0. Float values
// compare in float, integers in double (see the file comment). One loop per type and
// comparison, without branches in the body, so that a million objects take a few milliseconds.
template <class Compare>
void scan_with(const ScalarSource& s, std::size_t n, double value, Compare compare,
               std::uint32_t* out) {
    const std::byte* p = s.bytes + s.offset;
    if (s.component_type == ElementType::Float) {
        const float v = static_cast<float>(value);
        if (s.count == 1) {
            for (std::size_t i = 0; i < n; ++i)
                out[i] = compare(load<float>(p + i * s.stride), v) ? 1u : 0u;
        } else {
            for (std::size_t i = 0; i < n; ++i) {
                const std::byte* e = p + i * s.stride;
                double squares = 0;
                for (std::size_t k = 0; k < s.count; ++k) {
                    const double c = load<float>(e + 4 * k);
                    squares += c * c;
                }
                out[i] = compare(static_cast<float>(std::sqrt(squares)), v) ? 1u : 0u;
            }
        }
    } else if (s.component_type == ElementType::Int) {
        for (std::size_t i = 0; i < n; ++i)
            out[i] = compare(static_cast<double>(load<std::int32_t>(p + i * s.stride)), value);
    } else {
        for (std::size_t i = 0; i < n; ++i)
            out[i] = compare(static_cast<double>(load<std::uint32_t>(p + i * s.stride)), value);
    }
}

void scan(const ScalarSource& s, std::size_t n, Comparison comparison, double value,
          std::uint32_t* out) {
    switch (comparison) {
        case Comparison::Smaller:
            return scan_with(s, n, value, std::less<>{}, out);
        case Comparison::Larger:
            return scan_with(s, n, value, std::greater<>{}, out);
        case Comparison::Equal:
            return scan_with(s, n, value, std::equal_to<>{}, out);
    }
}

// The objects of one group a filter lets through (all of them without a filter); the filter is
// checked (Error) before anything is read.
class GroupFilter {
  public:
    GroupFilter(const DataSet& set, const ObjectGroup& group, const std::optional<Filter>& filter)
        : group_(group), filter_(filter) {
        if (!filter_)
            return;
        const std::string owner = plural(group.type());
        if (filter_->target == Target::MaterialAttribute) {
            const Named n = named(set.materials(), filter_->name, filter_->component);
            source_ = source_of(*n.base, n.component, "the materials");
            material_ = &group.attribute("material");
            if (material_->type() != ElementType::UInt)
                throw Error("'material' of " + owner + " is no UInt material index");
            // One comparison per material, then a look-up per object.
            const std::size_t materials = set.materials().size();
            material_match_.assign(materials, 0);
            scan(source_, materials, filter_->comparison, filter_->value, material_match_.data());
            const auto ids = material_->values<std::uint32_t>();
            for (std::size_t i = 0; i < ids.size(); ++i)
                if (ids[i] >= materials)
                    throw Error(owner + " " + std::to_string(i) + " has material " +
                                std::to_string(ids[i]) + " but there are " +
                                std::to_string(materials) + " materials");
        } else {
            const Named n = named(group, filter_->name, filter_->component);
            source_ = source_of(*n.base, n.component, owner);
        }
    }

    // out[i] = 1 for the objects that pass, 0 for the others (out: group size elements).
    void mask(std::uint32_t* out) const {
        const std::size_t n = group_.size();
        if (!filter_) {
            std::fill(out, out + n, 1u);
        } else if (material_ != nullptr) {
            const auto ids = material_->values<std::uint32_t>();
            for (std::size_t i = 0; i < n; ++i)
                out[i] = material_match_[ids[i]];
        } else {
            scan(source_, n, filter_->comparison, filter_->value, out);
        }
    }

  private:
    const ObjectGroup& group_;
    const std::optional<Filter>& filter_;
    ScalarSource source_;
    const Attribute* material_ = nullptr;
    std::vector<std::uint32_t> material_match_;
};

// Whether `group` can be filtered by `filter` (it has the attribute, or a material index and
// the materials have the attribute).
bool filterable(const DataSet& set, const ObjectGroup& group, const Filter& filter) {
    if (filter.target == Target::MaterialAttribute)
        return group.has_attribute("material") && set.materials().has_attribute(filter.name);
    return group.has_attribute(filter.name);
}

std::string filter_text(const Filter& filter) {
    std::string name = filter.name;
    if (filter.component >= 0)
        name += std::string(".") + component_letter(static_cast<std::size_t>(filter.component));
    return (filter.target == Target::MaterialAttribute ? "material " : "") + name + " " +
           comparison_text(filter.comparison) + " " + number(filter.value);
}

// A uniform integer in [0, n) from the engine, by rejection: the same draws on every platform
// (std::uniform_int_distribution's algorithm is the library's choice).
std::uint64_t uniform_below(std::mt19937_64& engine, std::uint64_t n) {
    const std::uint64_t limit = UINT64_MAX - UINT64_MAX % n;
    std::uint64_t draw;
    do {
        draw = engine();
    } while (draw >= limit);
    return draw % n;
}

}  // namespace

Applied select(DataSet& set, const Select& command) {
    if (command.filter) {
        if (command.filter->target == Target::Parameter)
            throw Error(
                "select: a filter compares an attribute or a material attribute, not the "
                "parameter '" +
                command.filter->name + "'");
        if (!std::isfinite(command.filter->value))
            throw Error("select: the filter's number must be finite");
        if (command.filter->component > 3 || command.filter->component < -1)
            throw Error("select: no component " + std::to_string(command.filter->component) +
                        " (x, y, z or w)");
    }
    const auto all = selectable_groups(set);
    auto types = resolve_type(all, command.type, "select");

    // Only the groups the filter applies to take part (§6.1: "valid if supported by the chosen
    // object type"); none of them: Error naming the attribute and what there is.
    if (command.filter) {
        const Filter& f = *command.filter;
        std::vector<TypeGroups> usable;
        std::string known;
        for (const TypeGroups& t : types) {
            TypeGroups kept{t.type, {}};
            for (ObjectGroup* g : t.groups) {
                if (filterable(set, *g, f))
                    kept.groups.push_back(g);
                else
                    known += std::string(known.empty() ? "" : "; ") + plural(g->type()) + ": " +
                             join_names(g->attribute_names());
            }
            if (!kept.groups.empty())
                usable.push_back(std::move(kept));
        }
        if (usable.empty()) {
            if (f.target == Target::MaterialAttribute)
                throw Error("select: no material attribute '" + f.name +
                            "' (material attributes: " +
                            join_names(set.materials().attribute_names()) + ")");
            throw Error("select: no attribute '" + f.name + "' on " +
                        (command.type.empty() ? std::string("any selectable objects")
                                              : plural(types.front().type)) +
                        " (" + known + ")");
        }
        types = std::move(usable);
    }

    // Every filter is built (and so checked) before anything changes.
    std::vector<std::vector<GroupFilter>> filters(types.size());
    for (std::size_t t = 0; t < types.size(); ++t)
        for (ObjectGroup* group : types[t].groups)
            filters[t].emplace_back(set, *group, command.filter);

    // A selection replaces the previous one in every group (thesis §6.1: the selection is the
    // subset the next operations act on). The groups of the chosen types get the filter's mask
    // first, then lose what is beyond their share.
    std::vector<std::unique_lock<std::recursive_mutex>> locks;
    for (ObjectGroup* group : all) {
        Attribute& attribute = group->attribute(kSelectionAttribute);
        locks.push_back(attribute.lock());
        auto values = attribute.values<std::uint32_t>();
        std::fill(values.begin(), values.end(), 0u);
        attribute.mark_all_dirty();
    }
    const auto selection = [](ObjectGroup* g) {
        return g->attribute(kSelectionAttribute).values<std::uint32_t>();
    };
    std::vector<std::uint64_t> matching(types.size(), 0), total(types.size(), 0);
    for (std::size_t t = 0; t < types.size(); ++t) {
        for (std::size_t k = 0; k < types[t].groups.size(); ++k) {
            auto values = selection(types[t].groups[k]);
            filters[t][k].mask(values.data());
            matching[t] += static_cast<std::uint64_t>(std::count(values.begin(), values.end(), 1u));
            total[t] += values.size();
        }
    }

    // How many of each type: all, or `count` spread over the types (operations.hpp: the first
    // ones get the remainder, a type with too few matching passes its share on).
    const std::vector<std::uint64_t> chosen =
        command.count ? spread(*command.count, matching) : matching;
    std::mt19937_64 engine(command.seed);
    for (std::size_t t = 0; t < types.size(); ++t) {
        if (chosen[t] == matching[t])
            continue;
        // Keep the matching objects of the type whose rank (their order among the matching ones,
        // in group order) is in `ranks` (ascending, ending with a sentinel), clear the others:
        // one pass over the masks without branches.
        const auto keep_ranks = [&](const std::vector<std::uint64_t>& ranks) {
            std::uint64_t rank = 0;
            std::size_t next = 0;
            for (ObjectGroup* group : types[t].groups) {
                for (std::uint32_t& v : selection(group)) {
                    const std::uint32_t keep = v & std::uint32_t{ranks[next] == rank};
                    rank += v;
                    next += keep;
                    v = keep;
                }
            }
        };
        std::vector<std::uint64_t> ranks(static_cast<std::size_t>(chosen[t]));
        if (!command.random) {
            std::iota(ranks.begin(), ranks.end(), std::uint64_t{0});  // the first chosen[t]
        } else {
            // chosen[t] ranks drawn without replacement: a partial Fisher–Yates shuffle of
            // 0 .. matching − 1, its swaps kept in a map (O(chosen), not O(matching) memory).
            std::unordered_map<std::uint64_t, std::uint64_t> swapped;
            const auto at = [&swapped](std::uint64_t k) {
                const auto it = swapped.find(k);
                return it == swapped.end() ? k : it->second;
            };
            for (std::uint64_t i = 0; i < chosen[t]; ++i) {
                const std::uint64_t j = i + uniform_below(engine, matching[t] - i);
                const std::uint64_t drawn = at(j);
                swapped[j] = at(i);
                ranks[static_cast<std::size_t>(i)] = drawn;
            }
            std::sort(ranks.begin(), ranks.end());
        }
        ranks.push_back(UINT64_MAX);  // the sentinel: no rank reaches it
        keep_ranks(ranks);
    }

    Applied applied;
    applied.reply = "selected ";
    for (std::size_t t = 0; t < types.size(); ++t) {
        applied.reply += (t == 0 ? "" : ", ") + std::to_string(chosen[t]) + " of " +
                         plural(types[t].type, static_cast<std::size_t>(total[t]));
        if (command.filter)
            applied.reply +=
                " (" + std::to_string(matching[t]) + " with " + filter_text(*command.filter) + ")";
    }
    return applied;
}

Applied select_none(DataSet& set) {
    std::size_t cleared = 0;
    for (ObjectGroup* group : selectable_groups(set)) {
        Attribute& attribute = group->attribute(kSelectionAttribute);
        const auto lock = attribute.lock();
        auto values = attribute.values<std::uint32_t>();
        cleared += static_cast<std::size_t>(
            std::count_if(values.begin(), values.end(), [](std::uint32_t v) { return v != 0; }));
        std::fill(values.begin(), values.end(), 0u);
        attribute.mark_all_dirty();
    }
    return {"selection cleared (" + std::to_string(cleared) + " were selected)", {}, {}, false};
}

}  // namespace viper::steering::detail
