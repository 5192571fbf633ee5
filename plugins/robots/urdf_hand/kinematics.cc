#include "kinematics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include <Eigen/Cholesky>
#include <ceres/ceres.h>

#include <dexplan/sdk/random.h>

namespace urdf_hand {

namespace {

using dexplan::ConfigError;

double SampleLower(double lo) { return std::isfinite(lo) ? lo : -M_PI; }
double SampleUpper(double hi) { return std::isfinite(hi) ? hi : M_PI; }

std::string Nearest(const std::string& wrong, const std::vector<std::string>& names) {
  const std::string near = dexplan::SuggestNearest(wrong, names);
  return near.empty() ? std::string() : "; did you mean '" + near + "'?";
}

}  // namespace

// --- ReachGrid ----------------------------------------------------------------------------------------------------

ReachGrid::ReachGrid(const std::vector<Vector3>& points, int cells) {
  if (points.empty()) return;
  Vector3 lo = points.front(), hi = points.front();
  for (const Vector3& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double longest = (hi - lo).maxCoeff();
  cell_ = longest > 0 ? longest / std::max(1, cells) : 1e-6;
  // One cell of margin on each side for the dilation.
  origin_ = lo - Vector3::Constant(1.5 * cell_);
  for (int a = 0; a < 3; ++a) dims_[a] = static_cast<int>(std::ceil((hi[a] - origin_[a]) / cell_)) + 2;
  std::vector<bool> seen(static_cast<std::size_t>(dims_.prod()), false);
  auto index = [&](int x, int y, int z) { return (static_cast<std::size_t>(z) * dims_[1] + y) * dims_[0] + x; };
  for (const Vector3& p : points) {
    const Eigen::Vector3i c = ((p - origin_) / cell_).array().floor().cast<int>();
    seen[index(c.x(), c.y(), c.z())] = true;
  }
  occupied_.assign(seen.size(), false);
  for (int z = 0; z < dims_[2]; ++z) {
    for (int y = 0; y < dims_[1]; ++y) {
      for (int x = 0; x < dims_[0]; ++x) {
        if (!seen[index(x, y, z)]) continue;
        for (int dz = -1; dz <= 1; ++dz) {
          for (int dy = -1; dy <= 1; ++dy) {
            for (int dx = -1; dx <= 1; ++dx) {
              const int nx = x + dx, ny = y + dy, nz = z + dz;
              if (nx < 0 || ny < 0 || nz < 0 || nx >= dims_[0] || ny >= dims_[1] || nz >= dims_[2]) continue;
              occupied_[index(nx, ny, nz)] = true;
            }
          }
        }
      }
    }
  }
}

bool ReachGrid::MayReach(const Vector3& p) const {
  if (occupied_.empty() || !p.allFinite()) return false;
  const Vector3 c = (p - origin_) / cell_;
  for (int a = 0; a < 3; ++a) {
    if (!(c[a] >= 0.0) || !(c[a] < dims_[a])) return false;
  }
  const auto x = static_cast<std::size_t>(c.x()), y = static_cast<std::size_t>(c.y()),
             z = static_cast<std::size_t>(c.z());
  return occupied_[(z * static_cast<std::size_t>(dims_[1]) + y) * static_cast<std::size_t>(dims_[0]) + x];
}

std::size_t ReachGrid::marked() const { return static_cast<std::size_t>(std::count(occupied_.begin(), occupied_.end(), true)); }

// --- Kinematics ---------------------------------------------------------------------------------------------------

Kinematics::Kinematics(Model model, std::vector<FingertipSpec> tips, const std::vector<JointValueSpec>& values,
                       const dexplan::SourceLocation& where, int samples_per_finger)
    : model_(std::move(model)) {
  const std::string& file = model_.file;
  if (tips.empty()) throw ConfigError(where, "'fingertips' is empty: name at least one fingertip link of " + file);
  const std::size_t n_joints = model_.joints.size();
  owner_.assign(n_joints, -1);
  // Which chains use each joint.
  std::vector<int> users(n_joints, 0);
  for (std::size_t f = 0; f < tips.size(); ++f) {
    const FingertipSpec& tip = tips[f];
    Finger finger;
    finger.tip_name = tip.link;
    finger.tip_link = model_.FindLink(tip.link);
    if (finger.tip_link < 0) {
      throw ConfigError(tip.where, "fingertip link '" + tip.link + "' is not in " + file + Nearest(tip.link, model_.LinkNames()));
    }
    if (!(tip.radius > 0)) {
      throw ConfigError(tip.where, "fingertip '" + tip.link + "' has radius " + std::to_string(tip.radius) + "; it must be > 0");
    }
    for (std::size_t g = 0; g < f; ++g) {
      const Finger& other = fingers_[g];
      if (model_.IsAncestor(other.tip_link, finger.tip_link) || model_.IsAncestor(finger.tip_link, other.tip_link)) {
        throw ConfigError(tip.where, "fingertips '" + other.tip_name + "' and '" + tip.link + "' are on one chain of " +
                                         file + " (one is at or below the other); each fingertip needs a chain of its own");
      }
    }
    finger.point = tip.point;
    finger.radius = tip.radius;
    finger.patch = tip.patch;
    for (const int j : model_.PathTo(finger.tip_link)) ++users[static_cast<std::size_t>(j)];
    fingers_.push_back(std::move(finger));
  }
  // A finger's own joints: moving, not mimic, used by its chain alone.
  for (std::size_t f = 0; f < fingers_.size(); ++f) {
    Finger& finger = fingers_[f];
    for (const int j : model_.PathTo(finger.tip_link)) {
      const Joint& joint = model_.joints[static_cast<std::size_t>(j)];
      if (joint.Moves() && joint.mimic < 0 && users[static_cast<std::size_t>(j)] == 1) {
        finger.joints.push_back(j);
        owner_[static_cast<std::size_t>(j)] = static_cast<int>(f);
      }
    }
    if (finger.joints.empty()) {
      throw ConfigError(tips[f].where, "fingertip '" + finger.tip_name + "' has no moving joint of its own in " + file +
                                           " (every joint above it is fixed, a mimic, or shared with another finger)");
    }
    finger.offset = num_joints_;
    num_joints_ += finger.size();
  }
  // Fixed values: zero clamped into the limits, then joint_values.
  fixed_ = VectorX::Zero(static_cast<Eigen::Index>(n_joints));
  for (std::size_t j = 0; j < n_joints; ++j) {
    const Joint& joint = model_.joints[j];
    fixed_[static_cast<Eigen::Index>(j)] = std::clamp(0.0, joint.lower, joint.upper);
  }
  for (const JointValueSpec& v : values) {
    const int j = model_.FindJoint(v.joint);
    if (j < 0) throw ConfigError(v.where, "joint '" + v.joint + "' is not in " + file + Nearest(v.joint, model_.JointNames()));
    const Joint& joint = model_.joints[static_cast<std::size_t>(j)];
    if (owner_[static_cast<std::size_t>(j)] >= 0) {
      throw ConfigError(v.where, "joint '" + v.joint + "' is moved by fingertip '" +
                                     fingers_[static_cast<std::size_t>(owner_[static_cast<std::size_t>(j)])].tip_name +
                                     "'s chain; joint_values sets only joints no finger moves");
    }
    if (joint.mimic >= 0) throw ConfigError(v.where, "joint '" + v.joint + "' is a mimic joint; set its master instead");
    if (!joint.Moves()) throw ConfigError(v.where, "joint '" + v.joint + "' is fixed in " + file + "; it has no value to set");
    if (v.value < joint.lower || v.value > joint.upper) {
      throw ConfigError(v.where, "joint '" + v.joint + "' = " + std::to_string(v.value) + " is outside its limits [" +
                                     std::to_string(joint.lower) + ", " + std::to_string(joint.upper) + "] in " + file);
    }
    fixed_[j] = v.value;
  }
  for (std::size_t j = 0; j < n_joints; ++j) {
    const Joint& joint = model_.joints[j];
    if (joint.mimic >= 0 && owner_[static_cast<std::size_t>(joint.mimic)] < 0) {
      fixed_[static_cast<Eigen::Index>(j)] = joint.multiplier * fixed_[joint.mimic] + joint.offset;
    }
  }
  // Each finger's chain as steps, its limits and rest joints.
  for (std::size_t f = 0; f < fingers_.size(); ++f) {
    Finger& finger = fingers_[f];
    std::vector<Step> steps;
    for (const int j : model_.PathTo(finger.tip_link)) {
      const Joint& joint = model_.joints[static_cast<std::size_t>(j)];
      Step s;
      s.joint = j;
      s.constant = fixed_[j];
      s.type = joint.type;
      s.r = joint.origin.linear();
      s.t = joint.origin.translation();
      s.axis = joint.axis;
      Eigen::Matrix3d k;
      k << 0, -joint.axis.z(), joint.axis.y(), joint.axis.z(), 0, -joint.axis.x(), -joint.axis.y(), joint.axis.x(), 0;
      s.rk = s.r * k;
      s.rk2 = s.r * k * k;
      const auto own = std::find(finger.joints.begin(), finger.joints.end(), j);
      if (own != finger.joints.end()) {
        s.dof = static_cast<int>(own - finger.joints.begin());
        s.constant = 0.0;
      } else if (joint.mimic >= 0) {
        const int owner = owner_[static_cast<std::size_t>(joint.mimic)];
        if (owner >= 0 && owner != static_cast<int>(f)) {
          throw ConfigError(tips[f].where, "joint '" + joint.name + "' on fingertip '" + finger.tip_name +
                                               "'s chain mimics joint '" + model_.joints[static_cast<std::size_t>(joint.mimic)].name +
                                               "' of fingertip '" + fingers_[static_cast<std::size_t>(owner)].tip_name +
                                               "'; fingers must move independently");
        }
        if (owner == static_cast<int>(f)) {
          s.dof = static_cast<int>(std::find(finger.joints.begin(), finger.joints.end(), joint.mimic) - finger.joints.begin());
          s.factor = joint.multiplier;
          s.constant = joint.offset;
        }
      }
      steps.push_back(s);
    }
    if (std::count_if(steps.begin(), steps.end(), [](const Step& s) { return s.dof >= 0; }) > kMaxChainJoints) {
      throw ConfigError(tips[f].where, "fingertip '" + finger.tip_name + "'s chain has more than " +
                                           std::to_string(kMaxChainJoints) + " moving joints");
    }
    steps_.push_back(std::move(steps));
    const auto n = static_cast<Eigen::Index>(finger.size());
    finger.lower.resize(n);
    finger.upper.resize(n);
    finger.rest.resize(n);
    for (Eigen::Index k = 0; k < n; ++k) {
      const Joint& joint = model_.joints[static_cast<std::size_t>(finger.joints[static_cast<std::size_t>(k)])];
      finger.lower[k] = joint.lower;
      finger.upper[k] = joint.upper;
      finger.rest[k] = std::clamp(0.0, joint.lower, joint.upper);
    }
    const VectorX& rest = tips[f].rest;
    if (rest.size() > 0) {
      if (rest.size() != n) {
        throw ConfigError(tips[f].where, "the rest of fingertip '" + finger.tip_name + "' has " +
                                             std::to_string(rest.size()) + " values; its finger has " + std::to_string(n) +
                                             " joints (" + [&] {
                                               std::string names;
                                               for (const int j : finger.joints) names += (names.empty() ? "" : ", ") + model_.joints[static_cast<std::size_t>(j)].name;
                                               return names;
                                             }() + ")");
      }
      for (Eigen::Index k = 0; k < n; ++k) {
        if (!(rest[k] >= finger.lower[k] && rest[k] <= finger.upper[k])) {
          throw ConfigError(tips[f].where, "the rest of fingertip '" + finger.tip_name + "' puts joint '" +
                                               model_.joints[static_cast<std::size_t>(finger.joints[static_cast<std::size_t>(k)])].name +
                                               "' at " + std::to_string(rest[k]) + ", outside its limits [" +
                                               std::to_string(finger.lower[k]) + ", " + std::to_string(finger.upper[k]) + "]");
        }
      }
      finger.rest = rest;
    }
  }
  // The reach grids and IK seeds: sampled joints, deterministic.
  for (std::size_t f = 0; f < fingers_.size(); ++f) {
    Finger& finger = fingers_[f];
    dexplan::Rng rng(0x5eed0000u + f);
    std::vector<Vector3> points;
    points.reserve(static_cast<std::size_t>(samples_per_finger) + 1);
    points.push_back(Tip(static_cast<int>(f), finger.rest));
    const int keep_every = std::max(1, samples_per_finger / 512);
    for (int s = 0; s < samples_per_finger; ++s) {
      VectorX q(finger.size());
      for (Eigen::Index k = 0; k < q.size(); ++k) q[k] = rng.Uniform(SampleLower(finger.lower[k]), SampleUpper(finger.upper[k]));
      points.push_back(Tip(static_cast<int>(f), q));
      if (s % keep_every == 0) {
        finger.seed_joints.push_back(q);
        finger.seed_points.push_back(points.back());
      }
    }
    const int cells = finger.size() <= 1 ? 400 : finger.size() == 2 ? 120 : 40;
    finger.reach = ReachGrid(points, cells);
  }
}

std::vector<std::string> Kinematics::JointNames() const {
  std::vector<std::string> names;
  for (const Finger& f : fingers_) {
    for (const int j : f.joints) names.push_back(model_.joints[static_cast<std::size_t>(j)].name);
  }
  return names;
}

VectorX Kinematics::Rest() const {
  VectorX q(num_joints_);
  for (const Finger& f : fingers_) q.segment(f.offset, f.size()) = f.rest;
  return q;
}

Vector3 Kinematics::Tip(int f, const Eigen::Ref<const VectorX>& q, Jacobian* jacobian) const {
  const auto& steps = steps_[static_cast<std::size_t>(f)];
  const Finger& finger = fingers_[static_cast<std::size_t>(f)];
  // The frame down the chain as a rotation and a translation (cheaper than 4 x 4 products), each joint's motion
  // from its precomputed parts (Step).
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Vector3 position = Vector3::Zero();
  // Each moving joint's world axis and origin, for the Jacobian.
  Eigen::Matrix<double, 3, kMaxChainJoints> axes, origins;
  int contributions[kMaxChainJoints];
  double factors[kMaxChainJoints];
  int n = 0;
  for (const Step& s : steps) {
    const double value = s.dof >= 0 ? s.factor * q[s.dof] + s.constant : s.constant;
    position += rotation * s.t;
    if (jacobian != nullptr && s.dof >= 0) {
      axes.col(n) = rotation * (s.r * s.axis);
      origins.col(n) = position;
      contributions[n] = s.type == Joint::Type::kPrismatic ? -(s.dof + 1) : s.dof + 1;
      factors[n] = s.factor;
      ++n;
    }
    switch (s.type) {
      case Joint::Type::kRevolute:
      case Joint::Type::kContinuous: {
        const double sine = std::sin(value), versine = 1.0 - std::cos(value);
        rotation = rotation * (s.r + sine * s.rk + versine * s.rk2);
        break;
      }
      case Joint::Type::kPrismatic:
        position += rotation * (s.r * (value * s.axis));
        rotation = rotation * s.r;
        break;
      case Joint::Type::kFixed:
        rotation = rotation * s.r;
        break;
    }
  }
  const Vector3 p = position + rotation * finger.point;
  if (jacobian != nullptr) {
    jacobian->setZero(3, finger.size());
    for (int k = 0; k < n; ++k) {
      const bool prismatic = contributions[k] < 0;
      const int dof = std::abs(contributions[k]) - 1;
      const Vector3 column = prismatic ? Vector3(axes.col(k)) : Vector3(axes.col(k).cross(p - origins.col(k)));
      jacobian->col(dof) += factors[k] * column;
    }
  }
  return p;
}

VectorX Kinematics::ModelValues(const VectorX& hand_joints) const {
  VectorX v = fixed_;
  for (const Finger& f : fingers_) {
    for (int k = 0; k < f.size(); ++k) v[f.joints[static_cast<std::size_t>(k)]] = hand_joints[f.offset + k];
  }
  for (std::size_t j = 0; j < model_.joints.size(); ++j) {
    const Joint& joint = model_.joints[j];
    if (joint.mimic >= 0 && owner_[static_cast<std::size_t>(joint.mimic)] >= 0) {
      v[static_cast<Eigen::Index>(j)] = joint.multiplier * v[joint.mimic] + joint.offset;
    }
  }
  return v;
}

std::vector<Transform> Kinematics::LinkFrames(const VectorX& model_values) const {
  std::vector<Transform> frames(model_.links.size(), Transform::Identity());
  // Links are stored depth first, so a link's parent comes before it.
  for (std::size_t l = 0; l < model_.links.size(); ++l) {
    const int j = model_.links[l].parent_joint;
    if (j < 0) continue;
    const Joint& joint = model_.joints[static_cast<std::size_t>(j)];
    frames[l] = frames[static_cast<std::size_t>(joint.parent_link)] * joint.Motion(model_values[j]);
  }
  return frames;
}

bool Kinematics::WithinLimits(int f, const VectorX& q) const {
  const Finger& finger = fingers_[static_cast<std::size_t>(f)];
  if (q.size() != finger.size() || !q.allFinite()) return false;
  return ((q - finger.lower).array() >= -1e-12).all() && ((finger.upper - q).array() >= -1e-12).all();
}

std::optional<VectorX> Kinematics::SolveDls(int f, const Vector3& target, const VectorX& seed,
                                            const IkOptions& options, VectorX* end, double* residual) const {
  const Finger& finger = fingers_[static_cast<std::size_t>(f)];
  FingerJoints q = seed.cwiseMax(finger.lower).cwiseMin(finger.upper);
  Jacobian j;
  Vector3 p = Tip(f, q, &j);
  double error = (target - p).norm();
  double lambda = 1e-3;
  const Eigen::Index n = q.size();
  double error_before = error;  // 10 iterations ago, to stop when stuck
  for (int it = 0; it < options.max_iterations; ++it) {
    if (error <= options.tolerance) break;
    if (it % 10 == 9) {
      if (error > 0.9 * error_before) break;  // stuck: out of reach, or against the limits
      error_before = error;
    }
    const Vector3 e = target - p;
    // Joints at a limit that the step would push further out are held (their columns dropped).
    Jacobian active = j;
    FingerJoints step;
    for (int pass = 0; pass < 2; ++pass) {
      const Eigen::Matrix3d a = active * active.transpose() + lambda * lambda * Eigen::Matrix3d::Identity();
      step = active.transpose() * (a.inverse() * e);  // a is 3 x 3 symmetric positive definite
      bool dropped = false;
      for (Eigen::Index k = 0; k < n; ++k) {
        const bool at_lower = q[k] <= finger.lower[k] && step[k] < 0;
        const bool at_upper = q[k] >= finger.upper[k] && step[k] > 0;
        if ((at_lower || at_upper) && active.col(k).squaredNorm() > 0) {
          active.col(k).setZero();
          dropped = true;
        }
      }
      if (!dropped) break;
    }
    const FingerJoints trial = (q + step).cwiseMax(finger.lower).cwiseMin(finger.upper);
    Jacobian jt;
    const Vector3 pt = Tip(f, trial, &jt);
    const double et = (target - pt).norm();
    if (et < error) {
      q = trial;
      p = pt;
      j = jt;
      error = et;
      lambda = std::max(1e-9, lambda * 0.3);
    } else {
      lambda *= 4.0;
      if (lambda > 10.0) break;
    }
  }
  if (end != nullptr) *end = q;
  if (residual != nullptr) *residual = error;
  if (error <= options.tolerance) return VectorX(q);
  return std::nullopt;
}

namespace {

class TipResidual final : public ceres::CostFunction {
 public:
  TipResidual(const Kinematics& kinematics, int finger, const Vector3& target)
      : kinematics_(kinematics), finger_(finger), target_(target) {
    set_num_residuals(3);
    mutable_parameter_block_sizes()->push_back(kinematics.finger(finger).size());
  }
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    const int n = kinematics_.finger(finger_).size();
    const VectorX q = Eigen::Map<const VectorX>(parameters[0], n);
    Jacobian j;
    const Vector3 p = kinematics_.Tip(finger_, q, jacobians != nullptr && jacobians[0] != nullptr ? &j : nullptr);
    Eigen::Map<Vector3> r(residuals);
    r = p - target_;
    if (jacobians != nullptr && jacobians[0] != nullptr) {
      Eigen::Map<Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor>>(jacobians[0], 3, n) = j;
    }
    return true;
  }

 private:
  const Kinematics& kinematics_;
  int finger_;
  Vector3 target_;
};

}  // namespace

std::optional<VectorX> Kinematics::SolveCeres(int f, const Vector3& target, const VectorX& seed,
                                              const IkOptions& options) const {
  const Finger& finger = fingers_[static_cast<std::size_t>(f)];
  VectorX q = seed.cwiseMax(finger.lower).cwiseMin(finger.upper);
  ceres::Problem::Options problem_options;
  problem_options.cost_function_ownership = ceres::TAKE_OWNERSHIP;
  ceres::Problem problem(problem_options);
  problem.AddResidualBlock(new TipResidual(*this, f, target), nullptr, q.data());
  for (int k = 0; k < finger.size(); ++k) {
    if (std::isfinite(finger.lower[k])) problem.SetParameterLowerBound(q.data(), k, finger.lower[k]);
    if (std::isfinite(finger.upper[k])) problem.SetParameterUpperBound(q.data(), k, finger.upper[k]);
  }
  ceres::Solver::Options solver;
  solver.linear_solver_type = ceres::DENSE_QR;
  solver.max_num_iterations = 100;
  solver.function_tolerance = 1e-20;
  solver.gradient_tolerance = 1e-20;
  solver.parameter_tolerance = 1e-16;
  solver.logging_type = ceres::SILENT;
  solver.minimizer_progress_to_stdout = false;
  solver.num_threads = 1;
  ceres::Solver::Summary summary;
  ceres::Solve(solver, &problem, &summary);
  if (!WithinLimits(f, q)) return std::nullopt;
  if ((Tip(f, q) - target).norm() <= options.tolerance) return q;
  return std::nullopt;
}

std::vector<int> Kinematics::NearestSamples(int f, const Vector3& target, int k) const {
  const Finger& finger = fingers_[static_cast<std::size_t>(f)];
  const int k_nearest = std::min<int>(k, static_cast<int>(finger.seed_points.size()));
  std::vector<std::pair<double, int>> best;
  best.reserve(static_cast<std::size_t>(k_nearest) + 1);
  for (std::size_t i = 0; i < finger.seed_points.size() && k_nearest > 0; ++i) {
    const double d = (finger.seed_points[i] - target).squaredNorm();
    if (static_cast<int>(best.size()) < k_nearest || d < best.back().first) {
      best.emplace_back(d, static_cast<int>(i));
      std::sort(best.begin(), best.end());
      if (static_cast<int>(best.size()) > k_nearest) best.pop_back();
    }
  }
  std::vector<int> indices;
  for (const auto& b : best) indices.push_back(b.second);
  return indices;
}

std::vector<VectorX> Kinematics::Solutions(int f, const Vector3& target, const VectorX* seed, int most,
                                           const IkOptions& options) const {
  std::vector<VectorX> found;
  const Finger& finger = fingers_[static_cast<std::size_t>(f)];
  if (most <= 0 || !target.allFinite() || !finger.reach.MayReach(target)) return found;
  auto add = [&](const std::optional<VectorX>& q) {
    if (!q) return;
    for (const VectorX& other : found) {
      if ((other - *q).norm() <= 1e-3) return;
    }
    found.push_back(*q);
  };
  if (seed != nullptr && seed->size() == finger.size()) add(SolveDls(f, target, *seed, options));
  for (const int i : NearestSamples(f, target, std::max(options.seeds, 2 * most))) {
    if (static_cast<int>(found.size()) >= most) break;
    add(SolveDls(f, target, finger.seed_joints[static_cast<std::size_t>(i)], options));
  }
  if (found.empty()) add(Solve(f, target, seed, options));  // Ceres where damped least squares did not converge
  return found;
}

std::optional<VectorX> Kinematics::Solve(int f, const Vector3& target, const VectorX* seed,
                                         const IkOptions& options) const {
  const Finger& finger = fingers_[static_cast<std::size_t>(f)];
  if (!target.allFinite() || !finger.reach.MayReach(target)) return std::nullopt;
  // Seeds: the given one, the sampled configurations whose tips are nearest the target, rest.
  std::vector<const VectorX*> seeds;
  if (seed != nullptr && seed->size() == finger.size()) seeds.push_back(seed);
  for (const int i : NearestSamples(f, target, options.seeds)) seeds.push_back(&finger.seed_joints[static_cast<std::size_t>(i)]);
  seeds.push_back(&finger.rest);
  if (!options.use_dls) {
    if (options.use_ceres) {
      for (std::size_t i = 0; i < seeds.size() && i < 2; ++i) {
        if (auto q = SolveCeres(f, target, *seeds[i], options)) return q;
      }
    }
    return std::nullopt;
  }
  double closest = std::numeric_limits<double>::infinity();
  VectorX best_end;
  const double cell = finger.reach.cell();
  for (std::size_t i = 0; i < seeds.size(); ++i) {
    VectorX end;
    double residual = 0;
    if (auto q = SolveDls(f, target, *seeds[i], options, &end, &residual)) return q;
    if (residual < closest) {
      closest = residual;
      best_end = end;
    }
    // Three runs all stuck half a reach-grid cell away or more: out of reach (a target in reach converges).
    if (i == 2 && closest > 0.5 * cell) return std::nullopt;
  }
  // Ceres from where damped least squares came closest, when that was close: far misses are out of reach.
  if (options.use_ceres && closest < 0.1 * cell) return SolveCeres(f, target, best_end, options);
  return std::nullopt;
}

}  // namespace urdf_hand
