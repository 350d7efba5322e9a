#include "hamilton/pose_csv_writer.hpp"

#include <cerrno>
#include <cstring>

#include "hamilton/body_pose.hpp"
#include "hamilton/errors.hpp"

namespace hamilton {

PoseCsvWriter::PoseCsvWriter(const std::string& path) : path_(path) {
  file_ = std::fopen(path.c_str(), "w");
  if (!file_) throw OutputError("cannot write poses to '" + path + "': " + std::strerror(errno));
}

PoseCsvWriter::~PoseCsvWriter() {
  if (file_) std::fclose(file_);
}

void PoseCsvWriter::write(const std::string& text) {
  if (std::fputs(text.c_str(), file_) < 0)
    throw OutputError("cannot write poses to '" + path_ + "': " + std::strerror(errno));
}

void PoseCsvWriter::close() {
  if (!file_) return;
  const bool ok = std::fflush(file_) == 0;
  const int err = errno;
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!ok || !closed)
    throw OutputError("cannot write poses to '" + path_ + "': " + std::strerror(ok ? errno : err));
}

void PoseCsvWriter::on_start(const System& system, const State& s0) {
  system_ = &system;
  std::string header = "t";
  for (const auto& b : system.bodies())
    for (const char* c : {"x", "y", "z", "qw", "qx", "qy", "qz"})
      header.append(",").append(b->name()).append(".").append(c);
  write(header + "\n");
  write_row(s0);
}

void PoseCsvWriter::on_step(const State& s, const Sample&, const MetricsAccumulator&) {
  write_row(s);
}

void PoseCsvWriter::write_row(const State& s) {
  line_.clear();
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", s.t);
  line_ += buf;
  for (const auto& b : system_->bodies()) {
    const BodyPose p = body_pose(*b, s.q);
    const Eigen::Quaterniond quat = p.quaternion();
    for (const double x :
         {p.position.x(), p.position.y(), p.position.z(), quat.w(), quat.x(), quat.y(), quat.z()}) {
      std::snprintf(buf, sizeof buf, ",%.12g", x);
      line_ += buf;
    }
  }
  line_ += '\n';
  write(line_);
}

}  // namespace hamilton
