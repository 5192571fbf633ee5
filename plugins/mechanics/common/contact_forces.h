#pragma once
/// @file
/// The contact-force machinery the mechanics plugins shipped with dexplan share (plugins/mechanics/*): how each
/// contact of a query may push the object (its wrench generators), the static balance of equation 2 as a
/// non-negative least-squares problem, the minimum-norm forces of equation 1, and the per-contact forces of a
/// result. Compiled into each plugin library; it depends on the SDK only.
///
/// Conventions are the SDK's (types.h, contact.h): contact points in the object frame with normals into the object,
/// body twists (v, w) with the linear part first, a contact point's velocity v + w x p.
///
/// How an environment contact of a query pushes:
/// - separating: not at all;
/// - contacting and sticking (sliding direction (0, 0) in a full mode, or no sliding direction at all in a CS-only
///   mode, and in both cases a tangential speed of its point under the twist of at most `sliding_tolerance`): any
///   force of its polyhedral friction cone (`cone_edges` edges, coefficient ObjectProperties::environment_friction);
/// - contacting and sliding: one force direction, n - mu * s, on the edge of the Coulomb cone opposite to its
///   sliding direction s (the unit tangential velocity of its point under the twist when that speed is above the
///   tolerance, else the unit vector of the mode's sign pair).
/// Robot contacts always stick, with coefficient ObjectProperties::robot_friction.

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include <dexplan/sdk/config.h>
#include <dexplan/sdk/mechanics.h>
#include <dexplan/sdk/types.h>

namespace dexplan::mechanics {

/// How one environment contact takes part in a step.
enum class ContactRole : std::uint8_t { kSeparating, kSticking, kSliding };

struct EnvironmentContactState {
  ContactRole role = ContactRole::kSeparating;
  /// Contacting in a CS-only mode: only the normal velocity is constrained (tangential motion is free).
  bool cs_only = false;
  /// The unit sliding direction of the contact point (object frame); zero unless sliding.
  Vector3 slide = Vector3::Zero();
  /// The signs of the sliding direction along the contact frame's x and y axes, for velocity constraints: the
  /// mode's pair, or (for a contact the mode calls sticking but the twist slides) the signs of the twist's tangential
  /// velocity. (0, 0) unless sliding.
  SlidingDirection signs;
};

/// The role of environment contact `i` of `query`: see the file comment.
EnvironmentContactState ClassifyEnvironmentContact(const MechanicsQuery& query, std::size_t i, double sliding_tolerance);

/// The unit tangent directions of a `cone_edges`-edge friction cone in the contact frame (FrictionConeEdges(1, n)
/// without its normal row), computed once per configuration.
class ConeTable {
 public:
  void Reset(int edges);
  int edges() const { return static_cast<int>(tangents_.cols()); }
  const Eigen::Matrix2Xd& tangents() const { return tangents_; }

 private:
  Eigen::Matrix2Xd tangents_;
};

/// The wrench generators of the contacts of a query, stacked as the columns of a 6 x columns() matrix, with the
/// columns of each contact (environment contacts first, in order, then robot contacts). Storage is reused from call
/// to call: one set per thread (ForThread()) allocates only when a query needs more columns than any before it.
class GeneratorSet {
 public:
  /// This thread's set (a plugin's DoCheckStep is const and may run on several threads at once).
  static GeneratorSet& ForThread();
  /// A second per-thread set, for checks that need two at a time.
  static GeneratorSet& SecondForThread();

  void Clear();
  /// Adds a contact that cannot push (a separating one): no columns.
  void AddNone();
  /// Adds a sticking contact: the edges of its friction cone (one column, the normal, when mu = 0), exactly the
  /// columns of dexplan::ContactWrenchGenerators(contact, mu, cones.edges()).
  void AddCone(const ContactPoint& contact, double mu, const ConeTable& cones);
  /// Adds a sliding contact: the single direction n - mu * slide.
  void AddSliding(const ContactPoint& contact, double mu, const Vector3& slide);

  Eigen::Index columns() const { return columns_; }
  std::size_t contacts() const { return begin_.size(); }
  /// The generators, 6 x columns().
  Eigen::Block<const Eigen::MatrixXd, Eigen::Dynamic, Eigen::Dynamic, true> matrix() const { return matrix_.leftCols(columns_); }
  Eigen::Index Begin(std::size_t contact) const { return begin_[contact]; }
  Eigen::Index Count(std::size_t contact) const { return count_[contact]; }
  /// W lambda, the wrench of generator weights `lambda` (without heap temporaries).
  Wrench Apply(const Eigen::Ref<const Eigen::VectorXd>& lambda) const;
  /// The object-frame force of contact `k` for generator weights `lambda`.
  Vector3 Force(std::size_t contact, const Eigen::Ref<const Eigen::VectorXd>& lambda) const;

