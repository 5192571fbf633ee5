#include "dexplan/sdk/solvers.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Cholesky>
#include <Eigen/QR>

#include "dexplan/sdk/errors.h"
#include "dexplan/sdk/types.h"

DEXPLAN_SDK_NAMESPACE_BEGIN

namespace {

using Eigen::Dynamic;

// ---------------------------------------------------------------------------------------------------------------
// NNLS, templated on the largest sizes it must handle so that the usual problems live on the stack.
template <int MR, int MC>
struct NnlsTypes {
  using Mat = Eigen::Matrix<double, Dynamic, Dynamic, Eigen::ColMajor, MR, MC>;
  using Passive = Eigen::Matrix<double, Dynamic, Dynamic, Eigen::ColMajor, MR, MR>;
  using VecR = Eigen::Matrix<double, Dynamic, 1, Eigen::ColMajor, MR, 1>;
  using VecC = Eigen::Matrix<double, Dynamic, 1, Eigen::ColMajor, MC, 1>;
  using VecP = Eigen::Matrix<double, Dynamic, 1, Eigen::ColMajor, MR, 1>;
  using Flags = Eigen::Matrix<unsigned char, Dynamic, 1, Eigen::ColMajor, MC, 1>;
};

// The passive set of the active-set method with a Cholesky factor of its Gram matrix A_P^T A_P, kept up to date as
// columns enter (one new row of the factor: a triangular solve) and rebuilt when they leave. Solving on the passive
// columns is then two triangular solves, not a new factorisation. Where the factor's diagonal spreads by more than
// 1e4 (columns close to dependent, where the normal equations lose too much precision) the rank-revealing QR of A_P
// decides instead, until a removal makes the set well conditioned again.
template <int MR, int MC>
class PassiveSet {
  using T = NnlsTypes<MR, MC>;
  using Factor = Eigen::Matrix<double, Dynamic, Dynamic, Eigen::ColMajor, MR, MR>;
  using Order = Eigen::Matrix<Eigen::Index, Dynamic, 1, Eigen::ColMajor, MR, 1>;

 public:
  PassiveSet(const typename T::Mat& A, const typename T::VecR& b) : A_(A), b_(b) {
    const Eigen::Index capacity = std::min(A.rows(), A.cols());
    L_.resize(capacity, capacity);
    atb_.resize(capacity);
    order_.resize(capacity);
  }

  // Adds column j; false when the set already has as many columns as A has rows (a further one is dependent).
  bool Add(Eigen::Index j) {
    if (count_ >= order_.size()) return false;
    order_[count_] = j;
    atb_[count_] = A_.col(j).dot(b_);
    before_ = {factored_, smallest_, largest_};
    if (factored_) factored_ = Extend(count_);
    ++count_;
    return true;
  }

  // Takes back the last Add.
  void RemoveLast() {
    --count_;
    factored_ = before_.factored;
    smallest_ = before_.smallest;
    largest_ = before_.largest;
  }

  // Removes the columns for which drop(j) holds, keeping the others in order.
  template <class Drop>
  void RemoveIf(Drop drop) {
    Eigen::Index kept = 0;
    for (Eigen::Index i = 0; i < count_; ++i) {
      if (drop(order_[i])) continue;
      order_[kept] = order_[i];
      atb_[kept] = atb_[i];
      ++kept;
    }
    count_ = kept;
    factored_ = true;
    smallest_ = std::numeric_limits<double>::infinity();
    largest_ = 0.0;
    for (Eigen::Index i = 0; i < count_ && factored_; ++i) factored_ = Extend(i);
  }

  // z = argmin ||A_P z_P - b||, zero off the passive set.
  void Solve(typename T::VecC& z) const {
    z.setZero(A_.cols());
    if (count_ == 0) return;
    typename T::VecP zp;
    if (factored_) {
      // L L^T zp = A_P^T b, by substitution (the sizes are too small for Eigen's blocked solvers to pay).
      zp = atb_.head(count_);
      for (Eigen::Index i = 0; i < count_; ++i) {
        double v = zp[i];
        for (Eigen::Index k = 0; k < i; ++k) v -= L_(i, k) * zp[k];
        zp[i] = v / L_(i, i);
      }
      for (Eigen::Index i = count_ - 1; i >= 0; --i) {
        double v = zp[i];
        for (Eigen::Index k = i + 1; k < count_; ++k) v -= L_(k, i) * zp[k];
        zp[i] = v / L_(i, i);
      }
    }
    if (!factored_ || !zp.allFinite()) {
      typename T::Passive Ap(A_.rows(), count_);
      for (Eigen::Index k = 0; k < count_; ++k) Ap.col(k) = A_.col(order_[k]);
      Eigen::ColPivHouseholderQR<typename T::Passive> qr(Ap);
      zp = qr.solve(b_);
    }
    for (Eigen::Index k = 0; k < count_; ++k) z[order_[k]] = zp[k];
  }

