// Geometry for drawing (model/geometry.hpp): the YAML `visual:` list, URDF
// <visual> import with missing meshes, the player's defaults and surface
// meshes, body poses as the --poses CSV writes them, and the HTML page's
// escaping of names. The browser itself is tests/browser/.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "bodies/rigid_body.hpp"
#include "default_visuals.hpp"
#include "hamilton/body_pose.hpp"
#include "hamilton/errors.hpp"
#include "hamilton/pose_csv_writer.hpp"
#include "html_player.hpp"
#include "joints/point_on_surface.hpp"
#include "joints/surface.hpp"
#include "mesh_reader.hpp"
#include "model/load_model.hpp"
#include "model/urdf_loader.hpp"
#include "model/yaml_loader.hpp"
#include "player_page.hpp"
#include "schemes/scheme_factory.hpp"
#include "support/temp_directory.hpp"
#include "surface_mesh.hpp"

namespace hamilton {
namespace {

namespace fs = std::filesystem;
const std::string kModels = HAMILTON_MODELS_DIR;

std::string read_all(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(YamlVisuals, EveryPrimitiveAndBothMeshFilesAreRead) {
  const Model m = load_model(kModels + "/visual_primitives.yaml");
  const auto& upper = m.geometry.visuals.at("upper");
  const auto& lower = m.geometry.visuals.at("lower");
  ASSERT_EQ(upper.size(), 4u);
  ASSERT_EQ(lower.size(), 2u);
  EXPECT_EQ(upper[0].shape, Visual::Shape::Box);
  EXPECT_EQ(upper[0].size, Vector3(1.0, 0.04, 0.04));
  EXPECT_EQ(upper[0].p_BV, Vector3(0.5, 0, 0));
  ASSERT_TRUE(upper[0].colour.has_value());
  EXPECT_DOUBLE_EQ(upper[0].colour->r, 0.85);
  EXPECT_EQ(upper[1].shape, Visual::Shape::Cylinder);
  EXPECT_DOUBLE_EQ(upper[1].size.x(), 0.05);  // radius
  EXPECT_DOUBLE_EQ(upper[1].size.y(), 0.1);   // length
  // `axis` is the visual's z.
  EXPECT_LT((upper[1].R_BV.col(2) - Vector3::UnitY()).norm(), 1e-15);
  EXPECT_EQ(upper[2].shape, Visual::Shape::Sphere);
  EXPECT_EQ(lower[0].shape, Visual::Shape::Capsule);
  EXPECT_EQ(upper[3].shape, Visual::Shape::Mesh);
  EXPECT_EQ(lower[1].shape, Visual::Shape::Mesh);
  EXPECT_TRUE(fs::exists(upper[3].mesh_file)) << upper[3].mesh_file;
  EXPECT_TRUE(fs::exists(lower[1].mesh_file)) << lower[1].mesh_file;
  // rpy [pi/2, 0, 0]: the prism's z along -y of the body.
  EXPECT_LT((lower[1].R_BV.col(2) - Vector3(0, -1, 0)).norm(), 1e-12);
}

TEST(YamlVisuals, BadEntriesNameTheField) {
  const std::string body = R"(
bodies:
  - name: p
    type: particle
    mass: 1
    position: [0, 0, 0]
    visual:
      - VISUAL
)";
  auto message = [&](const std::string& visual) {
    std::string text = body;
    text.replace(text.find("VISUAL"), 6, visual);
    try {
      load_yaml_model_from_string(text, "v.yaml");
    } catch (const ModelFileError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message("{type: cone, radius: 1}").find("v.yaml:8"), std::string::npos);
  EXPECT_NE(message("{type: cone, radius: 1}").find("cone"), std::string::npos);
  EXPECT_NE(message("{type: sphere, radius: -1}").find("radius"), std::string::npos);
  EXPECT_NE(message("{type: box, size: [1, 1, 1], colour: [2, 0, 0]}").find("[0, 1]"),
            std::string::npos);
  EXPECT_NE(message("{type: box, size: [1, 1, 1], colour: [1, 0, 0], shine: 3}").find("shine"),
            std::string::npos);
  // A mesh that is not there is drawn as a box: no error, no file.
  const std::string text =
      body.substr(0, body.find("VISUAL")) + "{type: mesh, file: no/such.stl}\n";
  const Model m = load_yaml_model_from_string(text, "v.yaml");
  ASSERT_EQ(m.geometry.visuals.at("p").size(), 1u);
  EXPECT_TRUE(m.geometry.visuals.at("p")[0].mesh_file.empty());
}

TEST(MeshFiles, ObjAndStlAreReadWithTheirExtent) {
  std::string error;
  // The prism: vertices at 30 + 60 k degrees on a circle of radius 0.12 / sqrt 3, so
  // 0.12 m across the flats along x; 0.05 m thick.
  const viewer::TriangleMesh prism =
      viewer::read_mesh(kModels + "/meshes/hex_prism.obj", Vector3::Ones(), error);
  ASSERT_FALSE(prism.empty()) << error;
  EXPECT_EQ(prism.positions.size(), 12u * 3);
  EXPECT_EQ(prism.indices.size(), (2 * 4 + 6 * 2) * 3u);  // hexagons as 4 triangles, sides as 2
  double x = 0, z = 0;
  for (std::size_t i = 0; i < prism.positions.size(); i += 3) {
    x = std::max(x, prism.positions[i]);
    z = std::max(z, prism.positions[i + 2]);
  }
  EXPECT_NEAR(x, 0.06, 1e-6);  // half the width across the flats
  EXPECT_NEAR(z, 0.025, 1e-6);
  const viewer::TriangleMesh pyramid =
      viewer::read_mesh(kModels + "/meshes/pyramid.stl", Vector3(2, 2, 2), error);
  ASSERT_FALSE(pyramid.empty()) << error;
  EXPECT_EQ(pyramid.indices.size(), 6u * 3);
  double top = 0;
  for (std::size_t i = 2; i < pyramid.positions.size(); i += 3)
    top = std::max(top, pyramid.positions[i]);
  EXPECT_NEAR(top, 0.24, 1e-6);  // the apex at 0.12 m, scaled by 2
  EXPECT_TRUE(viewer::read_mesh(kModels + "/bowl.yaml", Vector3::Ones(), error).empty());
  EXPECT_FALSE(error.empty());
}

// Every <visual> of the UR5 becomes a visual of the body carrying its link;
// its meshes are not in the repository, so each is a placeholder.
TEST(UrdfVisuals, EveryVisualIsKeptAndMissingMeshesArePlaceholders) {
  const std::string path = kModels + "/urdf/ur5_robot.urdf";
  const std::string xml = read_all(path);
  std::size_t visuals = 0;
  for (std::size_t at = xml.find("<visual>"); at != std::string::npos;
       at = xml.find("<visual>", at + 1))
    ++visuals;
  ASSERT_GT(visuals, 5u);
  const Model m = load_urdf_model(path);
  std::size_t kept = 0;
  for (const auto& [body, list] : m.geometry.visuals) {
    kept += list.size();
    for (const Visual& v : list) {
      EXPECT_EQ(v.shape, Visual::Shape::Mesh);
      EXPECT_TRUE(v.mesh_file.empty());  // not in the repository
      EXPECT_EQ(v.mesh_name.rfind("package://example-robot-data/", 0), 0u) << v.mesh_name;
      EXPECT_NE(v.origin.find("link '"), std::string::npos);
    }
  }
  EXPECT_EQ(kept, visuals);
}

// package:// and relative names are found next to the URDF; a box keeps its
// origin, composed with the link's place in a merged body.
TEST(UrdfVisuals, PackageAndRelativeMeshesAndMergedLinks) {
  const testing::TempDirectory scratch("geometry_urdf");
  const std::string dir = scratch.path().string();
  fs::create_directories(dir + "/my_robot/meshes");
  fs::copy_file(kModels + "/meshes/pyramid.stl", dir + "/my_robot/meshes/p.stl");
  const std::string urdf = R"(<robot name="r">
  <link name="base"/>
  <link name="arm">
    <inertial><mass value="1"/><inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 0.5"/><geometry><mesh filename="package://my_robot/meshes/p.stl"/></geometry>
      <material name="red"><color rgba="1 0 0 1"/></material></visual>
  </link>
  <link name="tip">
    <visual><origin xyz="0.1 0 0"/><geometry><box size="0.1 0.2 0.3"/></geometry></visual>
    <visual><geometry><mesh filename="my_robot/meshes/p.stl" scale="2 2 2"/></geometry></visual>
  </link>
  <joint name="j" type="revolute"><parent link="base"/><child link="arm"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="weld" type="fixed"><parent link="arm"/><child link="tip"/><origin xyz="0 0 1"/></joint>
</robot>)";
  const Model m = load_urdf_model(scratch.write("r.urdf", urdf).string());
  const auto& arm = m.geometry.visuals.at("arm");  // tip merged into arm
  ASSERT_EQ(arm.size(), 3u);
  EXPECT_EQ(fs::path(arm[0].mesh_file), fs::path(dir + "/my_robot/meshes/p.stl"));
  EXPECT_EQ(arm[0].p_BV, Vector3(0, 0, 0.5));
  ASSERT_TRUE(arm[0].colour.has_value());
  EXPECT_EQ(arm[0].colour->r, 1.0);
  EXPECT_EQ(arm[1].shape, Visual::Shape::Box);
  EXPECT_EQ(arm[1].size, Vector3(0.1, 0.2, 0.3));
  EXPECT_LT((arm[1].p_BV - Vector3(0.1, 0, 1.0)).norm(), 1e-15);  // weld origin + visual origin
  EXPECT_EQ(arm[2].size, Vector3(2, 2, 2));
  EXPECT_EQ(fs::path(arm[2].mesh_file), fs::path(dir + "/my_robot/meshes/p.stl"));
}

// Defaults: the crank of the four-bar (a rod, joints at 0 and 0.3 m) is a
// capsule spanning its joint points along x; the heavy top is its inertia box.
TEST(DefaultVisuals, RodsSpanTheirJointPointsCompactBodiesAreTheirInertiaBox) {
  const Model fourbar = load_model(kModels + "/S4_fourbar.yaml");
  const Body& crank = *fourbar.system.bodies()[0];
  const double L = viewer::scene_scale(fourbar.system, fourbar.initial.state);
  EXPECT_GT(L, 1.0);
  EXPECT_LT(L, 3.0);
  const std::vector<Visual> v = viewer::default_visuals(crank, fourbar.system, L);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].shape, Visual::Shape::Capsule);
  EXPECT_NEAR(v[0].size.y(), 0.3, 1e-12);
  EXPECT_LT((v[0].p_BV - Vector3(0.15, 0, 0)).norm(), 1e-12);
  EXPECT_LT(std::abs(std::abs(v[0].R_BV.col(2).x()) - 1.0), 1e-12);

