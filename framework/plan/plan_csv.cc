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
  std::string out = "step,travelling";
  for (const auto& name : plan.execution.joints.joint_names) out += "," + name;
  out += "\n";
  for (std::size_t r = 0; r < plan.execution.joints.positions.size(); ++r) {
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
