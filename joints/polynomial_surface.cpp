#include "polynomial_surface.hpp"

#include <cmath>
#include <sstream>

#include "hamilton/errors.hpp"
#include "model/component_registry.hpp"
#include "model/field_readers.hpp"
#include "surface_yaml.hpp"

namespace hamilton {

namespace {

// y^n for n >= 0 (y^0 = 1, also for y = 0), and 0 for n < 0: the factor a
// derivative leaves when it lowers a power below zero.
double power(double y, int n) {
  if (n < 0) return 0.0;
  double out = 1.0;
  for (int k = 0; k < n; ++k) out *= y;
  return out;
}

// c prod_d y_d^(p_d - lower_d), times the falling factors p_d (p_d - 1) ... of the derivatives.
double monomial(const PolynomialSurface::Term& t, const Vector3& y,
                const std::array<int, 3>& lower) {
  double out = t.coefficient;
  for (int d = 0; d < 3; ++d) {
    const int p = t.powers[static_cast<std::size_t>(d)];
    const int l = lower[static_cast<std::size_t>(d)];
    for (int k = 0; k < l; ++k) out *= p - k;
    out *= power(y[d], p - l);
  }
  return out;
}

}  // namespace

PolynomialSurface::PolynomialSurface(std::vector<Term> terms, const Vector3& centre, double length)
    : terms_(std::move(terms)), centre_(centre), length_(length) {
  if (terms_.empty()) throw ModelError("a polynomial surface needs at least one term");
  if (!(std::isfinite(length) && length > 0.0))
    throw ModelError("the length of a polynomial surface must be > 0 (m)");
  if (!centre.allFinite()) throw ModelError("the centre of a polynomial surface must be finite");
  for (std::size_t i = 0; i < terms_.size(); ++i) {
    const Term& t = terms_[i];
    if (!std::isfinite(t.coefficient)) {
      std::ostringstream s;
      s << "term " << i << ": the coefficient must be finite";
      throw ModelError(s.str());
    }
    int degree = 0;
    for (int p : t.powers) {
      if (p < 0 || p > kMaxPower) {
        std::ostringstream s;
        s << "term " << i << ": powers must be integers in [0, " << kMaxPower << "], got " << p;
        throw ModelError(s.str());
      }
      degree += p;
    }
    if (t.coefficient != 0.0) degree_ = std::max(degree_, degree);
  }
  if (degree_ == 0)
    throw ModelError("a polynomial surface needs a non-constant term (every term is constant)");
}

std::string PolynomialSurface::describe() const {
  std::ostringstream s;
  s << "polynomial surface of degree " << degree_ << " (" << terms_.size() << " terms)";
  return s.str();
}

double PolynomialSurface::value(const Vector3& x) const {
  const Vector3 y = x - centre_;
  double f = 0.0;
  for (const Term& t : terms_) f += monomial(t, y, {0, 0, 0});
  return f;
}

Vector3 PolynomialSurface::gradient(const Vector3& x) const {
  const Vector3 y = x - centre_;
  Vector3 g = Vector3::Zero();
  for (const Term& t : terms_) {
    g[0] += monomial(t, y, {1, 0, 0});
    g[1] += monomial(t, y, {0, 1, 0});
    g[2] += monomial(t, y, {0, 0, 1});
  }
  return g;
}

Matrix3 PolynomialSurface::hessian(const Vector3& x) const {
  const Vector3 y = x - centre_;
  Matrix3 H = Matrix3::Zero();
  for (const Term& t : terms_)
    for (int a = 0; a < 3; ++a)
      for (int b = a; b < 3; ++b) {
        std::array<int, 3> lower{0, 0, 0};
        ++lower[static_cast<std::size_t>(a)];
        ++lower[static_cast<std::size_t>(b)];
        const double h = monomial(t, y, lower);
        H(a, b) += h;
        if (a != b) H(b, a) += h;
      }
  return H;
}

}  // namespace hamilton

namespace hamilton {
namespace {

// `terms: [{coefficient: c, powers: [i, j, k]}, ...]` about `centre`.
std::shared_ptr<const Surface> build_polynomial(YamlMap& node, const BuildContext&) {
  const Vector3 centre = vector_or(node, "centre", Vector3::Zero());  // m
  const YamlField terms_field = node.required("terms");
  std::vector<PolynomialSurface::Term> terms;
  for (const YamlField& entry : terms_field.list(1)) {
    YamlMap t = entry.map();
    PolynomialSurface::Term term;
    term.coefficient = t.required("coefficient").number();
    const YamlField powers = t.required("powers");
    const std::vector<YamlField> p = powers.list(3);
    if (p.size() != 3) powers.fail("expected 3 powers [i, j, k] of x, y, z");
    for (std::size_t d = 0; d < 3; ++d) {
      const double v = p[d].number();
      if (v != std::floor(v) || v < 0 || v > PolynomialSurface::kMaxPower) {
        std::ostringstream s;
        s << "a power must be an integer in [0, " << PolynomialSurface::kMaxPower << "], got "
          << p[d].describe();
        p[d].fail(s.str());
      }
      term.powers[d] = static_cast<int>(v);
    }
    t.finish();
    terms.push_back(term);
  }
  auto length_field = node.optional("length");
  const double length = length_field ? length_field->positive_number() : 1.0;  // m
  return located(terms_field, [&] {
    return std::make_shared<PolynomialSurface>(std::move(terms), centre, length);
  });
}

}  // namespace
}  // namespace hamilton

HAMILTON_COMPONENT_TYPE(surface, polynomial) {
  using namespace hamilton;
  return surface_type("an algebraic surface sum c x^i y^j z^k = 0 about a centre",
                      {{"centre", "m", "[0, 0, 0]", ""},
                       {"terms", "", "", "[{coefficient: c, powers: [i, j, k]}, ...]"},
                       {"length", "m", "1", "the unit the terms' x, y, z are measured in"}},
                      build_polynomial, false,
                      "{type: polynomial, terms: [{coefficient: 1, powers: [4, 0, 0]}, "
                      "{coefficient: 1, powers: [0, 2, 0]}, {coefficient: 1, powers: [0, 0, 2]}, "
                      "{coefficient: -1, powers: [0, 0, 0]}]}",
                      Vector3(0.5, 0.6, 0.5));
}