 private:
  // Row i of the factor from the columns before it; false when the factor is no longer well conditioned.
  bool Extend(Eigen::Index i) {
    const auto a = A_.col(order_[i]);
    double diagonal = a.squaredNorm();
    for (Eigen::Index k = 0; k < i; ++k) {
      double v = a.dot(A_.col(order_[k]));
      for (Eigen::Index m = 0; m < k; ++m) v -= L_(i, m) * L_(k, m);
      v /= L_(k, k);
      L_(i, k) = v;
      diagonal -= v * v;
    }
    if (!(diagonal > 0.0)) return false;
    L_(i, i) = std::sqrt(diagonal);
    smallest_ = std::min(smallest_, L_(i, i));
    largest_ = std::max(largest_, L_(i, i));
    return smallest_ > 1e-4 * largest_;
  }

  const typename T::Mat& A_;
  const typename T::VecR& b_;
  Factor L_;
  typename T::VecP atb_;
  Order order_;
  Eigen::Index count_ = 0;
  bool factored_ = true;
  double smallest_ = std::numeric_limits<double>::infinity();
  double largest_ = 0.0;
  struct {
    bool factored;
    double smallest, largest;
  } before_{true, std::numeric_limits<double>::infinity(), 0.0};
};

template <int MR, int MC, class XOut>
double NnlsImpl(const Eigen::Ref<const Eigen::MatrixXd>& A_in, const Eigen::Ref<const Eigen::VectorXd>& b_in,
                XOut& x_out, int max_iterations, int* iterations_out) {
  using T = NnlsTypes<MR, MC>;
  const typename T::Mat A = A_in;
  const typename T::VecR b = b_in;
  const Eigen::Index n = A.cols();
  const int cap = max_iterations > 0 ? max_iterations : static_cast<int>(3 * n + 10);
  const double scale = std::max(1.0, A.cwiseAbs().maxCoeff()) * std::max(1.0, b.cwiseAbs().maxCoeff());
  const double tol = 1e-12 * scale * static_cast<double>(std::max<Eigen::Index>(1, n));

  typename T::VecC x = T::VecC::Zero(n);
  typename T::VecC z(n);
  typename T::VecR residual(A.rows());
  typename T::Flags passive = T::Flags::Zero(n);
  typename T::Flags set_aside = T::Flags::Zero(n);
  PassiveSet<MR, MC> set(A, b);
  int iterations = 0;
  bool converged = false;

  while (iterations < cap) {
    // The residual from the passive columns (x is zero elsewhere), and the gradient where a column may enter.
    residual = b;
    for (Eigen::Index j = 0; j < n; ++j) {
      if (passive[j]) residual -= x[j] * A.col(j);
    }
    Eigen::Index t = -1;
    double best = tol;
    for (Eigen::Index j = 0; j < n; ++j) {
      if (passive[j] || set_aside[j]) continue;
      const double w = A.col(j).dot(residual);
      if (w > best) {
        best = w;
        t = j;
      }
    }
    if (t < 0) {
      converged = true;
      break;
    }
    ++iterations;
    bool useful = set.Add(t);
    if (useful) {
      passive[t] = 1;
      set.Solve(z);
      useful = z[t] > 0.0;
      if (!useful) {
        passive[t] = 0;
        set.RemoveLast();
      }
    }
    if (!useful) {
      // Anti-cycling safeguard: rounding made the entering column useless; set it aside until x changes.
      set_aside[t] = 1;
      continue;
    }
    // Step back towards feasibility while a passive coefficient is non-positive.
    while (iterations < cap) {
      double alpha = 1.0;
      bool feasible = true;
      for (Eigen::Index j = 0; j < n; ++j) {
        if (passive[j] && z[j] <= 0.0) {
          feasible = false;
          const double gap = x[j] - z[j];
          alpha = std::min(alpha, gap > 0.0 ? x[j] / gap : 0.0);
        }
      }
      if (feasible) break;
      ++iterations;
      x += alpha * (z - x);
      for (Eigen::Index j = 0; j < n; ++j) {
        if (passive[j] && x[j] <= 1e-15 * scale) {
          passive[j] = 0;
          x[j] = 0.0;
        }
      }
      set.RemoveIf([&passive](Eigen::Index j) { return !passive[j]; });
      set.Solve(z);
    }
    for (Eigen::Index j = 0; j < n; ++j) x[j] = passive[j] ? z[j] : 0.0;
    set_aside.setZero();
  }
  x_out = x;
  if (iterations_out != nullptr) *iterations_out = iterations;
  const double norm = (A * x - b).norm();
  return converged ? norm : -1.0 - norm;
}

double Nnls(const Eigen::Ref<const Eigen::MatrixXd>& A, const Eigen::Ref<const Eigen::VectorXd>& b, Eigen::VectorXd& x,
            int max_iterations, int* iterations) {
  if (A.rows() != b.size()) {
    throw ContractError("SolveNnls: A has " + std::to_string(A.rows()) + " rows, b has " + std::to_string(b.size()));
  }
  if (A.rows() <= 8 && A.cols() <= 128) return NnlsImpl<8, 128>(A, b, x, max_iterations, iterations);
  if (A.rows() <= 16 && A.cols() <= 64) return NnlsImpl<16, 64>(A, b, x, max_iterations, iterations);
  return NnlsImpl<Dynamic, Dynamic>(A, b, x, max_iterations, iterations);
}

// ---------------------------------------------------------------------------------------------------------------
// LDP and LSEI, templated on the largest number of variables (MN) and of rows of any one constraint block (MK).
template <int MN, int MK>
struct LseiTypes {
  static constexpr int kN = MN;
  static constexpr int kK = MK;
  using MatKN = Eigen::Matrix<double, Dynamic, Dynamic, Eigen::ColMajor, MK, MN>;
  using MatNK = Eigen::Matrix<double, Dynamic, Dynamic, Eigen::ColMajor, MN, MK>;
  using MatNN = Eigen::Matrix<double, Dynamic, Dynamic, Eigen::ColMajor, MN, MN>;
  using VecN = Eigen::Matrix<double, Dynamic, 1, Eigen::ColMajor, MN, 1>;
  using VecK = Eigen::Matrix<double, Dynamic, 1, Eigen::ColMajor, MK, 1>;
  // [H^T; k^T] of the LDP: (vars + 1) x inequalities.
  using MatLdp = Eigen::Matrix<double, Dynamic, Dynamic, Eigen::ColMajor, (MN == Dynamic ? Dynamic : MN + 1), MK>;
  using VecLdp = Eigen::Matrix<double, Dynamic, 1, Eigen::ColMajor, (MN == Dynamic ? Dynamic : MN + 1), 1>;
};

// argmin ||z|| s.t. H z >= k. Returns false when infeasible.
template <int MN, int MK>
bool LdpImpl(const typename LseiTypes<MN, MK>::MatKN& H_in, const typename LseiTypes<MN, MK>::VecK& k_in,
             typename LseiTypes<MN, MK>::VecN& z) {
  using T = LseiTypes<MN, MK>;
  const Eigen::Index n = H_in.cols(), m = H_in.rows();
  z.setZero(n);
  if (m == 0) return true;
  // Row scaling for conditioning: each constraint divided by its norm. A row that vanishes (up to rounding, e.g. a
  // constraint implied by the eliminated equalities) is the constant constraint 0 >= k: dropped or infeasible.
  double largest = 1.0;
  for (Eigen::Index i = 0; i < m; ++i) largest = std::max(largest, H_in.row(i).norm());
  const double vanishing = 1e-10 * largest;
  typename T::MatLdp A(n + 1, m);
  for (Eigen::Index i = 0; i < m; ++i) {
    const double norm = H_in.row(i).norm();
    if (norm <= vanishing) {
      if (k_in[i] > vanishing) return false;
      A.col(i).setZero();
      continue;
    }
    A.col(i).head(n) = H_in.row(i).transpose() / norm;
    A(n, i) = k_in[i] / norm;
  }
  typename T::VecLdp b = T::VecLdp::Zero(n + 1);
  b[n] = 1.0;
  Eigen::Matrix<double, Dynamic, 1, Eigen::ColMajor, MK, 1> u;
  if (n + 1 <= 16 && m <= 64) {
    NnlsImpl<16, 64>(A, b, u, 0, nullptr);
  } else {
    NnlsImpl<Dynamic, Dynamic>(A, b, u, 0, nullptr);
  }
  const typename T::VecLdp r = A * u - b;
  if (r.norm() < 1e-12 || r[n] > -1e-14) return false;
  z = -r.head(n) / r[n];
  return true;
}

template <int MN, int MK>
LseiResult LseiImpl(const Eigen::MatrixXd& E_in, const Eigen::VectorXd& f_in, const Eigen::MatrixXd& C_in,
                    const Eigen::VectorXd& d_in, const Eigen::MatrixXd& G_in, const Eigen::VectorXd& h_in,
                    double tolerance) {
  using T = LseiTypes<MN, MK>;
  const Eigen::Index n = E_in.cols();
  const typename T::MatKN E = E_in;
  const typename T::VecK f = f_in;
  LseiResult result;

  // A diagonal objective, E = D with D > 0 (a weighted distance to the point D^-1 f), is a least-distance program
  // in u = D x - f: min |u|^2 s.t. C D^-1 u = d - C D^-1 f and G D^-1 u >= h - G D^-1 f. That skips the objective's
  // factorisation below.
  const bool diagonal = E.rows() == n && n > 0 && E.isDiagonal(0.0) && (E.diagonal().array() > 0.0).all();
  typename T::VecN inverse, centre;
  typename T::MatKN C = C_in, G = G_in;
  typename T::VecK d = d_in, h = h_in;
  if (diagonal) {
    inverse = E.diagonal().cwiseInverse();
    centre = f.cwiseProduct(inverse);
    d -= C * centre;
    h -= G * centre;
    C = C * inverse.asDiagonal();
    G = G * inverse.asDiagonal();
  }

  // 1. Equalities: C x = d  <=>  x = x0 + Z y, with Z an orthonormal basis of null(C) and x0 orthogonal to it.
  typename T::VecN x0 = T::VecN::Zero(n);
  typename T::MatNN Z;
  if (C.rows() > 0) {
    const typename T::MatNK Ct = C.transpose();
    Eigen::ColPivHouseholderQR<typename T::MatNK> qr(Ct);
    qr.setThreshold(1e-11);
    const Eigen::Index r = qr.rank();
    const typename T::MatNN Q = qr.householderQ();
    // C^T P = Q R  =>  C x = P R^T Q^T x. With y1 = Q1^T x: R11^T y1 = (P^T d)[0:r].
    const typename T::VecK pd = qr.colsPermutation().transpose() * d;
    const auto R11 = qr.matrixR().topLeftCorner(r, r).template triangularView<Eigen::Upper>();
    typename T::VecN y1 = pd.head(r);
    R11.transpose().solveInPlace(y1);
    x0 = Q.leftCols(r) * y1;
    Z = Q.rightCols(n - r);
  } else {
    Z = T::MatNN::Identity(n, n);
  }
  const Eigen::Index k = Z.cols();

  typename T::VecN x = x0;
  if (k > 0 && diagonal) {
    // 2'. |x0 + Z y|^2 = |x0|^2 + |y|^2: an LDP in y.
    const typename T::MatKN H = G * Z;
    const typename T::VecK kv = h - G * x0;
    typename T::VecN y;
    if (!LdpImpl<MN, MK>(H, kv, y)) return result;
    x += Z * y;
  } else if (k > 0) {
    // 2. The reduced problem in y: min ||E Z y - (f - E x0)||  s.t.  G Z y >= h - G x0.
    typename T::MatKN Er = E * Z;
    typename T::VecK fr = f - E * x0;
    Eigen::ColPivHouseholderQR<typename T::MatKN> qe(Er);
    if (qe.rank() < k) {
      // Regularise the directions the objective does not see.
      const double reg = 1e-9 * std::max(1.0, Er.cwiseAbs().maxCoeff());
      typename T::MatKN Ea(Er.rows() + k, k);
      Ea << Er, reg * T::MatNN::Identity(k, k);
      typename T::VecK fa(fr.size() + k);
      fa << fr, T::VecN::Zero(k);
      Er = Ea;
      fr = fa;
      qe.compute(Er);
    }
    // 3. E_r Pi = Q R: with u = Pi^T y and g = (Q^T f_r)[0:k], ||E_r y - f_r|| is minimised by R u = g; the
    //    substitution z = R u - g gives an LDP in z.
    const typename T::VecK qtf = qe.householderQ().transpose() * fr;
    const typename T::VecN g = qtf.head(k);
    const auto R = qe.matrixR().topLeftCorner(k, k).template triangularView<Eigen::Upper>();
    typename T::MatKN Gp = G * Z * qe.colsPermutation();  // G~ Pi
    // H = G~ Pi R^-1, computed as (R^-T (G~ Pi)^T)^T.
    typename T::MatNK Ht = Gp.transpose();
    R.transpose().solveInPlace(Ht);
    const typename T::MatKN H = Ht.transpose();
    typename T::VecN ug = g;
    R.solveInPlace(ug);  // R^-1 g
    const typename T::VecK kv = h - G * x0 - Gp * ug;
    typename T::VecN z;
    if (!LdpImpl<MN, MK>(H, kv, z)) return result;
    typename T::VecN u = z + g;
    R.solveInPlace(u);
    x = x0 + Z * (qe.colsPermutation() * u);
  }
  if (diagonal) {
    // Back from u to x, and to the constraints as given for the residuals.
    x = centre + inverse.cwiseProduct(x);
    C = C_in;
    G = G_in;
    d = d_in;
    h = h_in;
  }

  result.x = x;
  result.objective = (E * x - f).norm();
  result.equality_residual = C.rows() > 0 ? (C * x - d).cwiseAbs().maxCoeff() : 0.0;
  result.inequality_violation = G.rows() > 0 ? std::max(0.0, (h - G * x).maxCoeff()) : 0.0;
  const double xs = std::max(1.0, x.cwiseAbs().maxCoeff());
  const double eq_scale = std::max(1.0, C.rows() > 0 ? C.cwiseAbs().maxCoeff() * xs + d.cwiseAbs().maxCoeff() : 0.0);
  const double in_scale = std::max(1.0, G.rows() > 0 ? G.cwiseAbs().maxCoeff() * xs + h.cwiseAbs().maxCoeff() : 0.0);
  const double tol = std::max(tolerance, 1e-12) * 1e3;
  result.feasible = result.equality_residual <= tol * eq_scale && result.inequality_violation <= tol * in_scale;
  return result;
}

}  // namespace

