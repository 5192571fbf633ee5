#include "contact_forces.h"

#include <algorithm>
#include <cmath>

#include <dexplan/sdk/contact.h>
#include <dexplan/sdk/solvers.h>

namespace dexplan::mechanics {

namespace {

std::int8_t SignOf(double value, double dead_band) {
  if (value > dead_band) return 1;
  if (value < -dead_band) return -1;
  return 0;
}

std::int8_t SignOf(std::int8_t value) { return static_cast<std::int8_t>((value > 0) - (value < 0)); }

}  // namespace

EnvironmentContactState ClassifyEnvironmentContact(const MechanicsQuery& query, std::size_t i, double sliding_tolerance) {
  EnvironmentContactState state;
  if (!query.environment_mode.IsContacting(i)) return state;
  state.cs_only = query.environment_mode.IsCsOnly();
  const ContactPoint& contact = query.environment_contacts[i];
  const Matrix3 frame = ContactFrameRotation(contact.normal);
  const Vector3 velocity = query.object_twist.head<3>() + query.object_twist.tail<3>().cross(contact.position);
  const double tx = frame.col(0).dot(velocity);
  const double ty = frame.col(1).dot(velocity);
  const double speed = std::hypot(tx, ty);
  const bool moving = speed > sliding_tolerance;
  SlidingDirection mode_direction;
  if (!state.cs_only) {
    mode_direction.x = SignOf(query.environment_mode.sliding[i].x);
    mode_direction.y = SignOf(query.environment_mode.sliding[i].y);
  }
  if (!moving && mode_direction.IsSticking()) {
    state.role = ContactRole::kSticking;
    return state;
  }
  state.role = ContactRole::kSliding;
  if (moving) {
    state.slide = (tx * frame.col(0) + ty * frame.col(1)) / speed;
  } else {
    state.slide = (mode_direction.x * frame.col(0) + mode_direction.y * frame.col(1)).normalized();
  }
  if (!state.cs_only) {
    if (!mode_direction.IsSticking()) {
      state.signs = mode_direction;
    } else {
      // The mode says sticking but the twist slides the contact: its direction is the twist's. With the half
      // tolerance as dead band, at least one sign is non-zero (speed > tolerance).
      state.signs.x = SignOf(tx, 0.5 * sliding_tolerance);
      state.signs.y = SignOf(ty, 0.5 * sliding_tolerance);
    }
  }
  return state;
}

void ConeTable::Reset(int edges) {
  const Eigen::Matrix3Xd unit = FrictionConeEdges(1.0, edges);
  tangents_ = unit.topRows<2>();
}

GeneratorSet& GeneratorSet::ForThread() {
  thread_local GeneratorSet set;
  return set;
}

GeneratorSet& GeneratorSet::SecondForThread() {
  thread_local GeneratorSet set;
  return set;
}

void GeneratorSet::Clear() {
  columns_ = 0;
  begin_.clear();
  count_.clear();
}

Eigen::Index GeneratorSet::Reserve(Eigen::Index more) {
  const Eigen::Index needed = columns_ + more;
  if (needed > matrix_.cols()) matrix_.conservativeResize(6, std::max<Eigen::Index>(needed, 2 * matrix_.cols()));
  return columns_;
}

void GeneratorSet::AddColumn(const ContactPoint& contact, const Vector3& force) {
  matrix_.col(columns_).head<3>() = force;
  matrix_.col(columns_).tail<3>() = contact.position.cross(force);
  ++columns_;
}

const Matrix3& GeneratorSet::Frame(const Vector3& normal) {
  if (normal != frame_normal_) {
    frame_ = ContactFrameRotation(normal);
    frame_normal_ = normal;
  }
  return frame_;
}

void GeneratorSet::AddNone() {
  begin_.push_back(columns_);
  count_.push_back(0);
}

void GeneratorSet::AddCone(const ContactPoint& contact, double mu, const ConeTable& cones) {
  const Matrix3 frame = Frame(contact.normal);
  const Eigen::Index edges = mu > 0.0 ? cones.edges() : 1;
  begin_.push_back(Reserve(edges));
  count_.push_back(edges);
  if (mu > 0.0) {
    for (Eigen::Index k = 0; k < edges; ++k) {
      const Vector3 edge(mu * cones.tangents()(0, k), mu * cones.tangents()(1, k), 1.0);
      AddColumn(contact, frame * edge);
    }
  } else {
    AddColumn(contact, frame * Vector3::UnitZ());
  }
}

void GeneratorSet::AddSliding(const ContactPoint& contact, double mu, const Vector3& slide) {
  begin_.push_back(Reserve(1));
  count_.push_back(1);
  AddColumn(contact, contact.normal.normalized() - mu * slide);
}

Wrench GeneratorSet::Apply(const Eigen::Ref<const Eigen::VectorXd>& lambda) const {
  Wrench w = Wrench::Zero();
  for (Eigen::Index j = 0; j < columns_; ++j) w += lambda[j] * matrix_.col(j).head<6>();
  return w;
}

Vector3 GeneratorSet::Force(std::size_t contact, const Eigen::Ref<const Eigen::VectorXd>& lambda) const {
  // Column by column: a dynamic-size product would evaluate into a heap temporary.
  Vector3 force = Vector3::Zero();
  const Eigen::Index end = begin_[contact] + count_[contact];
  for (Eigen::Index j = begin_[contact]; j < end; ++j) force += lambda[j] * matrix_.col(j).head<3>();
  return force;
}

void BuildStepGenerators(const MechanicsQuery& query, const ObjectProperties& object, const ConeTable& cones,
                         double sliding_tolerance, GeneratorSet& generators,
                         std::vector<EnvironmentContactState>* states) {
  generators.Clear();
  if (states != nullptr) states->clear();
  for (std::size_t i = 0; i < query.environment_contacts.size(); ++i) {
    const EnvironmentContactState state = ClassifyEnvironmentContact(query, i, sliding_tolerance);
    switch (state.role) {
      case ContactRole::kSeparating: generators.AddNone(); break;
      case ContactRole::kSticking:
        generators.AddCone(query.environment_contacts[i], object.environment_friction, cones);
        break;
      case ContactRole::kSliding:
        generators.AddSliding(query.environment_contacts[i], object.environment_friction, state.slide);
        break;
    }
    if (states != nullptr) states->push_back(state);
  }
  for (const ContactPoint& contact : query.robot_contacts) generators.AddCone(contact, object.robot_friction, cones);
}

namespace {

// A quick certificate of imbalance (Farkas): a direction y with target . y > 0 that no generator has a positive
// component along. Then every non-negative combination W lambda has (W lambda) . y <= 0, so its distance to the
// target is at least target . y / |y|, and no weights balance. Tried with y = the target, its force part and its
// torque part: a grasp whose fingers all push the wrong way is rejected without solving the NNLS. Each direction
// is used only where that bound (|target|, |force part|, |torque part|) exceeds the balance threshold.
bool Separated(const Eigen::Block<const Eigen::MatrixXd, Eigen::Dynamic, Eigen::Dynamic, true>& W, const Wrench& target,
               double threshold) {
  const Vector3 force = target.head<3>(), torque = target.tail<3>();
  bool by_all = target.norm() > threshold, by_force = force.norm() > threshold, by_torque = torque.norm() > threshold;
  for (Eigen::Index i = 0; i < W.cols() && (by_all || by_force || by_torque); ++i) {
    const auto w = W.col(i);
    const double f = w.head<3>().dot(force), t = w.tail<3>().dot(torque);
    by_all = by_all && f + t <= 0.0;
    by_force = by_force && f <= 0.0;
    by_torque = by_torque && t <= 0.0;
  }
  return by_all || by_force || by_torque;
}

}  // namespace

bool SolveStaticBalance(const GeneratorSet& generators, const Wrench& external, double tolerance,
                        Eigen::VectorXd& lambda) {
  const double threshold = tolerance * external.norm();
  if (generators.columns() == 0) {
    lambda.resize(0);
    return external.norm() <= threshold;
  }
  const Wrench target = -external;
  if (Separated(generators.matrix(), target, threshold)) {
    lambda.setZero(generators.columns());
    return false;
  }
  const double r = SolveNnlsInto(generators.matrix(), target, lambda);
  // A negative value means the iteration cap was hit; the iterate is still non-negative, so its residual counts.
  const double residual = r >= 0.0 ? r : -(r + 1.0);
  return residual <= threshold;
}

bool MinimumNormWeightsDual(const GeneratorSet& generators, const Wrench& external, Eigen::VectorXd& lambda) {
  return SolveMinimumNormNonNegative(generators.matrix(), -external, lambda);
}

bool MinimumNormWeightsLsei(const GeneratorSet& generators, const Wrench& external, double tolerance,
                            Eigen::VectorXd& lambda) {
  const Eigen::Index n = generators.columns();
  if (n == 0) return external.norm() == 0.0;
  const Eigen::MatrixXd identity = Eigen::MatrixXd::Identity(n, n);
  const Eigen::MatrixXd balance = generators.matrix();
  const LseiResult lsei = SolveLsei(identity, Eigen::VectorXd::Zero(n), balance, -external, identity,
                                    Eigen::VectorXd::Zero(n));
  if (!lsei.feasible || !lsei.x.allFinite()) return false;
  const Eigen::VectorXd x = lsei.x.cwiseMax(0.0);
  if ((balance * x + external).norm() > std::max(tolerance * external.norm(), 1e-14)) return false;
  lambda = x;
  return true;
}

bool MinimumNormWeights(const GeneratorSet& generators, const Wrench& external, double tolerance,
                        Eigen::VectorXd& lambda) {
  thread_local Eigen::VectorXd dual;
  if (MinimumNormWeightsDual(generators, external, dual) &&
      (generators.Apply(dual) + external).norm() <= std::max(tolerance * external.norm(), 1e-14)) {
    lambda.swap(dual);
    return true;
  }
  return MinimumNormWeightsLsei(generators, external, tolerance, lambda);
}

void FillForces(const MechanicsQuery& query, const GeneratorSet& generators,
                const Eigen::Ref<const Eigen::VectorXd>& lambda, MechanicsResult& result) {
  const std::size_t environment = query.environment_contacts.size();
  result.environment_forces.resize(environment);
  result.robot_forces.resize(query.robot_contacts.size());
  for (std::size_t i = 0; i < environment; ++i) result.environment_forces[i] = generators.Force(i, lambda);
  for (std::size_t i = 0; i < query.robot_contacts.size(); ++i) {
    result.robot_forces[i] = generators.Force(environment + i, lambda);
  }
}

void ForceParameters::Declare(ParameterSchema& schema, bool sliding) {
  schema.AddInt("cone_edges", 4, "edges of the polyhedral friction cone of a sticking contact").Unit("1").Range(3, 64);
  schema
      .AddDouble("tolerance", 1e-7,
                 "largest force-balance residual accepted as balance, relative to the external wrench's norm")
      .Unit("1")
      .Range(0, 0.1);
  schema.AddBool("minimum_norm_forces", true,
                 "report the minimum-norm contact forces (equation 1) instead of the first balancing forces found");
  if (sliding) {
    schema
        .AddDouble("sliding_tolerance", 1e-3,
                   "tangential speed of a contact point under the twist above which a contacting contact slides")
        .Unit("m/s")
        .Min(0);
  }
}

void ForceParameters::Read(const Config& config, bool sliding) {
  cone_edges = static_cast<int>(config.GetInt("cone_edges"));
  tolerance = config.GetDouble("tolerance");
  minimum_norm_forces = config.GetBool("minimum_norm_forces");
  if (sliding) sliding_tolerance = config.GetDouble("sliding_tolerance");
  cones.Reset(cone_edges);
}

void QuasistaticCheck(const MechanicsQuery& query, const ObjectProperties& object, const ForceParameters& parameters,
                      MechanicsResult& result) {
  GeneratorSet& generators = GeneratorSet::ForThread();
  BuildStepGenerators(query, object, parameters.cones, parameters.sliding_tolerance, generators);
  const Wrench external = WorldWrenchInObjectFrame(object.external_wrench_world, query.object_pose);
  thread_local Eigen::VectorXd lambda;
  result.resulting_twist = query.object_twist;
  result.feasible = SolveStaticBalance(generators, external, parameters.tolerance, lambda);
  if (!result.feasible || !query.need_forces) return;
  if (parameters.minimum_norm_forces) MinimumNormWeights(generators, external, parameters.tolerance, lambda);
  FillForces(query, generators, lambda, result);
}

}  // namespace dexplan::mechanics
