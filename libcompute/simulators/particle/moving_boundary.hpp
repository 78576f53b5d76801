// moving_boundary.hpp — the domain boundary that "move boundary" pulls (thesis §6.4).
//
// Every wall of a data set (the DEM's plane groups, the SPH tank's six faces, the domain box the
// checks and the viewer use) is displaced rigidly by one offset. The offset is pulled toward a
// target by a critically damped spring, integrated with the simulation's own steps, so the walls
// move by exactly velocity * dt per step and the contact model sees that velocity (the relative
// velocity of a wall contact is v_sphere - v_boundary). The thesis used a spring because the time
// between two skeleton updates is unknown; integrating it per step also makes a steered run
// replay bit for bit: only target changes are commands (docs/steering.md, "move boundary").
//
// The state lives in parameters, so checkpoints, reset and `print` see it:
//   boundary_target         Float3  where the spring pulls the offset (commands set this)
//   boundary_response_time  Float   tau of the spring, seconds of simulated time (> 0)
//   boundary_max_speed      Float   |velocity| limit in m/s, 0: none
//   boundary_offset(+_low)  Float3  the walls' displacement from the scene's, compensated
//   boundary_velocity       Float3  the walls' velocity
#pragma once

#include <string>

#include "libcompute/runtime/data/value.hpp"

namespace viper {

class Parameters;

struct MovingBoundary {
    Float3 offset{}, offset_low{};  // compensated: the displacement is offset + offset_low
    Float3 velocity{};
};

struct BoundarySpring {
    Float3 target{};
    float response_time = 0.05f;
    float max_speed = 0.0f;
};

// Adds the parameters above with their defaults where missing (data sets and checkpoints made
// before the boundary moved); an added parameter's initial value is its default.
void add_moving_boundary_parameters(Parameters& parameters);

// The state and the spring of a data set; a data set without the parameters has a boundary at
// rest with the default spring.
MovingBoundary read_moving_boundary(const Parameters& parameters);
BoundarySpring read_boundary_spring(const Parameters& parameters);
void write_moving_boundary(Parameters& parameters, const MovingBoundary& boundary);

// The first boundary parameter that is not valid (a non-finite vector, a response time <= 0, a
// negative speed limit) and what is wrong with it; both empty when all are valid. The data
// sets' validators report it with the data set's name.
struct ParameterProblem {
    std::string parameter, problem;
};
ParameterProblem moving_boundary_problem(const Parameters& parameters);

// At rest on its target: advancing changes nothing, so a step can skip it.
bool at_rest(const MovingBoundary& boundary, const BoundarySpring& spring);

// One step of dt (semi-implicit Euler: the velocity first, then the offset by velocity * dt):
//   a = w^2 (target - offset) - 2 w velocity,  w = min(1 / tau, 0.5 / dt)
// (critical damping: no overshoot; w never stiffer than the step can integrate), the velocity
// limited to max_speed. Host arithmetic only, so every program and the CPU references that call
// it get the same bits.
void advance(MovingBoundary& boundary, const BoundarySpring& spring, float dt);

// The displacement as one vector (for the domain box and the viewer; the kernels take both parts).
Float3 displacement(const MovingBoundary& boundary);

}  // namespace viper
