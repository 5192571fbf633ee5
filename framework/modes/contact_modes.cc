#include "dexplan/modes/contact_modes.h"

#include <algorithm>
#include <string>

#include <Eigen/QR>

#include "dexplan/sdk/contact.h"
#include "dexplan/sdk/solvers.h"

namespace dexplan {

namespace {

using Row = Eigen::Matrix<double, 1, 6>;

// The linear constraints a (full or CS) mode puts on the twist: equalities C v = 0 and strict inequalities
// G v >= 1 (homogeneous constraints, so strictness is a margin of 1 after scaling).
struct ModeConstraints {
  std::vector<Row> equalities;
  std::vector<Row> inequalities;
};

ModeConstraints ConstraintsOf(const std::vector<ContactPoint>& contacts, const ContactMode& mode) {
  ModeConstraints c;
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    const auto J = ContactJacobian(contacts[i]);
    if (!mode.IsContacting(i)) {
      c.inequalities.push_back(J.row(2));
      continue;
    }
    c.equalities.push_back(J.row(2));
    if (mode.IsCsOnly()) continue;
    const SlidingDirection s = mode.sliding[i];
    const std::int8_t signs[2] = {s.x, s.y};
    for (int axis = 0; axis < 2; ++axis) {
      if (signs[axis] == 0) {
        c.equalities.push_back(J.row(axis));
      } else {
        c.inequalities.push_back(static_cast<double>(signs[axis]) * J.row(axis));
      }
    }
  }
  return c;
}

Eigen::MatrixXd Stack(const std::vector<Row>& rows) {
  Eigen::MatrixXd m(static_cast<Eigen::Index>(rows.size()), 6);
  for (std::size_t i = 0; i < rows.size(); ++i) m.row(static_cast<Eigen::Index>(i)) = rows[i];
  return m;
}

// Strict feasibility of {C v = 0, G v >= 1}: with Z a basis of null(C), an LDP in the reduced coordinates. Sets
// `rank` to the rank of C (6 - rank is the dimension of the motions the equalities allow).
bool Feasible(const ModeConstraints& c, const ModeOptions& options, int* rank = nullptr) {
  using Mat6 = Eigen::Matrix<double, Eigen::Dynamic, 6, Eigen::RowMajor, 48, 6>;
  Eigen::Matrix<double, 6, Eigen::Dynamic, Eigen::ColMajor, 6, 48> Ct(6, static_cast<Eigen::Index>(c.equalities.size()));
  for (std::size_t i = 0; i < c.equalities.size(); ++i) Ct.col(static_cast<Eigen::Index>(i)) = c.equalities[i].transpose();
  Eigen::Matrix<double, 6, Eigen::Dynamic, Eigen::ColMajor, 6, 6> Z;
  int r = 0;
  if (c.equalities.empty()) {
    Z = Eigen::Matrix<double, 6, 6>::Identity();
  } else {
    Eigen::ColPivHouseholderQR<decltype(Ct)> qr(Ct);
    qr.setThreshold(1e-9);
    r = static_cast<int>(qr.rank());
    const Eigen::Matrix<double, 6, 6> Q = qr.householderQ();
    Z = Q.rightCols(6 - r);
  }
  if (rank != nullptr) *rank = r;
  if (c.inequalities.empty()) return true;  // v = 0 satisfies the equalities
  if (Z.cols() == 0) return false;           // only rest is allowed, and it separates nothing
  Mat6 G(static_cast<Eigen::Index>(c.inequalities.size()), 6);
  for (std::size_t i = 0; i < c.inequalities.size(); ++i) G.row(static_cast<Eigen::Index>(i)) = c.inequalities[i];
  const Eigen::MatrixXd H = G * Z;
  (void)options;
  return SolveLdp(H, Eigen::VectorXd::Ones(H.rows())).feasible;
}

struct Ranked {
  int dimension;
  std::string key;
  ContactMode mode;
};

void SortModes(std::vector<Ranked>& ranked) {
  std::stable_sort(ranked.begin(), ranked.end(), [](const Ranked& a, const Ranked& b) {
    return a.dimension != b.dimension ? a.dimension < b.dimension : a.key < b.key;
  });
}

// Contacts whose normal rows coincide behave as one: they are always in the same state.
std::vector<std::size_t> Representatives(const std::vector<ContactPoint>& contacts, std::vector<std::size_t>& group_of) {
  std::vector<std::size_t> reps;
  group_of.assign(contacts.size(), 0);
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    const Row ri = ContactNormalRow(contacts[i]);
    std::size_t g = reps.size();
    for (std::size_t k = 0; k < reps.size(); ++k) {
      if ((ContactNormalRow(contacts[reps[k]]) - ri).norm() < 1e-9) {
        g = k;
        break;
      }
    }
    if (g == reps.size()) reps.push_back(i);
    group_of[i] = g;
  }
  return reps;
}

}  // namespace

