#include "libcompute/simulators/particle/moving_boundary.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "libcompute/runtime/data/parameters.hpp"
#include "libcompute/simulators/dem/dem_data.hpp"

namespace viper {

namespace {

constexpr const char* kTarget = "boundary_target";
constexpr const char* kResponseTime = "boundary_response_time";
constexpr const char* kMaxSpeed = "boundary_max_speed";
constexpr const char* kOffset = "boundary_offset";
constexpr const char* kOffsetLow = "boundary_offset_low";
constexpr const char* kVelocity = "boundary_velocity";

std::array<double, 3> components(const Float3& v) {
    return {v.x, v.y, v.z};
}

Float3 to_float3(const std::array<double, 3>& v) {
    return {static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2])};
}

}  // namespace

void add_moving_boundary_parameters(Parameters& parameters) {
    const BoundarySpring spring;
    const auto add = [&](const char* name, const Value& value) {
        if (parameters.has(name))
            return;
        // Captured now for a restored data set's reset; a new one captures all again later.
        parameters.add(name, value).capture_initial();
    };
    add(kTarget, spring.target);
    add(kResponseTime, spring.response_time);
    add(kMaxSpeed, spring.max_speed);
    add(kOffset, Float3{});
    add(kOffsetLow, Float3{});
    add(kVelocity, Float3{});
}

MovingBoundary read_moving_boundary(const Parameters& parameters) {
    MovingBoundary boundary;
    if (parameters.has(kOffset) && parameters.has(kOffsetLow) && parameters.has(kVelocity)) {
        boundary.offset = parameters.as<Float3>(kOffset);
        boundary.offset_low = parameters.as<Float3>(kOffsetLow);
        boundary.velocity = parameters.as<Float3>(kVelocity);
    }
    return boundary;
}

BoundarySpring read_boundary_spring(const Parameters& parameters) {
    BoundarySpring spring;
    if (parameters.has(kTarget))
        spring.target = parameters.as<Float3>(kTarget);
    if (parameters.has(kResponseTime))
        spring.response_time = parameters.as<float>(kResponseTime);
    if (parameters.has(kMaxSpeed))
        spring.max_speed = parameters.as<float>(kMaxSpeed);
    return spring;
}

void write_moving_boundary(Parameters& parameters, const MovingBoundary& boundary) {
    // Unchanged values are not written: a write marks the parameter dirty.
    const auto write = [&](const char* name, const Float3& value) {
        if (parameters.has(name) && !(parameters.as<Float3>(name) == value))
            parameters.set(name, value);
    };
    write(kOffset, boundary.offset);
    write(kOffsetLow, boundary.offset_low);
    write(kVelocity, boundary.velocity);
}

// The texts are the data set validators' own (dem_data.hpp).
ParameterProblem moving_boundary_problem(const Parameters& parameters) {
    for (const char* name : {kTarget, kOffset, kOffsetLow, kVelocity})
        if (parameters.has(name))
            if (auto problem = dem::finite_problem(components(parameters.as<Float3>(name)));
                !problem.empty())
                return {name, std::move(problem)};
    if (parameters.has(kResponseTime))
        if (auto problem = dem::positive_problem(parameters.as<float>(kResponseTime));
            !problem.empty())
            return {kResponseTime, std::move(problem)};
    if (parameters.has(kMaxSpeed))
        if (auto problem = dem::non_negative_problem(parameters.as<float>(kMaxSpeed));
            !problem.empty())
            return {kMaxSpeed, std::move(problem)};
    return {};
}

bool at_rest(const MovingBoundary& boundary, const BoundarySpring& spring) {
    const Float3 zero{};
    return boundary.velocity == zero && boundary.offset_low == zero &&
           boundary.offset == spring.target;
}

void advance(MovingBoundary& boundary, const BoundarySpring& spring, float dt) {
    if (at_rest(boundary, spring))
        return;
    const double step = dt;
    const double w = std::min(1.0 / spring.response_time, 0.5 / step);
    const auto target = components(spring.target), high = components(boundary.offset),
               low = components(boundary.offset_low);
    auto velocity = components(boundary.velocity);
    std::array<double, 3> offset{};
    for (int c = 0; c < 3; ++c) {
        offset[c] = high[c] + low[c];
        velocity[c] += step * (w * w * (target[c] - offset[c]) - 2 * w * velocity[c]);
    }
    const double speed = std::hypot(velocity[0], velocity[1], velocity[2]);
    if (spring.max_speed > 0 && speed > spring.max_speed)
        for (double& v : velocity)
            v *= spring.max_speed / speed;
    // The walls move by the velocity the contacts see (rounded to float first, as they see it).
    boundary.velocity = to_float3(velocity);
    const auto moved = components(boundary.velocity);
    std::array<double, 3> new_high{}, new_low{};
    for (int c = 0; c < 3; ++c) {
        const double total = offset[c] + moved[c] * step;
        new_high[c] = static_cast<float>(total);
        new_low[c] = total - new_high[c];
    }
    boundary.offset = to_float3(new_high);
    boundary.offset_low = to_float3(new_low);
}

Float3 displacement(const MovingBoundary& boundary) {
    return {boundary.offset.x + boundary.offset_low.x, boundary.offset.y + boundary.offset_low.y,
            boundary.offset.z + boundary.offset_low.z};
}

}  // namespace viper
