#pragma once
// An Observer that writes a run as ONE self-contained HTML page that plays
// it in 3-D (docs/cli.md, "The 3-D player"): three.js, the style and the
// script are inlined at build time, so the page opens from disk with no
// network. The bodies' geometry comes from the model (model/geometry.hpp)
// or default_visuals.hpp; joint surfaces are meshed over the region the
// run used them in.
//
// Frames are decimated to about 30 per simulated second (at most 3000 in
// all); the plots carry, per frame, the largest |dE| and max |g| of the
// steps since the previous frame, so no peak between frames is lost.
// Every name goes into the page as JSON data, with <, > and & escaped, and
// is shown as text only: a model cannot put markup or script into it.
//
// The page is written to FILE.part and renamed to FILE by finish(): a
// failed write leaves no torn page under the name asked for.

#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "hamilton/simulator.hpp"
#include "model/model.hpp"

namespace hamilton::viewer {

class HtmlPlayer final : public Observer {
 public:
  /// Opens FILE.part. Throws OutputError naming FILE when it cannot be
  /// opened, or when this build has no player page (built without npm).
  HtmlPlayer(const std::string& path, const Model& model, double dt, double duration);
  ~HtmlPlayer() override;  ///< removes FILE.part unless finish() renamed it
  HtmlPlayer(const HtmlPlayer&) = delete;
  HtmlPlayer& operator=(const HtmlPlayer&) = delete;

  void on_start(const System& system, const State& s0) override;
  void on_step(const State& s, const Sample& sample, const MetricsAccumulator& m) override;

  /// Writes the page: the frames so far, `scheme` (its description) and,
  /// for a run that stopped early, `failure`. Throws OutputError.
  void finish(const std::string& scheme, const std::optional<std::string>& failure);

  /// Steps per frame.
  long stride() const { return stride_; }

 private:
  void add_frame(const State& s);
  std::string page_data(const std::string& scheme, const std::optional<std::string>& failure) const;

  std::string path_, part_;
  std::FILE* file_ = nullptr;
  const Model& model_;
  double dt_, duration_;
  long stride_ = 1;
  long steps_ = 0, since_frame_ = 0;
  double scale_ = 1.0;
  double energy_peak_ = 0.0, constraint_peak_ = 0.0;  // since the last frame
  std::vector<double> times_, poses_, energy_, constraint_;
  struct SurfaceUse;  // a point-on-surface joint and the box its body's origin went through
  std::vector<SurfaceUse> surfaces_;
  State last_;
};

}  // namespace hamilton::viewer