  const Model top = load_model(kModels + "/heavy_top.yaml");
  const auto& body = dynamic_cast<const RigidBody&>(*top.system.bodies()[0]);
  const std::vector<Visual> b = viewer::default_visuals(body, top.system, 1.0);
  ASSERT_EQ(b[0].shape, Visual::Shape::Box);
  // The box's own inertia, m (a_j^2 + a_k^2) / 12, is the body's (principal axes).
  const Vector3 a = b[0].size;
  const Matrix3 J_box = b[0].R_BV *
                        Vector3(a.y() * a.y() + a.z() * a.z(), a.x() * a.x() + a.z() * a.z(),
                                a.x() * a.x() + a.y() * a.y())
                            .asDiagonal() *
                        b[0].R_BV.transpose() * (body.mass() / 12.0);
  EXPECT_LT((J_box - body.inertia()).norm(), 1e-9 * body.inertia().norm());

  const Model bowl = load_model(kModels + "/bowl.yaml");
  EXPECT_EQ(viewer::default_visuals(*bowl.system.bodies()[0], bowl.system, 1.0)[0].shape,
            Visual::Shape::Sphere);
}

// The surfaces' meshes lie on them: the paraboloid's height field exactly,
// the marched sphere to second order in the cell size.
TEST(SurfaceMesh, VerticesLieOnTheSurface) {
  const Paraboloid bowl(0.5, 0.5);
  const viewer::TriangleMesh hf =
      viewer::mesh_surface(bowl, Vector3(-1, -1, -0.1), Vector3(1, 1, 1), 20);
  ASSERT_EQ(hf.positions.size(), 21u * 21u * 3u);
  for (std::size_t i = 0; i < hf.positions.size(); i += 3)
    EXPECT_NEAR(bowl.value(Vector3(hf.positions[i], hf.positions[i + 1], hf.positions[i + 2])), 0,
                1e-15);
  const std::string yaml = R"(
bodies:
  - {name: p, type: particle, mass: 1, position: [0, 0, 1]}
joints:
  - {name: s, type: point_on_surface, body: p, surface: {type: sphere, centre: [0, 0, 0], radius: 1}}
)";
  const Model m = load_yaml_model_from_string(yaml, "s.yaml");
  const auto& joint = dynamic_cast<const PointOnSurface&>(*m.system.constraints().back());
  for (const int cells : {10, 20}) {
    const viewer::TriangleMesh ball = viewer::mesh_surface(
        joint.surface(), Vector3(-1.5, -1.5, -1.5), Vector3(1.5, 1.5, 1.5), cells);
    ASSERT_FALSE(ball.empty());
    double worst = 0;
    for (std::size_t i = 0; i < ball.positions.size(); i += 3)
      worst = std::max(
          worst,
          std::abs(Vector3(ball.positions[i], ball.positions[i + 1], ball.positions[i + 2]).norm() -
                   1.0));
    const double h = 3.0 / cells;
    EXPECT_LT(worst, 0.5 * h * h) << cells << " cells";  // the chord's sag, h^2 / (8 R) and more
  }
}

