#pragma once
// The velocity jump of an impact (docs/theory.md, the impact law).
//
// At the impact instant q is fixed. The velocity v- splits M-orthogonally
// into its part v_T in the held rows' velocity space {H v = 0} (H: the
// bilateral rows the step keeps and the active unilateral rows) and the
// rest w, the endpoint step's O(h^2) velocity-constraint defect:
//
//   v- = v_T + w,   w = M^-1 H^T (H M^-1 H^T)^-1 H v-,   v_T^T M w = 0.
//
// The jump acts on v_T alone: the M-orthogonal projection, inside {H v = 0},
// onto Newton's restitution condition g v+ = -e g v_T of the row hit,
//
//   v+ = v- - (1 + e) beta u,   beta = g v_T,   u = P_H M^-1 g^T / W,
//   W = g P_H M^-1 g^T   (the row's effective inverse mass given H),
//
// so H dv = 0 (the defect w is carried through unchanged, never mirrored or
// pushed into the row hit) and, exactly, T+ - T- = -(1 - e^2) beta^2 / (2 W).
//
// P_H M^-1 f comes either from the dense Schur complement H M^-1 H^T (which
// tolerates dependent held rows) or from the sparse saddle-point system
// [M H^T; H 0] of the step's structure, factorized by the caller for an
// independent H: O(n) for a tree instead of O(n k^2) (a robot with its stops).

#include <Eigen/Cholesky>

#include "hamilton/types.hpp"

namespace hamilton {

class SaddlePointSystem;

/// One impact's velocity jump and what it did.
struct ImpactJump {
  Vector v_plus;
  double approach = 0.0;      ///< beta = g v_T (< 0: approaching)
  double inverse_mass = 0.0;  ///< W
  double loss = 0.0;          ///< (1 - e^2) beta^2 / (2 W), J
};

/// The constant mass matrix, factorized once for every impact.
struct FactoredMass {
  FactoredMass() = default;
  explicit FactoredMass(const Matrix& mass);
  Eigen::LLT<Matrix> llt;
  Matrix matrix;          ///< M itself (the sparse law's right-hand sides M v)
  double norm_inf = 0.0;  ///< |M|_inf
};

class ImpactLaw {
 public:
  /// held: the rows kept at zero velocity (k x n, k may be 0; dependent
  /// rows are allowed). `mass` must outlive the law.
  ImpactLaw(const FactoredMass& mass, Matrix held);
  /// held: [M H^T; H 0] with H independent, configured and factorized at the
  /// impact's q; it and `mass` must outlive the law.
  ImpactLaw(const FactoredMass& mass, SaddlePointSystem& held);

  /// v_T: v's M-orthogonal projection onto {held v = 0}.
  Vector tangential(const Vector& v) const;
  /// The jump of a row with gradient g (n) and restitution e in [0, 1] from
  /// v- (whose tangential part is v_T, as tangential() gives it). A row whose
  /// rate the held rows already fix (W at round-off) gets no jump.
  ImpactJump jump(const Vector& v_minus, const Vector& v_T, const Vector& g, double e) const;
  /// nu with M (v - v_T) = H^T nu: the impulses of the held rows that carry
  /// v's defect w = v - v_T (docs/theory.md, the impact law), one per row of
  /// the held matrix (a law built on it), or per row of the saddle-point
  /// system (the sparse law: the rows not held get 0).
  Vector defect_impulse(const Vector& v) const;
  /// True when the held rows fix the rate of a row with gradient g (g lies
  /// in their span): its effective inverse mass W is below `relative` times
  /// the free body's scale |g|^2 / |M|_inf.
  bool fixes(const Vector& g, double relative) const {
    return fixed(g, g.dot(projected_inverse(g)), relative);
  }

 private:
  // P_H x = x - M^-1 H^T (H M^-1 H^T)^-1 H x for x = M^-1 f: the Schur
  // complement (k x k) instead of the saddle-point matrix ((n + k)^2).
  Vector project(const Vector& x) const;
  // P_H M^-1 f.
  Vector projected_inverse(const Vector& f) const;
  // x with M x + H^T y = f, H x = 0 (the sparse law): P_H M^-1 f.
  Vector saddle_solve(const Vector& f) const;
  // W = g P_H M^-1 g^T below `relative` of g M^-1 g^T's bound |g|^2 / |M|_inf.
  bool fixed(const Vector& g, double inverse_mass, double relative) const;

  const FactoredMass& mass_;
  Matrix held_;
  Matrix minv_ht_;                       // M^-1 H^T
  Eigen::LDLT<Matrix> schur_;            // H M^-1 H^T, semidefinite for dependent rows
  SaddlePointSystem* saddle_ = nullptr;  // the sparse law's factorized system, or none
};

}  // namespace hamilton
