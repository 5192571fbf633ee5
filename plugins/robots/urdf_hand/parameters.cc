#include "parameters.h"

#include <utility>

#include <Eigen/Core>

namespace urdf_hand {

void DeclareParameters(dexplan::ParameterSchema& schema) {
  schema.AddString("urdf", "", "the hand's URDF file, relative to the task file; there is no default hand")
      .Required();
  schema.AddVector("base_pose", (Eigen::VectorXd(7) << 0, 0, 0, 0, 0, 0, 1).finished(),
                   "world pose [x y z qx qy qz qw] of the URDF root link")
      .Unit("task units")
      .Size(7)
      .Range(-1e9, 1e9);
  schema.AddDouble("scale", 1.0, "task units per URDF metre (100 when the task is in centimetres)")
      .Unit("task units/m")
      .Range(1e-6, 1e9);
  dexplan::ParameterSchema tip;
  tip.AddString("link", "", "the URDF link of the fingertip").Required();
  tip.AddVector("point", Eigen::Vector3d::Zero(),
                "in the link's frame: the tip sphere's centre (touch: sphere), or the one point that touches, on "
                "the tip's surface (touch: end)")
      .Unit("m")
      .Size(3)
      .Range(-100, 100);
  tip.AddDouble("radius", 0.01, "tip radius: its contact patch and its collision sphere").Unit("m").Range(1e-9, 100);
  tip.AddString("touch", "sphere",
                "sphere: the tip touches with any point of its sphere (centre one radius outside the contact); "
                "end: only with `point`, which is put on the contact")
      .Choices({"sphere", "end"});
  tip.AddString("model", "point", "contact force model: the point itself, or 3 points on the tip radius")
      .Choices({"point", "patch"});
  tip.AddVector("rest", Eigen::VectorXd(), "the finger's joints when it touches nothing, in chain order (empty: 0 "
                                           "clamped into the limits); it must be clear of the scene")
      .Unit("rad or m")
      .Range(-1e6, 1e6);
  schema.AddMapList("fingertips", std::move(tip),
                    "one entry per finger, finger 0 first: its tip link, point, radius, model, rest joints")
      .Required();
  dexplan::ParameterSchema value;
  value.AddString("joint", "", "a URDF joint no fingertip's chain moves").Required();
  value.AddDouble("value", 0.0, "its value (rad for revolute joints, m for prismatic ones)").Unit("rad or m").Range(-1e6, 1e6);
  schema.AddMapList("joint_values", std::move(value),
                    "values of the joints no finger moves (default: 0 clamped into the joint's limits)");
  dexplan::ParameterSchema pair;
  pair.AddString("a", "", "a URDF link").Required();
  pair.AddString("b", "", "another URDF link").Required();
  schema.AddMapList("allowed_collisions", std::move(pair),
                    "link pairs exempt from self-collision (links joined by a joint always are)");
  schema.AddDouble("contact_force", 1.0, "joint export: desired contact force (appendix equation 7)").Unit("N").Range(0.0, 1e6);
  schema.AddDouble("contact_stiffness", 1000.0,
                   "joint export: finger stiffness; a contact is commanded force/stiffness inside the object")
      .Unit("N/m")
      .Range(1e-9, 1e12);
  schema.AddDouble("relocation_lift", 0.02, "relocation: a finger lifts off and approaches along the normal by this")
      .Unit("m")
      .Range(0.0, 100.0);
  schema.AddDouble("relocation_resolution", 0.05, "relocation: joint-space spacing of the samples checked")
      .Unit("rad")
      .Range(1e-4, 1.0);
  schema.AddInt("relocation_search_iterations", 2000,
                "relocation: most RRTConnect iterations for one finger's travel (a count, not a time, so that a "
                "plan does not depend on the machine's speed)")
      .Range(0, 10000000);
  schema.AddInt("reach_samples", 20000, "joint samples per finger for its reach grid and IK seeds").Range(100, 10000000);
}

}  // namespace urdf_hand
