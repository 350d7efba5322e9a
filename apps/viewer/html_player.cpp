#include "html_player.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>

#include "default_visuals.hpp"
#include "hamilton/body_pose.hpp"
#include "hamilton/errors.hpp"
#include "hamilton/logging.hpp"
#include "joints/point_on_surface.hpp"
#include "mesh_reader.hpp"
#include "player_page.hpp"
#include "surface_mesh.hpp"

namespace hamilton::viewer {

namespace {

constexpr double kFramesPerSecond = 30.0;  // of simulated time
constexpr long kMaxFrames = 3000;

// A JSON string that is also safe inside a <script> element: <, > and &
// escaped, so no name can close the element or open a comment.
std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    char buf[8];
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '<':
      case '>':
      case '&':
        std::snprintf(buf, sizeof buf, "\\u%04x", c);
        out += buf;
        break;
      default:
        if (c < 0x20) {
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        } else {
          out += ch;
        }
    }
  }
  return out + "\"";
}

void append_number(std::string& out, double x, const char* format = "%.6g") {
  if (!std::isfinite(x)) {
    out += "null";
    return;
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, format, x);
  out += buf;
}

template <class Range>
void append_array(std::string& out, const Range& values, const char* format = "%.6g") {
  out += '[';
  bool first = true;
  for (const double x : values) {
    if (!first) out += ',';
    first = false;
    append_number(out, x, format);
  }
  out += ']';
}

void append_vector(std::string& out, const Vector3& v) {
  append_array(out, std::vector<double>{v.x(), v.y(), v.z()});
}

void append_quaternion(std::string& out, const Matrix3& R) {
  const BodyPose X{Vector3::Zero(), R};
  const Eigen::Quaterniond q = X.quaternion();
  append_array(out, std::vector<double>{q.w(), q.x(), q.y(), q.z()});
}

const char* shape_name(Visual::Shape s) {
  switch (s) {
    case Visual::Shape::Box: return "box";
    case Visual::Shape::Sphere: return "sphere";
    case Visual::Shape::Cylinder: return "cylinder";
    case Visual::Shape::Capsule: return "capsule";
    case Visual::Shape::Mesh: return "mesh";
  }
  return "box";
}

void append_visual(std::string& out, const Visual& v, const Colour& fallback,
                   const TriangleMesh* mesh, bool placeholder) {
  out += "{\"shape\":\"";
  out += shape_name(v.shape);
  out += "\",\"size\":";
  append_vector(out, v.size);
  out += ",\"p\":";
  append_vector(out, v.p_BV);
  out += ",\"q\":";
  append_quaternion(out, v.R_BV);
  const Colour c = v.colour.value_or(fallback);
  out += ",\"colour\":";
  append_array(out, std::vector<double>{c.r, c.g, c.b, c.a}, "%.3g");
  if (placeholder) out += ",\"placeholder\":true";
  if (mesh) {
    out += ",\"positions\":";
    append_array(out, mesh->positions);
    out += ",\"indices\":[";
    for (std::size_t i = 0; i < mesh->indices.size(); ++i) {
      if (i) out += ',';
      out += std::to_string(mesh->indices[i]);
    }
    out += ']';
  }
  out += '}';
}

// A model's visual as drawn: meshes read from their files (their vertices
// scaled, the visual's size then 1), missing or unreadable ones as the
// body's box.
void append_model_visual(std::string& out, const Visual& v, const Body* body, const System& system,
                         double scale, const Colour& fallback) {
  if (v.shape != Visual::Shape::Mesh) return append_visual(out, v, fallback, nullptr, false);
  TriangleMesh mesh;
  if (v.mesh_file.empty()) {
    logger()->info("{}: mesh '{}' not found; drawn as a box of the body's size", v.origin,
                   v.mesh_name);
  } else {
    std::string error;
    mesh = read_mesh(v.mesh_file, v.size, error);
    if (mesh.empty())
      logger()->info("{}: mesh '{}' cannot be read ({}); drawn as a box of the body's size",
                     v.origin, v.mesh_file, error);
  }
  if (mesh.empty()) {
    const Visual box = body ? placeholder_box(*body, system, v, scale) : Visual{};
    return append_visual(out, box, fallback, nullptr, true);
  }
  Visual drawn = v;
  drawn.size = Vector3::Ones();
  append_visual(out, drawn, fallback, &mesh, false);
}

}  // namespace

