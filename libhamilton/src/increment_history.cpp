#include "hamilton/increment_history.hpp"

#include <cmath>

namespace hamilton {

void IncrementHistory::reset(Index size) {
  for (Vector& d : increments_) d = Vector::Zero(size);
  count_ = 0;
}

void IncrementHistory::push(double h, const Vector& increment) {
  head_ = (head_ + 1) % depth;
  increments_[std::size_t(head_)] = increment;
  sizes_[std::size_t(head_)] = h;
  if (count_ < depth) ++count_;
}

bool IncrementHistory::predict(double h, Vector& out) const {
  if (count_ < depth || !(h != 0.0)) return false;
  // Nodes: s_0 = 0 (the last step end, position X_0 = 0) and the earlier
  // ends s_j = -(h_1 + ... + h_j), X_j = -(D_1 + ... + D_j), newest first.
  std::array<double, depth + 1> s{};
  std::array<std::size_t, depth> slot{};
  for (int j = 1; j <= depth; ++j) {
    slot[std::size_t(j - 1)] = std::size_t((head_ - (j - 1) + depth) % depth);
    s[std::size_t(j)] = s[std::size_t(j - 1)] - sizes_[slot[std::size_t(j - 1)]];
  }
  for (int i = 0; i <= depth; ++i)
    for (int j = i + 1; j <= depth; ++j)
      if (std::abs(s[std::size_t(i)] - s[std::size_t(j)]) <= 1e-3 * std::abs(h)) return false;
  // Lagrange weights w_j at h: P(h) = sum_j w_j X_j, so (X_j being the
  // cumulative sums) D_i's coefficient is -(w_i + ... + w_depth).
  std::array<double, depth + 1> w{};
  for (int j = 1; j <= depth; ++j) {
    double l = 1.0;
    for (int i = 0; i <= depth; ++i)
      if (i != j) l *= (h - s[std::size_t(i)]) / (s[std::size_t(j)] - s[std::size_t(i)]);
    w[std::size_t(j)] = l;
  }
  double c = 0.0;
  for (int i = depth; i >= 1; --i) {
    c -= w[std::size_t(i)];
    const Vector& d = increments_[slot[std::size_t(i - 1)]];
    if (i == depth)
      out = c * d;
    else
      out += c * d;
  }
  return true;
}

}  // namespace hamilton