bool IsModeFeasible(const std::vector<ContactPoint>& contacts, const ContactMode& mode, const ModeOptions& options) {
  if (mode.size() != contacts.size() || (!mode.IsCsOnly() && mode.sliding.size() != contacts.size())) return false;
  return Feasible(ConstraintsOf(contacts, mode), options);
}

std::vector<ContactMode> EnumerateCsModes(const std::vector<ContactPoint>& contacts, const ModeOptions& options) {
  const std::size_t n = contacts.size();
  if (n == 0) return {ContactMode()};
  std::vector<std::size_t> group_of;
  const std::vector<std::size_t> reps = Representatives(contacts, group_of);
  const std::size_t g = reps.size();

  std::vector<std::vector<bool>> candidates;  // per group: separating?
  if (g <= options.max_contacts_for_full_enumeration) {
    for (std::uint64_t mask = 0; mask < (std::uint64_t{1} << g); ++mask) {
      std::vector<bool> separating(g);
      for (std::size_t k = 0; k < g; ++k) separating[k] = (mask >> k) & 1u;
      candidates.push_back(std::move(separating));
    }
  } else {
    // Too many contacts for every subset: all contacting, all separating, and each patch of contacts sharing a
    // normal kept while the others separate, and the reverse.
    candidates.push_back(std::vector<bool>(g, false));
    candidates.push_back(std::vector<bool>(g, true));
    std::vector<std::vector<std::size_t>> patches;
    for (std::size_t k = 0; k < g; ++k) {
      bool placed = false;
      for (auto& p : patches) {
        if (contacts[reps[p.front()]].normal.dot(contacts[reps[k]].normal) > 1 - 1e-6) {
          p.push_back(k);
          placed = true;
          break;
        }
      }
      if (!placed) patches.push_back({k});
    }
    for (const auto& p : patches) {
      std::vector<bool> keep(g, true), drop(g, false);
      for (std::size_t k : p) keep[k] = false, drop[k] = true;
      candidates.push_back(keep);
      candidates.push_back(drop);
    }
  }

  std::vector<Row> normal_rows;
  for (const auto& c : contacts) normal_rows.push_back(ContactNormalRow(c));
  std::vector<Ranked> ranked;
  for (const auto& separating : candidates) {
    ContactMode mode(std::vector<ContactState>(n, ContactState::kContacting));
    for (std::size_t i = 0; i < n; ++i) {
      if (separating[group_of[i]]) mode.states[i] = ContactState::kSeparating;
    }
    if (std::any_of(ranked.begin(), ranked.end(), [&](const Ranked& r) { return r.mode == mode; })) continue;
    ModeConstraints constraints;
    for (std::size_t i = 0; i < n; ++i) {
      (mode.IsContacting(i) ? constraints.equalities : constraints.inequalities).push_back(normal_rows[i]);
    }
    int rank = 0;  // of the contacting normal rows: the motions the mode allows have dimension 6 - rank
    if (!Feasible(constraints, options, &rank)) continue;
    ranked.push_back({6 - rank, mode.ToString(), mode});
  }
  SortModes(ranked);
  std::vector<ContactMode> modes;
  for (auto& r : ranked) modes.push_back(std::move(r.mode));
  return modes;
}

std::vector<ContactMode> EnumerateSlidingModes(const std::vector<ContactPoint>& contacts, const ContactMode& cs_mode,
                                               std::size_t max_modes, const ModeOptions& options) {
  std::vector<ContactMode> out;
  const ContactMode cs = CsPart(cs_mode);
  std::vector<std::size_t> contacting;
  for (std::size_t i = 0; i < cs.size(); ++i) {
    if (cs.IsContacting(i)) contacting.push_back(i);
  }
  // Nine choices per contacting contact, sticking first: (0,0), then the 8 sign pairs.
  static const SlidingDirection kChoices[9] = {{0, 0},  {1, 0},   {0, 1},  {-1, 0}, {0, -1},
                                               {1, 1},  {-1, 1},  {-1, -1}, {1, -1}};
  std::vector<int> digit(contacting.size(), 0);
  while (out.size() < max_modes) {
    ContactMode mode(cs.states, std::vector<SlidingDirection>(cs.size()));
    for (std::size_t k = 0; k < contacting.size(); ++k) mode.sliding[contacting[k]] = kChoices[digit[k]];
    if (IsModeFeasible(contacts, mode, options)) out.push_back(mode);
    std::size_t k = 0;
    while (k < digit.size() && ++digit[k] == 9) digit[k++] = 0;
    if (k == digit.size()) break;
  }
  return out;
}

void ModeVelocityConstraints(const std::vector<ContactPoint>& contacts, const ContactMode& mode,
                             Eigen::MatrixXd& equalities, Eigen::MatrixXd& inequalities) {
  const ModeConstraints c = ConstraintsOf(contacts, mode);
  equalities = Stack(c.equalities);
  inequalities = Stack(c.inequalities);
}

ContactMode CsPart(const ContactMode& mode) { return ContactMode(mode.states); }

}  // namespace dexplan