 private:
  Eigen::Index Reserve(Eigen::Index more);
  void AddColumn(const ContactPoint& contact, const Vector3& force);
  /// ContactFrameRotation(normal), remembered for the last normal (the points of a patch share theirs).
  const Matrix3& Frame(const Vector3& normal);

  Eigen::MatrixXd matrix_ = Eigen::MatrixXd::Zero(6, 128);
  Eigen::Index columns_ = 0;
  std::vector<Eigen::Index> begin_;
  std::vector<Eigen::Index> count_;
  Vector3 frame_normal_ = Vector3::Zero();  // never a valid normal
  Matrix3 frame_ = Matrix3::Identity();
};

/// The generators of a step: every environment contact by its role, then every robot contact sticking.
/// `states` receives the role of each environment contact.
void BuildStepGenerators(const MechanicsQuery& query, const ObjectProperties& object, const ConeTable& cones,
                         double sliding_tolerance, GeneratorSet& generators,
                         std::vector<EnvironmentContactState>* states = nullptr);

/// Static balance (equation 2): non-negative weights with W lambda + external = 0, by NNLS without any penalty
/// (eps = 0). True when the residual |W lambda + external| is at most tolerance * |external|; `lambda` then holds
/// the NNLS weights.
bool SolveStaticBalance(const GeneratorSet& generators, const Wrench& external, double tolerance,
                        Eigen::VectorXd& lambda);

/// The minimum-norm balancing weights (equation 1: min |lambda|^2 subject to W lambda + external = 0 and
/// lambda >= 0), given that static balance holds. Replaces `lambda` and returns true when they are found and
/// balance within tolerance * |external|; leaves `lambda` unchanged otherwise.
///
/// Two solvers, one answer. First the dual: lambda = max(0, W^T y) for the y in R^6 maximising
/// b.y - |max(0, W^T y)|^2 / 2 (b = -external), by a semi-smooth Newton method with a backtracking line search
/// (MinimumNormWeightsDual). Every iterate's lambda satisfies the optimality conditions of equation 1 exactly for the
/// wrench it balances, so once that wrench is b within 1e-9 |b| (usually 1e-11 |b| after 2 to 4 steps), lambda is
/// the minimum-norm solution. It takes a few 6 x 6 solves and no heap memory, where SolveLsei works on all n
/// generator weights (about 50 for a box with 3 patch fingers: some 30 times slower). When the Newton iteration does
/// not get there (degenerate problems, about 1 in 100 random ones), SolveLsei decides.
bool MinimumNormWeights(const GeneratorSet& generators, const Wrench& external, double tolerance,
                        Eigen::VectorXd& lambda);
/// The dual Newton solver alone (false when it does not converge); exposed for tests.
bool MinimumNormWeightsDual(const GeneratorSet& generators, const Wrench& external, Eigen::VectorXd& lambda);
/// The SolveLsei solver alone: min |lambda|^2 s.t. W lambda = -external, lambda >= 0.
bool MinimumNormWeightsLsei(const GeneratorSet& generators, const Wrench& external, double tolerance,
                            Eigen::VectorXd& lambda);

/// Fills result.environment_forces (one per environment contact; contacts with no columns get zero) and
/// result.robot_forces from the weights, when `generators` holds the environment contacts then the robot contacts
/// of `query` in order.
void FillForces(const MechanicsQuery& query, const GeneratorSet& generators, const Eigen::Ref<const Eigen::VectorXd>& lambda,
                MechanicsResult& result);

/// The parameters every force-checking plugin here shares, and their values.
struct ForceParameters {
  int cone_edges = 4;
  double tolerance = 1e-7;
  bool minimum_norm_forces = true;
  double sliding_tolerance = 1e-3;
  ConeTable cones;

  /// Declares cone_edges, tolerance, minimum_norm_forces and (when `sliding`) sliding_tolerance.
  static void Declare(ParameterSchema& schema, bool sliding);
  void Read(const Config& config, bool sliding);
};

/// The quasi-static check (equation 2, forces by equation 1 or NNLS): shared by `quasistatic` and the first stage
/// of `quasidynamic`. Sets result.feasible and, when feasible, the forces; resulting_twist is the query's twist.
void QuasistaticCheck(const MechanicsQuery& query, const ObjectProperties& object, const ForceParameters& parameters,
                      MechanicsResult& result);

}  // namespace dexplan::mechanics
