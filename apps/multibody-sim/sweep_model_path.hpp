#pragma once
// A sweep parameter's address in a YAML model: keys separated by '.', a
// list entry selected by its name or its index in brackets:
//   bodies[rod1].mass   joints[crank].frame_A.position[0]
//   initial.joint_positions.hinge1   simulation.dt   effects[spring].stiffness
// The path works on the document, not on the loader's fields, so every key
// the loader reads can be swept (a new `simulation:` option included); a key
// missing at the end of the path is added, and the loader then judges it.

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

namespace msim {

// A value for a model field, as text (no YAML node is shared between runs
// or threads): a scalar, plain (a number, a word) or quoted (a string), or a
// list or map in flow style. `cell` is also its text in the results table.
struct SweepValue {
  enum class Kind { Plain, Quoted, Structured };
  std::string cell;
  Kind kind = Kind::Plain;
};

class ModelPath {
 public:
  // Throws std::invalid_argument with the reason for a malformed path.
  explicit ModelPath(const std::string& text);
  const std::string& text() const { return text_; }

  // Sets the addressed value in the model document `root` to `value` (a
  // scalar keeps the addressed node's place, so the loader's messages point
  // into the model file). Missing map keys are created; a list entry that is
  // not there is a std::invalid_argument naming the entries there are.
  void assign(YAML::Node root, const SweepValue& value) const;

 private:
  struct Step {
    std::string key;                     // a map key
    std::vector<std::string> selectors;  // then list entries: an index or a name
  };
  std::string text_;
  std::vector<Step> steps_;
};

}  // namespace msim