NnlsResult SolveNnls(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, int max_iterations) {
  NnlsResult result;
  const double r = Nnls(A, b, result.x, max_iterations, &result.iterations);
  result.converged = r >= 0.0;
  result.residual = r >= 0.0 ? r : -(r + 1.0);
  return result;
}

double SolveNnlsInto(const Eigen::Ref<const Eigen::MatrixXd>& A, const Eigen::Ref<const Eigen::VectorXd>& b,
                     Eigen::VectorXd& x, int max_iterations) {
  return Nnls(A, b, x, max_iterations, nullptr);
}

LseiResult SolveLdp(const Eigen::MatrixXd& G, const Eigen::VectorXd& h) {
  if (h.size() != G.rows()) {
    throw ContractError("SolveLdp: G has " + std::to_string(G.rows()) + " rows, h has " + std::to_string(h.size()));
  }
  LseiResult result;
  auto solve = [&](auto tag) {
    using T = decltype(tag);
    const typename T::MatKN H = G;
    const typename T::VecK k = h;
    typename T::VecN z;
    result.feasible = LdpImpl<T::kN, T::kK>(H, k, z);
    if (result.feasible) result.x = z;
  };
  if (G.cols() <= 12 && G.rows() <= 48) {
    solve(LseiTypes<12, 48>{});
  } else {
    solve(LseiTypes<Dynamic, Dynamic>{});
  }
  if (!result.feasible) return result;
  result.objective = result.x.norm();
  result.inequality_violation = G.rows() > 0 ? std::max(0.0, (h - G * result.x).maxCoeff()) : 0.0;
  return result;
}

