// libFuzzer: a robot description reaches the planner and the simulation. The input is a URDF; when ArmModel reads
// it, the arm gets ezskiros's gripper where it has no fingers (as `run` does), its inverse kinematics is asked for
// a pose it can reach, and the ODE world is built with it and driven along a short trajectory. Whatever from_urdf
// lets through must plan and simulate without a signal: ODE asserts on a zero joint axis, a negative size, a far
// origin or a huge mass, which planner/src/urdf_values.cpp refuses first.
#include <unistd.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <random>
#include <stdexcept>
#include <string>

#include "ezskiros/planner/arm_model.hpp"
#include "ezskiros/planner/trajectory.hpp"
#include "ezskiros/sim/sim_world.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = "/tmp/ezs_fuzz_urdf_" + std::to_string(::getpid()) + ".urdf";
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(data), static_cast<long>(size));
  try {
    ezs::planner::ArmModel arm = ezs::planner::ArmModel::from_urdf(path);
    if (arm.finger_limits().empty()) arm.mount_parallel_gripper();
    ezs::planner::Joints start(arm.dof()), there(arm.dof());
    for (int i = 0; i < arm.dof(); ++i) {
      const auto& l = arm.limits()[static_cast<std::size_t>(i)];
      start[i] = std::clamp(0.0, l.lower, l.upper);
      there[i] = l.lower + 0.25 * (l.upper - l.lower);
    }
    std::mt19937_64 rng(1);
    (void)arm.ik(arm.fk(there), start, rng, 2);
    ezs::sim::SimWorld world(arm, {}, start);
    world.follow(ezs::planner::Trajectory({start, there}, arm.limits()));
    world.run_for(0.2);
  } catch (const std::runtime_error&) {
  }
  ::unlink(path.c_str());
  return 0;
}
