#include "hamilton/joint_csv_writer.hpp"

#include "hamilton/errors.hpp"
#include "joints/joint_coordinates.hpp"

namespace hamilton {

JointCsvWriter::JointCsvWriter(const std::string& path) : file_(path, "the joint coordinates") {}

void JointCsvWriter::on_start(const System& system, const State& s0) {
  system_ = &system;
  std::string header = "t", rates;
  const auto& cs = system.constraints();
  for (std::size_t c = system.internal_constraint_count(); c < cs.size(); ++c) {
    const JointCoordinates* jc = joint_coordinates_of(*cs[c]);
    if (!jc || jc->joint_coordinate_count() == 0) continue;
    joints_.push_back(c);
    for (int i = 0; i < jc->joint_coordinate_count(); ++i) {
      const std::string column = cs[c]->name() + "." + jc->joint_coordinate_name(i);
      header += "," + column;
      rates += "," + column + "_dot";
    }
  }
  if (joints_.empty()) throw ModelError("joint coordinates: no joint of the model has any");
  file_.write(header + rates + "\n");
  write_row(s0);
}

void JointCsvWriter::on_step(const State& s, const Sample&, const MetricsAccumulator&) {
  write_row(s);
}

void JointCsvWriter::write_row(const State& s) {
  line_.clear();
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", s.t);
  line_ += buf;
  rates_.clear();
  for (const std::size_t c : joints_) {
    const Constraint& joint = *system_->constraints()[c];
    const JointCoordinates& jc = *joint_coordinates_of(joint);
    const int nj = jc.joint_coordinate_count();
    if (position_.size() < nj) {
      position_.resize(nj);
      rate_.resize(nj);
    }
    auto position = position_.head(nj), rate = rate_.head(nj);
    joint_coordinates_at(joint, jc, s.q, s.v, position, rate);
    for (int i = 0; i < nj; ++i) {
      std::snprintf(buf, sizeof buf, ",%.12g", position[i]);
      line_ += buf;
      std::snprintf(buf, sizeof buf, ",%.12g", rate[i]);
      rates_ += buf;
    }
  }
  line_ += rates_;
  line_ += '\n';
  file_.write(line_);
}

}  // namespace hamilton
