// Specification: the moving boundary's spring (libcompute/simulators/particle/moving_boundary.hpp,
// thesis §6.4) follows the critically damped response, never overshoots, stays stable for any
// step, respects its speed limit, keeps its displacement exact far from the origin (compensated,
// like positions), rests when it has arrived, and lives in parameters that old data sets gain
// and validators check.
#include "libcompute/simulators/particle/moving_boundary.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "libcompute/runtime/data/parameters.hpp"

namespace viper {
namespace {

double total(const MovingBoundary& b, int c) {
    const float hi[3] = {b.offset.x, b.offset.y, b.offset.z};
    const float lo[3] = {b.offset_low.x, b.offset_low.y, b.offset_low.z};
    return double(hi[c]) + double(lo[c]);
}

// Critically damped from rest at 0 toward T (ω = 1/τ): x(t) = T (1 − (1 + ω t) e^{−ω t}),
// v(t) = T ω² t e^{−ω t}.
TEST(BoundarySpring, FollowsTheCriticallyDampedResponseWithItsVelocity) {
    BoundarySpring spring;
    spring.target = {1, -2, 0};
    spring.response_time = 0.1f;  // ω = 10 /s
    MovingBoundary boundary;
    const float dt = 1e-4f;
    const double omega = 1.0 / double(spring.response_time);
    double max_position_error = 0, max_velocity_error = 0, peak_speed = 0;
    for (int i = 1; i <= 5000; ++i) {  // 0.5 s = 5 time constants
        advance(boundary, spring, dt);
        const double t = i * double(dt), decay = std::exp(-omega * t);
        for (int c = 0; c < 2; ++c) {
            const double target = c == 0 ? 1.0 : -2.0;
            const double x = target * (1 - (1 + omega * t) * decay);
            const double v = target * omega * omega * t * decay;
            const double velocity = c == 0 ? boundary.velocity.x : boundary.velocity.y;
            max_position_error = std::max(max_position_error, std::abs(total(boundary, c) - x));
            max_velocity_error = std::max(max_velocity_error, std::abs(velocity - v));
            peak_speed = std::max(peak_speed, std::abs(v));
        }
        EXPECT_LE(total(boundary, 0), 1.0) << "critical damping: never past the target";
    }
    // Semi-implicit Euler is first order: its error is about ω dt = 1e-3 of the scale (|T| for
    // the position, the peak speed ω |T| / e for the velocity); 2e-3 allows twice that.
    EXPECT_LT(max_position_error, 2e-3 * 2.0);
    EXPECT_LT(max_velocity_error, 2e-3 * peak_speed);
    EXPECT_NEAR(peak_speed, omega * 2.0 / std::exp(1.0), 1e-3);  // at t = 1/ω
}

TEST(BoundarySpring, ASpringStifferThanTheStepIsSoftenedToStayStable) {
    // τ = 1 ms with dt = 10 ms (ω dt = 10: explicit steps would explode): ω is limited to
    // 0.5 / dt, so the boundary still approaches the target monotonically and arrives.
    BoundarySpring spring;
    spring.target = {0, 0, 1};
    spring.response_time = 1e-3f;
    MovingBoundary boundary;
    double previous = 0;
    for (int i = 0; i < 200; ++i) {
        advance(boundary, spring, 0.01f);
        EXPECT_GE(total(boundary, 2), previous - 1e-12);
        EXPECT_LE(total(boundary, 2), 1.0 + 1e-12);
        previous = total(boundary, 2);
    }
    EXPECT_NEAR(previous, 1.0, 1e-9);
}

TEST(BoundarySpring, TheSpeedLimitHoldsAndKeepsTheDirection) {
    BoundarySpring spring;
    spring.target = {3, 4, 0};
    spring.response_time = 1e-3f;
    spring.max_speed = 0.5f;
    MovingBoundary boundary;
    for (int i = 0; i < 100; ++i) {
        advance(boundary, spring, 1e-3f);
        const auto& v = boundary.velocity;
        EXPECT_LE(std::hypot(v.x, v.y, v.z), 0.5 * (1 + 1e-6));
    }
    // Far from the target the limit is reached at once: 100 steps of 1 ms at 0.5 m/s along (3, 4).
    EXPECT_NEAR(total(boundary, 0), 0.05 * 0.6, 1e-7);
    EXPECT_NEAR(total(boundary, 1), 0.05 * 0.8, 1e-7);
}

TEST(BoundarySpring, TheDisplacementStaysExactFarFromTheOrigin) {
    // From 1000 m, 10^5 steps of 1e-8 m each: in float32 (spacing 6.1e-5 m at 1000) every step
    // would round away, leaving 1000 (1e-3 m short). The compensated pair loses only the
    // rounding of its low part (|lo| <= 3.05e-5 m, so <= 1.8e-12 m per step): <= 1.8e-7 m
    // after 10^5 steps in the worst case.
    MovingBoundary boundary;
    boundary.offset = {1000, 0, 0};
    boundary.velocity = {1e-3f, 0, 0};
    BoundarySpring spring;
    spring.target = {2000, 0, 0};
    spring.max_speed = 1e-3f;  // constant speed: always clamped to 1e-3 m/s
    for (int i = 0; i < 100000; ++i)
        advance(boundary, spring, 1e-5f);
    const double expected = 1000 + 1e5 * double(1e-3f) * double(1e-5f);
    EXPECT_NEAR(total(boundary, 0), expected, 1.8e-7);
    EXPECT_NE(total(boundary, 0), 1000.0);
}

TEST(BoundarySpring, RestsOnItsTarget) {
    MovingBoundary boundary;
    BoundarySpring spring;
    EXPECT_TRUE(at_rest(boundary, spring));
    advance(boundary, spring, 1e-3f);
    EXPECT_EQ(boundary.offset, Float3{});
    EXPECT_EQ(boundary.velocity, Float3{});
    spring.target = {0, 1, 0};
    EXPECT_FALSE(at_rest(boundary, spring));
    spring.response_time = 0.01f;
    advance(boundary, spring, 1e-3f);  // v = dt ω² T = 1e-3 · 1e4 · 1 = 10, then x = dt v
    EXPECT_NEAR(boundary.velocity.y, 10, 1e-5);
    EXPECT_NEAR(total(boundary, 1), 0.01, 1e-8);
}

TEST(MovingBoundaryParameters, AreAddedOnceWithTheirDefaultsAndRoundTrip) {
    Parameters parameters;
    parameters.add("dt", 1e-3f);
    parameters.capture_initial();  // as a restored data set's
    add_moving_boundary_parameters(parameters);
    add_moving_boundary_parameters(parameters);  // idempotent
    EXPECT_EQ(parameters.size(), 7u);
    EXPECT_TRUE(parameters.has_initial()) << "a reset of a restored data set finds them";
    EXPECT_EQ(read_boundary_spring(parameters).response_time, BoundarySpring{}.response_time);
    MovingBoundary boundary;
    boundary.offset = {1, 2, 3};
    boundary.offset_low = {1e-8f, 0, 0};
    boundary.velocity = {0, -1, 0};
    write_moving_boundary(parameters, boundary);
    const auto back = read_moving_boundary(parameters);
    EXPECT_EQ(back.offset, boundary.offset);
    EXPECT_EQ(back.offset_low, boundary.offset_low);
    EXPECT_EQ(back.velocity, boundary.velocity);
    EXPECT_TRUE(moving_boundary_problem(parameters).parameter.empty());
}

TEST(MovingBoundaryParameters, AreAtRestInADataSetWithoutThem) {
    Parameters none;
    EXPECT_TRUE(at_rest(read_moving_boundary(none), read_boundary_spring(none)));
}

TEST(MovingBoundaryParameters, TheValidatorNamesTheBadOne) {
    Parameters parameters;
    add_moving_boundary_parameters(parameters);
    parameters.set("boundary_response_time", 0.f);
    auto problem = moving_boundary_problem(parameters);
    EXPECT_EQ(problem.parameter, "boundary_response_time");
    EXPECT_EQ(problem.problem, "must be > 0 (got 0)");
    parameters.set("boundary_response_time", 0.05f);
    parameters.set("boundary_max_speed", -1.f);
    EXPECT_EQ(moving_boundary_problem(parameters).parameter, "boundary_max_speed");
    parameters.set("boundary_max_speed", 0.f);
    parameters.set("boundary_target", Float3{0, std::nanf(""), 0});
    problem = moving_boundary_problem(parameters);
    EXPECT_EQ(problem.parameter, "boundary_target");
    EXPECT_EQ(problem.problem, "must be finite (got [0, nan, 0])");
}

}  // namespace
}  // namespace viper
