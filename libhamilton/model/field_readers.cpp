#include "field_readers.hpp"

#include <Eigen/LU>
#include <sstream>
#include <string>

#include "hamilton/body.hpp"
#include "hamilton/rotation.hpp"

namespace hamilton {

void read_initial_vector3(const YamlField& field, Eigen::Ref<Vector> values,
                          std::vector<std::optional<FieldLocation>>& free) {
  if (!field.is_list() || field.node().size() != 3)
    field.fail("expected a list of 3 entries [x, y, z], each a number or 'free', got " +
               field.describe());
  const std::vector<YamlField> entries = field.list();
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const YamlField& e = entries[i];
    const Index k = static_cast<Index>(i);
    if (e.is_word("free")) {
      values[k] = 0.0;
      free[i] = e.location();
      continue;
    }
    double parsed = 0.0;
    if (!e.node().IsScalar() || !YAML::convert<double>::decode(e.node(), parsed))
      e.fail("expected a number or 'free', got " + e.describe());
    values[k] = e.number();  // also rejects quoted numbers and NaN/inf
  }
}

Matrix3 read_matrix3(const YamlField& field) {
  if (!field.is_list() || field.node().size() != 3)
    field.fail("expected a 3x3 matrix, a list of 3 rows [[a, b, c], [d, e, f], [g, h, i]], got " +
               field.describe());
  Matrix3 M;
  const std::vector<YamlField> rows = field.list();
  for (Index i = 0; i < 3; ++i) {
    const YamlField& row = rows[static_cast<std::size_t>(i)];
    if (!row.is_list() || row.node().size() != 3)
      row.fail("expected a row of 3 numbers, got " + row.describe());
    const std::vector<YamlField> entries = row.list();
    for (Index j = 0; j < 3; ++j) M(i, j) = entries[static_cast<std::size_t>(j)].number();
  }
  return M;
}

Matrix3 read_orientation(const YamlField& field) {
  YamlMap m = field.map();
  auto rpy = m.optional("rpy");
  auto axis_angle = m.optional("axis_angle");
  auto matrix = m.optional("matrix");
  const int given = int(rpy.has_value()) + int(axis_angle.has_value()) + int(matrix.has_value());
  if (given != 1) {
    m.finish();  // an unknown key is the more likely mistake
    field.fail(given == 0 ? "give one of 'rpy', 'axis_angle' or 'matrix'"
                          : "give only one of 'rpy', 'axis_angle' and 'matrix'");
  }
  Matrix3 R;
  if (rpy) {
    const Vector3 a = rpy->vector3();  // rad
    R = rotation_from_rpy(a[0], a[1], a[2]);
  } else if (axis_angle) {
    YamlMap aa = axis_angle->map();
    const YamlField axis_field = aa.required("axis");
    const Vector3 axis = axis_field.vector3();
    const double angle = aa.required("angle").number();  // rad
    aa.finish();
    if (!(axis.norm() > 0.0)) axis_field.fail("the rotation axis must not be zero");
    R = rotation_from_axis_angle(axis, angle);
  } else {
    const Matrix3 M = read_matrix3(*matrix);
    if (!is_rotation(M, 1e-9)) {
      std::ostringstream s;
      s << "not a rotation matrix: max |R^T R - I| = "
        << (M.transpose() * M - Matrix3::Identity()).cwiseAbs().maxCoeff()
        << ", det R = " << M.determinant() << " (need orthonormal rows to 1e-9 and det +1)";
      matrix->fail(s.str());
    }
    R = nearest_rotation(M);  // round-off of the given digits, so the directors are exact
  }
  m.finish();
  return R;
}

Vector3 read_axis(const YamlField& field) {
  const Vector3 a = field.vector3();
  if (!(a.norm() > 0.0)) field.fail("an axis must be a nonzero vector");
  return a;
}

Matrix3 read_frame_orientation(YamlMap& m) {
  auto orientation = m.optional("orientation");
  auto axis = m.optional("axis");
  if (orientation && axis)
    axis->fail("give either 'orientation' or 'axis' (the frame's z axis), not both");
  if (orientation) return read_orientation(*orientation);
  if (axis) return frame_around_axis(read_axis(*axis));
  return Matrix3::Identity();
}

double non_negative(const YamlField& f, const char* unit) {
  const double x = f.number();
  if (x < 0.0) {
    std::ostringstream s;
    s << "must be >= 0 (" << unit << "), got " << f.describe();
    f.fail(s.str());
  }
  return x;
}

Vector3 vector_or(YamlMap& node, const char* key, const Vector3& fallback) {
  auto f = node.optional(key);
  return f ? f->vector3() : fallback;
}

Vector3 body_point(YamlMap& node, const char* key, const Body& body) {
  auto p = node.optional(key);
  if (!p) return Vector3::Zero();
  const Vector3 point = p->vector3();
  if (!body.has_extent() && point.norm() != 0.0)
    p->fail("body '" + body.name() + "' is a " + std::string(body.type()) +
            " and has no extent: the point must be [0, 0, 0]");
  return point;
}

}  // namespace hamilton