// --poses: the generic pose (point and direction maps) agrees with the
// rigid body's own read-back, the quaternion is unit with w >= 0.
TEST(PoseCsv, PositionAndQuaternionOfEveryBody) {
  const Model m = load_model(kModels + "/S4_fourbar.yaml");
  auto scheme = make_scheme(m.system, SchemeSpec{});
  const testing::TempDirectory dir("geometry_poses");
  const std::string path = (dir / "poses.csv").string();
  RunOptions o;
  o.duration = 0.05;
  {
    PoseCsvWriter writer(path);
    ASSERT_TRUE(simulate(m.system, *scheme, m.initial.state, o, &writer).completed);
    writer.close();
  }
  std::ifstream in(path);
  std::string header, line, last;
  std::getline(in, header);
  EXPECT_EQ(
      header.rfind("t,crank.x,crank.y,crank.z,crank.qw,crank.qx,crank.qy,crank.qz,coupler.x", 0),
      0u)
      << header;
  int rows = 0;
  while (std::getline(in, line)) {
    last = line;
    ++rows;
  }
  EXPECT_EQ(rows, 51);
  std::vector<double> v;
  std::stringstream cells(last);
  for (std::string c; std::getline(cells, c, ',');) v.push_back(std::stod(c));
  ASSERT_EQ(v.size(), 1u + 7u * 3u);
  // The state at the end, read back by RigidBody itself.
  const State& s = scheme->state();
  EXPECT_NEAR(s.t, 0.05, 1e-12);
  for (std::size_t b = 0; b < 3; ++b) {
    const auto& body = dynamic_cast<const RigidBody&>(*m.system.bodies()[b]);
    const auto q = s.q.segment(body.offset(), 12);
    const Vector3 p = body.origin_position(q);
    const Eigen::Quaterniond quat(v[1 + 7 * b + 3], v[1 + 7 * b + 4], v[1 + 7 * b + 5],
                                  v[1 + 7 * b + 6]);
    EXPECT_NEAR(quat.norm(), 1.0, 1e-10);
    EXPECT_GE(quat.w(), 0.0);
    EXPECT_LT((Vector3(v[1 + 7 * b], v[2 + 7 * b], v[3 + 7 * b]) - p).norm(), 1e-10);
    EXPECT_LT((quat.toRotationMatrix() - RigidBody::orientation(q)).norm(), 1e-10);
  }
}

