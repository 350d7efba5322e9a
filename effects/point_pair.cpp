#include "point_pair.hpp"

#include "hamilton/body.hpp"
#include "hamilton/errors.hpp"

namespace hamilton {

PointPair::PointPair(const std::string& owner, const Attachment& a, const Attachment& b) {
  if (!a.body && !b.body)
    throw ModelError("effect '" + owner + "': both ends are in the world; one must be on a body");
  if (a.body == b.body)
    throw ModelError("effect '" + owner + "': both ends are on body '" + a.body->name() +
                     "'; a point-to-point effect needs two different bodies (or the world)");
  int n = 0;
  for (const Attachment* end : {&a, &b}) {
    if (!end->body) continue;
    if (end->body->coordinate_count() > 12)
      throw ModelError("effect '" + owner + "': body '" + end->body->name() + "' has " +
                       std::to_string(end->body->coordinate_count()) +
                       " coordinates; point-to-point effects support at most 12 per body");
    bodies_.push_back(end->body);
    n += end->body->coordinate_count();
  }
  C_.resize(3, n);
  int o = 0;
  double sign = 1.0;  // +x_A, -x_B
  for (const Attachment* end : {&a, &b}) {
    if (end->body) {
      const int k = end->body->coordinate_count();
      C_.middleCols(o, k) = sign * end->body->point_map(end->point);
      o += k;
    } else {
      d0_ += sign * end->point;
    }
    sign = -1.0;
  }
  CtC_ = C_.transpose() * C_;
}

}  // namespace hamilton
