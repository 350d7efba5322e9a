#pragma once
// An Observer that writes every joint's own coordinates and rates
// (joints/joint_coordinates.hpp: a revolute joint's angle, a cylindrical
// joint's displacement and angle, a spherical joint's rotation vector, ...)
// as CSV, one row per reported state:
//   t, then for every joint with coordinates JOINT.NAME (rad or m) and
//   JOINT.NAME_dot (rad/s or m/s), in the System's joint order.
// Joints without coordinates of their own (fixed, distance,
// point_on_surface, coupler, prescribed_motion) have no columns.

#include <string>
#include <vector>

#include "hamilton/output_file.hpp"
#include "hamilton/simulator.hpp"

namespace hamilton {

class JointCsvWriter final : public Observer {
 public:
  /// Throws OutputError naming the path when it cannot be opened.
  explicit JointCsvWriter(const std::string& path);
  JointCsvWriter(const JointCsvWriter&) = delete;
  JointCsvWriter& operator=(const JointCsvWriter&) = delete;

  /// Throws ModelError when no joint of the model has coordinates.
  void on_start(const System& system, const State& s0) override;
  void on_step(const State& s, const Sample& sample, const MetricsAccumulator& m) override;
  /// Flushes and closes; throws OutputError when the file could not be written.
  void close() { file_.close(); }

 private:
  void write_row(const State& s);
  OutputFile file_;
  std::vector<std::size_t> joints_;  ///< constraint indices of the joints with coordinates
  const System* system_ = nullptr;
  std::string line_, rates_;  ///< a row, and its rates' half (kept: no allocation per row)
  Vector position_, rate_;    ///< one joint's coordinates and rates
};

}  // namespace hamilton
