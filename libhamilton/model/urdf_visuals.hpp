#pragma once
// A URDF link's <visual> elements as Visuals of the body that carries the
// link (docs/urdf.md): box, sphere, cylinder and mesh, with their <origin>
// and the colour of their <material>. Mesh names (package://, relative) are
// resolved against the URDF file; one that is not found is drawn as a box
// of the body's size, with one notice naming it (by the player).
//
// Internal to hamilton_model (includes urdfdom's headers).

#include <urdf_model/link.h>

#include <string>
#include <vector>

#include "geometry.hpp"

namespace hamilton {

// X_GL = (R_GL, p_GL): the link frame in the frame of the body carrying it.
std::vector<Visual> urdf_link_visuals(const urdf::Link& link, const Matrix3& R_GL,
                                      const Vector3& p_GL, const std::string& urdf_file);

}  // namespace hamilton
