#pragma once
// An Observer that writes every body's pose (body_pose.hpp) as CSV, one row
// per reported state:
//   t, then for every body BODY.x, BODY.y, BODY.z (m, world, the body
//   frame's origin) and BODY.qw, BODY.qx, BODY.qy, BODY.qz (the unit
//   quaternion of the body axes in world, w >= 0)
// in the order of a MuJoCo free joint's qpos (position, then w, x, y, z),
// bodies in model order. A particle's quaternion is (1, 0, 0, 0).
// Rows are written whole, each write checked.

#include <cstdio>
#include <string>

#include "hamilton/simulator.hpp"

namespace hamilton {

class PoseCsvWriter final : public Observer {
 public:
  /// Throws OutputError naming the path when it cannot be opened.
  explicit PoseCsvWriter(const std::string& path);
  /// Closes the file; close() reports a failed close, the destructor cannot.
  ~PoseCsvWriter() override;
  PoseCsvWriter(const PoseCsvWriter&) = delete;
  PoseCsvWriter& operator=(const PoseCsvWriter&) = delete;

  void on_start(const System& system, const State& s0) override;
  void on_step(const State& s, const Sample& sample, const MetricsAccumulator& m) override;
  /// Flushes and closes; throws OutputError (full disk) naming the path.
  void close();

 private:
  void write(const std::string& text);
  void write_row(const State& s);
  std::string path_;
  std::FILE* file_ = nullptr;
  const System* system_ = nullptr;
  std::string line_;
};

}  // namespace hamilton