struct HtmlPlayer::SurfaceUse {
  const PointOnSurface* joint;
  Eigen::AlignedBox3d box;
};

HtmlPlayer::HtmlPlayer(const std::string& path, const Model& model, double dt, double duration)
    : path_(path), part_(path + ".part"), model_(model), dt_(dt), duration_(duration) {
  if (!player_available())
    throw OutputError("cannot write the 3-D player '" + path + "': " + player_unavailable_reason());
  file_ = std::fopen(part_.c_str(), "w");
  if (!file_)
    throw OutputError("cannot write the 3-D player '" + path + "': " + std::strerror(errno));
  const double steps = std::ceil(duration / dt - 1e-9);
  stride_ = std::max(1L, std::lround(1.0 / (kFramesPerSecond * dt)));
  stride_ = std::max(stride_, static_cast<long>(std::ceil(steps / double(kMaxFrames))));
}

HtmlPlayer::~HtmlPlayer() {
  if (file_) {
    std::fclose(file_);
    std::remove(part_.c_str());
  }
}

void HtmlPlayer::on_start(const System& system, const State& s0) {
  scale_ = scene_scale(system, s0);
  for (const auto& c : system.constraints())
    if (const auto* j = dynamic_cast<const PointOnSurface*>(c.get())) surfaces_.push_back({j, {}});
  Vector g(system.constraint_count());
  if (g.size() > 0) system.constraints(s0.q, s0.t, g);
  energy_peak_ = 0.0;
  constraint_peak_ = g.size() > 0 ? g.cwiseAbs().maxCoeff() : 0.0;
  add_frame(s0);
}

void HtmlPlayer::on_step(const State& s, const Sample& sample, const MetricsAccumulator&) {
  ++steps_;
  ++since_frame_;
  // The balance: dE with the work of dampers, loads and impacts accounted for.
  energy_peak_ = std::max(energy_peak_, std::abs(sample.balance));
  constraint_peak_ = std::max(constraint_peak_, sample.position_error);
  for (SurfaceUse& u : surfaces_) u.box.extend(body_pose(u.joint->body(), s.q).position);
  if (since_frame_ >= stride_) add_frame(s);
  last_ = s;
}

void HtmlPlayer::add_frame(const State& s) {
  times_.push_back(s.t);
  for (const auto& b : model_.system.bodies()) {
    const BodyPose X = body_pose(*b, s.q);
    const Eigen::Quaterniond q = X.quaternion();
    poses_.insert(poses_.end(),
                  {X.position.x(), X.position.y(), X.position.z(), q.w(), q.x(), q.y(), q.z()});
  }
  for (SurfaceUse& u : surfaces_) u.box.extend(body_pose(u.joint->body(), s.q).position);
  energy_.push_back(energy_peak_);
  constraint_.push_back(constraint_peak_);
  energy_peak_ = constraint_peak_ = 0.0;
  since_frame_ = 0;
}

