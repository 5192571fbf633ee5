// @NAME@: a dexplan mechanics plugin, made from the dexplan mechanics template.
//
// As it stands it is a complete quasi-static check: a step is feasible when non-negative forces along the edges of
// each contact's friction pyramid (robot contacts and contacting environment contacts, all treated as sticking)
// balance the external wrench. Replace DoCheckStep with your task's mechanics. Build, then check it:
//   cmake -S . -B build && cmake --build build && ctest --test-dir build
#include <dexplan/sdk/contact.h>
#include <dexplan/sdk/mechanics.h>
#include <dexplan/sdk/solvers.h>

namespace {

class @CLASS@ : public dexplan::Mechanics {
 protected:
  // Declare every parameter: type, default, unit, range, one line of documentation.
  void DoDeclareParameters(dexplan::ParameterSchema& schema) const override {
    schema.AddInt("cone_edges", 4, "edges of the polyhedral friction cone").Range(3, 64);
    schema.AddDouble("tolerance", 1e-6, "largest wrench residual accepted as balance").Unit("N").Range(0, 1);
  }

  // Read the checked config (every declared parameter is present).
  void DoConfigure(const dexplan::Config& config) override {
    edges_ = static_cast<int>(config.GetInt("cone_edges"));
    tolerance_ = config.GetDouble("tolerance");
  }

  // Is this step physically possible, and with which contact forces? The query holds the object pose and twist,
  // the environment contacts with their mode, and the robot's point contacts (object frame, normals into the
  // object). Report the forces (object frame) per contact when feasible.
  dexplan::MechanicsResult DoCheckStep(const dexplan::MechanicsQuery& query,
                                       const dexplan::ObjectProperties& object) const override {
    std::vector<const dexplan::ContactPoint*> contacts;
    std::vector<double> friction;
    for (std::size_t i = 0; i < query.environment_contacts.size(); ++i) {
      if (!query.environment_mode.IsContacting(i)) continue;  // separating contacts carry no force
      contacts.push_back(&query.environment_contacts[i]);
      friction.push_back(object.environment_friction);
    }
    for (const auto& c : query.robot_contacts) {
      contacts.push_back(&c);
      friction.push_back(object.robot_friction);
    }
    const dexplan::Wrench external = dexplan::WorldWrenchInObjectFrame(object.external_wrench_world, query.object_pose);
    dexplan::MechanicsResult result;
    result.resulting_twist = query.object_twist;
    if (contacts.empty()) {
      result.feasible = external.norm() <= tolerance_;
      return result;
    }
    // Stack the wrench generators and solve  min |W l + F|  s.t. l >= 0.
    Eigen::MatrixXd generators(6, 0);
    std::vector<Eigen::Index> first_column;
    for (std::size_t k = 0; k < contacts.size(); ++k) {
      const Eigen::MatrixXd w = dexplan::ContactWrenchGenerators(*contacts[k], friction[k], edges_);
      first_column.push_back(generators.cols());
      generators.conservativeResize(6, generators.cols() + w.cols());
      generators.rightCols(w.cols()) = w;
    }
    const dexplan::NnlsResult nnls = dexplan::SolveNnls(generators, -external);
    result.feasible = nnls.converged && nnls.residual <= tolerance_;
    if (!result.feasible) return result;
    // Forces per contact: the sum of its edge forces.
    std::size_t k = 0;
    for (std::size_t i = 0; i < query.environment_contacts.size(); ++i) {
      if (!query.environment_mode.IsContacting(i)) {
        result.environment_forces.push_back(dexplan::Vector3::Zero());
        continue;
      }
      result.environment_forces.push_back(ForceOf(generators, nnls.x, first_column, k++));
    }
    for (std::size_t i = 0; i < query.robot_contacts.size(); ++i) {
      result.robot_forces.push_back(ForceOf(generators, nnls.x, first_column, k++));
    }
    return result;
  }

  // Optional: DoCheckRelocation decides whether the remaining contacts hold the object still while fingers move.
  // The default runs DoCheckStep with zero twist and every environment contact sticking.

 private:
  static dexplan::Vector3 ForceOf(const Eigen::MatrixXd& generators, const Eigen::VectorXd& x,
                                  const std::vector<Eigen::Index>& first, std::size_t k) {
    const Eigen::Index begin = first[k];
    const Eigen::Index end = k + 1 < first.size() ? first[k + 1] : generators.cols();
    return generators.block(0, begin, 3, end - begin) * x.segment(begin, end - begin);
  }

  int edges_ = 4;
  double tolerance_ = 1e-6;
};

}  // namespace

DEXPLAN_EXPORT_PLUGIN(@NAME@, dexplan::Mechanics, @CLASS@, "0.1.0")
