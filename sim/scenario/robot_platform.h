#pragma once

// The Robotarium platforms a robot experiment can emulate (scenario field
// robot.platform), each the conventions of one simulator: the certificates'
// formulation and parameters, the wheel base and the checks.
// docs/robotarium_emulation.md has every value with the file and function
// of the simulator it comes from.
//
// robotarium-matlab is the MATLAB simulator version the authors' scripts
// ship with, its certificates built with the values the authors pass; it is
// the default. robotarium-python is the Python simulator 2.x with its
// functions' defaults. Every field stays overridable: the file's own fields
// and --set apply after the platform.

#include <herdbench/control/barrier_certificate.h>
#include <herdbench/sim/scenario/robot_scenario.h>

namespace herdbench {

/// Sets every field a platform names to `platform`'s value (and
/// robot.platform itself); other fields are left as they are.
void ApplyRobotPlatform(RobotPlatform platform, ScenarioRobot& robot,
                        ScenarioBarrier& barrier);

/// The certificates' options a barrier section gives (what the robot loop
/// builds its certificates with).
SingleIntegratorBarrierOptions SingleIntegratorOptionsOf(
    const ScenarioBarrier& barrier);
UnicycleBarrierOptions UnicycleOptionsOf(const ScenarioBarrier& barrier);

}  // namespace herdbench