std::string HtmlPlayer::page_data(const std::string& scheme,
                                  const std::optional<std::string>& failure) const {
  const System& system = model_.system;
  const auto& geometry = model_.geometry.visuals;
  std::string d = "{\"model\":{\"name\":" + json_string(model_.name) +
                  ",\"description\":" + json_string(model_.description) +
                  ",\"source\":" + json_string(model_.source) + "}";
  d += ",\"run\":{\"scheme\":" + json_string(scheme) + ",\"dt\":";
  append_number(d, dt_);
  d += ",\"duration\":";
  append_number(d, duration_);
  d += ",\"steps\":" + std::to_string(steps_) + ",\"frame_stride\":" + std::to_string(stride_);
  d += ",\"failure\":" + (failure ? json_string(*failure) : std::string("null")) + "}";
  d += ",\"scale\":";
  append_number(d, scale_);

  d += ",\"bodies\":[";
  for (std::size_t i = 0; i < system.bodies().size(); ++i) {
    const Body& b = *system.bodies()[i];
    if (i) d += ',';
    d += "{\"name\":" + json_string(b.name()) + ",\"type\":" + json_string(std::string(b.type())) +
         ",\"com\":";
    append_vector(d, b.centre_of_mass());
    d += ",\"visuals\":[";
    const auto it = geometry.find(b.name());
    const std::vector<Visual> visuals = it != geometry.end() && !it->second.empty()
                                            ? it->second
                                            : default_visuals(b, system, scale_);
    for (std::size_t k = 0; k < visuals.size(); ++k) {
      if (k) d += ',';
      append_model_visual(d, visuals[k], &b, system, scale_, body_colour(i));
    }
    d += "]}";
  }
  d += "]";

  // Fixed in the world: the model's, then the joints' surfaces over where
  // they were used (the box the body went through, widened).
  d += ",\"world\":[";
  bool first = true;
  if (const auto it = geometry.find("world"); it != geometry.end())
    for (const Visual& v : it->second) {
      if (!first) d += ',';
      first = false;
      append_model_visual(d, v, nullptr, system, scale_, Colour{0.55, 0.55, 0.55, 1.0});
    }
  for (const SurfaceUse& u : surfaces_) {
    if (u.box.isEmpty()) continue;
    // The same margin on every side, so a path along a valley still shows the valley.
    const Vector3 margin =
        Vector3::Constant(std::max(0.3 * u.box.sizes().maxCoeff(), 0.15 * scale_));
    const TriangleMesh mesh =
        mesh_surface(u.joint->surface(), u.box.min() - margin, u.box.max() + margin, 40);
    if (mesh.empty()) continue;
    Visual v;
    v.shape = Visual::Shape::Mesh;
    v.colour = Colour{0.45, 0.62, 0.85, 0.45};
    if (!first) d += ',';
    first = false;
    append_visual(d, v, *v.colour, &mesh, false);
  }
  d += "]";

  d += ",\"joints\":[";
  const std::vector<JointMarker> markers = joint_markers(system);
  for (std::size_t i = 0; i < markers.size(); ++i) {
    if (i) d += ',';
    d += "{\"name\":" + json_string(markers[i].name) +
         ",\"body\":" + std::to_string(markers[i].body) + ",\"p\":";
    append_vector(d, markers[i].p);
    d += ",\"q\":";
    append_quaternion(d, markers[i].R);
    d += "}";
  }
  d += "]";

  d += ",\"frames\":{\"t\":";
  append_array(d, times_, "%.9g");
  d += ",\"poses\":";
  append_array(d, poses_);
  d += "},\"series\":{\"t\":";
  append_array(d, times_, "%.9g");
  d += ",\"energy\":";
  append_array(d, energy_, "%.3g");
  d += ",\"constraint\":";
  append_array(d, constraint_, "%.3g");
  d += "}}";
  return d;
}

void HtmlPlayer::finish(const std::string& scheme, const std::optional<std::string>& failure) {
  if (since_frame_ > 0) add_frame(last_);  // the last state, whatever the stride
  const std::string page = player_page_before_data() +
                           "<script type=\"application/json\" id=\"hamilton-data\">" +
                           page_data(scheme, failure) + "</script>" + player_page_after_data();
  const bool written = std::fwrite(page.data(), 1, page.size(), file_) == page.size();
  const bool flushed = std::fflush(file_) == 0;
  const int err = errno;
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  std::error_code ec;
  if (written && flushed && closed) std::filesystem::rename(part_, path_, ec);
  if (!(written && flushed && closed) || ec) {
    std::remove(part_.c_str());
    throw OutputError("cannot write the 3-D player '" + path_ +
                      "': " + (ec ? ec.message() : std::string(std::strerror(err))));
  }
}

}  // namespace hamilton::viewer
