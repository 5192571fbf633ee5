#pragma once
/// @file
/// How executable a plan is: its duration, how hard it accelerates, how far its forces are from slipping. Level 3
/// is judged by these, before (the search's plan, timed at fixed speeds as the optimizer template times it) and
/// after (the optimizer's plan with its own timing); `dexplan bench` reports them.

#include <optional>

#include "dexplan/plan/plan.h"
#include "dexplan/sdk/mechanics.h"
#include "dexplan/sdk/robot.h"
#include "dexplan/sdk/timing.h"

namespace dexplan {

/// The metrics of `plan` (its steps, joints and recorded forces) under `timing`. @pre timing has one entry per step.
TrajectoryMetrics MeasureTrajectory(const Plan& plan, const StepTiming& timing, const Robot& robot,
                                    const ObjectProperties& object);

/// The plan's own timing (Plan::step_times and relocation_times), or none when it is not timed.
std::optional<StepTiming> PlanTiming(const Plan& plan);

}  // namespace dexplan