LseiResult SolveLsei(const Eigen::MatrixXd& E, const Eigen::VectorXd& f, const Eigen::MatrixXd& C,
                     const Eigen::VectorXd& d, const Eigen::MatrixXd& G, const Eigen::VectorXd& h, double tolerance) {
  const Eigen::Index n = E.cols();
  if (f.size() != E.rows() || C.cols() != n || d.size() != C.rows() || G.cols() != n || h.size() != G.rows()) {
    throw ContractError("SolveLsei: inconsistent sizes (E " + std::to_string(E.rows()) + "x" + std::to_string(n) +
                        ", f " + std::to_string(f.size()) + ", C " + std::to_string(C.rows()) + "x" +
                        std::to_string(C.cols()) + ", d " + std::to_string(d.size()) + ", G " +
                        std::to_string(G.rows()) + "x" + std::to_string(G.cols()) + ", h " + std::to_string(h.size()) +
                        ")");
  }
  const Eigen::Index rows = std::max({E.rows() + n, C.rows(), G.rows()});
  if (n <= 12 && rows <= 48) return LseiImpl<12, 48>(E, f, C, d, G, h, tolerance);
  if (n <= 32 && rows <= 64) return LseiImpl<32, 64>(E, f, C, d, G, h, tolerance);
  return LseiImpl<Dynamic, Dynamic>(E, f, C, d, G, h, tolerance);
}

