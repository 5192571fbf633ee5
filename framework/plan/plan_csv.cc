#include "dexplan/plan/plan_csv.h"

#include <charconv>
#include <cmath>

namespace dexplan {

namespace {

void AppendNumber(std::string& out, double v) {
  if (std::isnan(v)) {
    out += "nan";
    return;
  }
  if (std::abs(v) < 1e-6) v = 0.0;
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof(buf), v);
  out.append(buf, r.ptr);
}

}  // namespace

std::string OutputCsv(const Plan& plan) {
  std::string out;
  auto row = [&](std::size_t i) {
    const PlanStep& s = plan.steps[i];
    bool first = true;
    auto put = [&](double v) {
      if (!first) out += ", ";
      first = false;
      AppendNumber(out, v);
    };
    for (const auto& finger : s.robot_contacts.fingers) {
      if (finger) {
        for (int k = 0; k < 3; ++k) put(finger->position[k]);
        for (int k = 0; k < 3; ++k) put(finger->normal[k]);
      } else {
        for (int k = 0; k < 3; ++k) put(std::nan(""));
        for (int k = 0; k < 3; ++k) put(0.0);
      }
    }
    const Vector7 pose = s.object_pose.ToVector();
    for (int k = 0; k < 7; ++k) put(pose[k]);
    out += "\n";
  };
  for (std::size_t i = 0; i < plan.steps.size(); ++i) {
    if (plan.steps[i].relocation) {
      if (i == 0) continue;  // placing the first fingers is not a pause
      for (int k = 0; k < 5; ++k) row(i);
    } else {
      row(i);
    }
  }
  return out;
}

std::string ExecutionCsv(const Plan& plan) {
  // A timed plan (Level 3) leads with the time of each row: a relocation's travelling rows evenly over its finger
  // travel, which ends at the relocation step's time.
  const bool timed = !plan.step_times.empty() && plan.step_times.size() == plan.steps.size();
  std::vector<double> row_times;
  if (timed) {
    const auto& steps = plan.execution.steps;
    for (std::size_t r = 0; r < steps.size();) {
      std::size_t end = r;
      while (end < steps.size() && steps[end] == steps[r] && plan.execution.travelling[end]) ++end;
      const auto i = static_cast<std::size_t>(steps[r]);
      const double t = i < plan.step_times.size() ? plan.step_times[i] : 0.0;
      const double travel = i < plan.relocation_times.size() ? plan.relocation_times[i] : 0.0;
      const std::size_t waypoints = end - r;
      for (std::size_t k = 0; k < waypoints; ++k) {
        row_times.push_back(t - travel + travel * static_cast<double>(k + 1) / static_cast<double>(waypoints + 1));
      }
      if (end < steps.size()) row_times.push_back(t);  // the step's own row
      r = end + 1;
    }
  }
  std::string out = timed ? "t,step,travelling" : "step,travelling";
  for (const auto& name : plan.execution.joints.joint_names) out += "," + name;
  out += "\n";
  for (std::size_t r = 0; r < plan.execution.joints.positions.size(); ++r) {
    if (timed) {
      AppendNumber(out, r < row_times.size() ? row_times[r] : plan.step_times.back());
      out += ",";
    }
    out += std::to_string(plan.execution.steps[r]) + (plan.execution.travelling[r] ? ",1" : ",0");
    const VectorX& q = plan.execution.joints.positions[r];
    for (Eigen::Index k = 0; k < q.size(); ++k) {
      out += ",";
      AppendNumber(out, q[k]);
    }
    out += "\n";
  }
  return out;
}

}  // namespace dexplan