// The page holds the names as escaped JSON only: no markup from the model.
TEST(HtmlPlayerPage, NamesAreDataNeverMarkup) {
  if (!viewer::player_available()) GTEST_SKIP() << viewer::player_unavailable_reason();
  const std::string yaml = R"(
name: "</script><img src=x onerror=alert(1)>"
description: "<!-- & -->"
bodies:
  - {name: "</script><b>x</b>", type: particle, mass: 1, position: [0, 0, 1]}
)";
  const Model m = load_yaml_model_from_string(yaml, "evil.yaml");
  auto scheme = make_scheme(m.system, SchemeSpec{});
  const testing::TempDirectory dir("geometry_page");
  const std::string path = (dir / "evil.html").string();
  RunOptions o;
  o.duration = 0.5;
  o.dt = 0.01;
  viewer::HtmlPlayer page(path, m, o.dt, o.duration);
  EXPECT_FALSE(fs::exists(path));  // written whole at the end, under a .part name first
  ASSERT_TRUE(simulate(m.system, *scheme, m.initial.state, o, &page).completed);
  page.finish(scheme->description(), std::nullopt);
  EXPECT_FALSE(fs::exists(path + ".part"));
  const std::string html = read_all(path);
  EXPECT_EQ(html.find("<img"), std::string::npos);
  EXPECT_EQ(html.find("<b>"), std::string::npos);
  EXPECT_EQ(html.find("<!-- &"), std::string::npos);
  EXPECT_NE(html.find("\\u003c/script\\u003e\\u003cimg src=x onerror=alert(1)\\u003e"),
            std::string::npos);
  EXPECT_NE(html.find("Permission is hereby granted"), std::string::npos);  // three.js's licence
  EXPECT_EQ(html.find("src=\"http"), std::string::npos);
  // 0.5 s at 30 frames per second, and the start.
  EXPECT_NE(html.find("\"frame_stride\":3"), std::string::npos);

  // A failed run's page carries its reason, escaped like the names.
  viewer::HtmlPlayer failed(path, m, o.dt, o.duration);
  ASSERT_TRUE(simulate(m.system, *scheme, m.initial.state, o, &failed).completed);
  failed.finish("endpoint", std::string("Newton failed at </script>"));
  EXPECT_NE(read_all(path).find("\"failure\":\"Newton failed at \\u003c/script\\u003e\""),
            std::string::npos);
}

}  // namespace
}  // namespace hamilton