namespace {

// The dual of min |lambda|^2 / 2 s.t. W lambda = b, lambda >= 0 at y: its value b.y - |max(0, W^T y)|^2 / 2, and optionally its gradient
// b - W max(0, W^T y) and the generalised Hessian's negative, the Gram matrix of the active columns.
double DualValue(const Eigen::Ref<const Eigen::MatrixXd>& W, const Vector6& b,
                 const Vector6& y, Vector6* gradient = nullptr, Matrix6* gram = nullptr) {
  double value = b.dot(y);
  if (gradient != nullptr) *gradient = b;
  if (gram != nullptr) gram->setZero();
  for (Eigen::Index i = 0; i < W.cols(); ++i) {
    const Vector6 w = W.col(i);
    const double t = w.dot(y);
    if (t <= 0.0) continue;
    value -= 0.5 * t * t;
    if (gradient != nullptr) *gradient -= t * w;
    if (gram != nullptr) gram->noalias() += w * w.transpose();
  }
  return value;
}

}  // namespace

bool SolveMinimumNormNonNegative(const Eigen::Ref<const Eigen::MatrixXd>& W, const Vector6& b, Eigen::VectorXd& lambda) {
  if (W.rows() != 6) throw ContractError("SolveMinimumNormNonNegative: W must have 6 rows, not " + std::to_string(W.rows()));
  const double scale = b.norm();
  const Eigen::Index n = W.cols();
  if (scale == 0.0 || n == 0) {
    lambda.setZero(n);
    return scale == 0.0;
  }
  // Newton converges in a few steps once the active set is right; degenerate problems (a column with w.y = 0 at the
  // optimum) converge slowly, and are accepted at a looser tolerance or left to SolveLsei.
  const double converged = 1e-11 * scale, acceptable = 1e-9 * scale;
  // Start from the all-active point: y with (W W^T) y = b.
  Matrix6 gram = Matrix6::Zero();
  for (Eigen::Index i = 0; i < n; ++i) gram.noalias() += W.col(i) * W.col(i).transpose();
  const double ridge = 1e-12 * std::max(gram.trace(), 1e-300);
  Vector6 y = (gram + ridge * Matrix6::Identity()).ldlt().solve(b);
  Vector6 gradient;
  double value = DualValue(W, b, y, &gradient, &gram);
  for (int iteration = 0; iteration < 40 && gradient.norm() > converged; ++iteration) {
    const Vector6 step = (gram + ridge * Matrix6::Identity()).ldlt().solve(gradient);
    const double slope = gradient.dot(step);
    if (!(slope > 0.0)) break;
    // Backtracking (Armijo) on the concave dual.
    double s = 1.0;
    Vector6 trial = y + step;
    int halvings = 0;
    while (DualValue(W, b, trial) < value + 1e-4 * s * slope) {
      if (++halvings > 45) break;
      s *= 0.5;
      trial = y + s * step;
    }
    if (halvings > 45) break;
    y = trial;
    value = DualValue(W, b, y, &gradient, &gram);
  }
  if (!(gradient.norm() <= acceptable)) return false;
  lambda.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) lambda[i] = std::max(0.0, W.col(i).dot(y));
  return true;
}


DEXPLAN_SDK_NAMESPACE_END
