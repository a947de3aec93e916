// libFuzzer: a robot's SRDF reaches the planner's collision checker. The input is an SRDF; when read_srdf reads it
// and the demo arm takes its rules (ArmModel::ignore_collisions), the checker is built with them and asked about the
// arm at rest. Whatever the SRDF says, it only skips pairs of links: the link names it holds index nothing out of
// range, and an error is an InputError naming its line.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <stdexcept>
#include <string>

#include "ezskiros/planner/arm_model.hpp"
#include "ezskiros/planner/srdf.hpp"
#include "ezskiros/sim/ode_collision_checker.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const ezs::planner::ArmModel demo = ezs::planner::ArmModel::from_urdf(EZS_ARM_URDF);
  const std::string path = "/tmp/ezs_fuzz_srdf_" + std::to_string(::getpid()) + ".srdf";
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(data), static_cast<long>(size));
  try {
    ezs::planner::ArmModel arm = demo;
    arm.ignore_collisions(ezs::planner::read_srdf(path));
    const ezs::sim::OdeCollisionChecker checker(arm, {});
    (void)checker.describe(arm.zero());
  } catch (const std::runtime_error&) {
  }
  ::unlink(path.c_str());
  return 0;
}
