// recording_simulator.hpp — a small concrete Simulator for the specifications: its steps and
// hooks record what they see.
//
// Data: data set "lab" (active) with parameters gravity = (0, -9.81, 0) and time_step = 0.5 and a
// group "spheres" of 4 objects (radius = 1, 2, 3, 4; position = (i, 0, 0); velocity = (1, 0, 0));
// data set "empty" with gravity = (0, 0, 0), time_step = 1 and no spheres. Both capture their
// initial state.
//
// Steps: "a", "b", "c" append their name to log(); "integrate" does position += velocity *
// time_step; "begin"/"end" bracket an iteration (in_iteration(), and "end" checks that gravity.y
// read by "begin" did not change in between); "explode" throws viper::Error("boom").
#pragma once

#include <atomic>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "libcompute/runtime/error.hpp"
#include "libcompute/runtime/simulator/simulator.hpp"

namespace viper::test {

class RecordingSimulator : public Simulator {
  public:
    RecordingSimulator() : Simulator("recording") {
        DataSet& lab = data_sets().add("lab");
        lab.parameters().add("gravity", Float3{0, -9.81f, 0});
        lab.parameters().add("time_step", 0.5f);
        ObjectGroup& spheres = lab.add_group("spheres", ObjectType::Sphere, 4);
        spheres.add_attribute("radius", ElementType::Float, 1.0f);
        spheres.add_attribute("position", ElementType::Float3, Float3{});
        spheres.add_attribute("velocity", ElementType::Float3, Float3{1, 0, 0});
        for (std::size_t i = 0; i < 4; ++i) {
            spheres.attribute("radius").set(i, static_cast<float>(i + 1));
            spheres.attribute("position").set(i, Float3{static_cast<float>(i), 0, 0});
        }
        lab.capture_initial();

        DataSet& empty = data_sets().add("empty");
        empty.parameters().add("gravity", Float3{});
        empty.parameters().add("time_step", 1.0f);
        empty.add_group("spheres", ObjectType::Sphere, 0)
            .add_attribute("radius", ElementType::Float, 1.0f);
        empty.capture_initial();

        for (const char* name : {"a", "b", "c"}) {
            control_sequence().register_step(name, [this, name] { log_.emplace_back(name); });
        }
        control_sequence().register_step("integrate", [this] { integrate(); });
        control_sequence().register_step("begin", [this] {
            in_iteration_.store(true);
            gravity_at_begin_ = gravity_y();
        });
        control_sequence().register_step("end", [this] {
            if (gravity_y() != gravity_at_begin_) {
                torn_reads_.fetch_add(1);
            }
            in_iteration_.store(false);
        });
        control_sequence().register_step("explode", [] { throw Error("boom"); });
        control_sequence().program({"a", "b"});
    }
    ~RecordingSimulator() override { shutdown(); }

    // Read these from the test thread only after a wait function said the simulator is idle,
    // or without a thread.
    const std::vector<std::string>& log() const { return log_; }
    void clear_log() { log_.clear(); }
    void note(std::string text) { log_.push_back(std::move(text)); }  // from commands
    const std::vector<std::pair<std::string, std::size_t>>& objects_changed() const {
        return objects_changed_;
    }
    const std::vector<std::string>& parameters_changed() const { return parameters_changed_; }
    int data_set_switches() const { return data_set_switches_; }
    int resets() const { return resets_; }

    // Safe from any thread.
    const std::vector<std::string>& command_hooks() const { return command_hooks_; }
    bool in_iteration() const { return in_iteration_.load(); }
    int torn_reads() const { return torn_reads_.load(); }
    std::uint64_t device_finishes() const { return device_finishes_.load(); }
    void fail_device_work() { fail_device_work_.store(true); }

    float gravity_y() const { return data_sets().active().parameters().as<float>("gravity.y"); }
    float time_step() const { return data_sets().active().parameters().as<float>("time_step"); }
    Attribute& spheres(const char* attribute) {
        return data_sets().active().group("spheres").attribute(attribute);
    }

  protected:
    void finish_device_work() override {
        device_finishes_.fetch_add(1);
        if (fail_device_work_.load()) {
            throw Error("device lost");
        }
    }
    void on_objects_changed(ObjectGroup& group) override {
        objects_changed_.emplace_back(group.name(), group.size());
    }
    void before_commands() override {
        command_hooks_.push_back("before@" + std::to_string(iteration()));
    }
    void after_commands() override {
        command_hooks_.push_back("after@" + std::to_string(iteration()));
    }
    void on_data_set_switched() override { ++data_set_switches_; }
    void on_reset() override { ++resets_; }
    void on_parameter_changed(const std::string& name) override {
        parameters_changed_.push_back(name);
    }

  private:
    void integrate() {
        Attribute& position = spheres("position");
        const Attribute& velocity = spheres("velocity");
        const float dt = time_step();
        const auto lock = position.lock();
        for (std::size_t i = 0; i < position.size(); ++i) {
            Float3& p = position.at<Float3>(i);
            const Float3& v = velocity.at<Float3>(i);
            p = Float3{p.x + v.x * dt, p.y + v.y * dt, p.z + v.z * dt};
        }
        position.mark_all_dirty();
    }

    std::vector<std::string> log_;
    std::vector<std::string> command_hooks_;  // "before@<iteration>", "after@<iteration>"
    std::vector<std::pair<std::string, std::size_t>> objects_changed_;
    std::vector<std::string> parameters_changed_;
    int data_set_switches_ = 0;
    int resets_ = 0;
    float gravity_at_begin_ = 0;
    std::atomic<bool> in_iteration_{false};
    std::atomic<int> torn_reads_{0};
    std::atomic<std::uint64_t> device_finishes_{0};
    std::atomic<bool> fail_device_work_{false};
};

}  // namespace viper::test
