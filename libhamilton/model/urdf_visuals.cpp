#include "urdf_visuals.hpp"

#include <Eigen/Geometry>

#include "mesh_path.hpp"

namespace hamilton {

std::vector<Visual> urdf_link_visuals(const urdf::Link& link, const Matrix3& R_GL,
                                      const Vector3& p_GL, const std::string& urdf_file) {
  std::vector<Visual> out;
  for (const urdf::VisualSharedPtr& u : link.visual_array) {
    if (!u || !u->geometry) continue;
    Visual v;
    v.origin = urdf_file + " link '" + link.name + "'";
    const urdf::Geometry& g = *u->geometry;
    switch (g.type) {
      case urdf::Geometry::BOX: {
        const urdf::Vector3& d = static_cast<const urdf::Box&>(g).dim;
        v.shape = Visual::Shape::Box;
        v.size = Vector3(d.x, d.y, d.z);
        break;
      }
      case urdf::Geometry::SPHERE:
        v.shape = Visual::Shape::Sphere;
        v.size.x() = static_cast<const urdf::Sphere&>(g).radius;
        break;
      case urdf::Geometry::CYLINDER: {
        const auto& c = static_cast<const urdf::Cylinder&>(g);
        v.shape = Visual::Shape::Cylinder;
        v.size.x() = c.radius;
        v.size.y() = c.length;
        break;
      }
      case urdf::Geometry::MESH: {
        const auto& m = static_cast<const urdf::Mesh&>(g);
        v.shape = Visual::Shape::Mesh;
        v.size = Vector3(m.scale.x, m.scale.y, m.scale.z);
        v.mesh_name = m.filename;
        v.mesh_file = resolve_mesh_path(m.filename, urdf_file);
        break;
      }
      default: continue;
    }
    const urdf::Rotation& r = u->origin.rotation;
    const Matrix3 R_LV = Eigen::Quaterniond(r.w, r.x, r.y, r.z).normalized().toRotationMatrix();
    const urdf::Vector3& p = u->origin.position;
    v.R_BV = R_GL * R_LV;
    v.p_BV = p_GL + R_GL * Vector3(p.x, p.y, p.z);
    if (u->material) {
      const urdf::Color& c = u->material->color;
      // urdfdom leaves a material given by name only at zero alpha.
      if (c.a > 0.0f) v.colour = Colour{c.r, c.g, c.b, c.a};
    }
    out.push_back(std::move(v));
  }
  return out;
}

}  // namespace hamilton
