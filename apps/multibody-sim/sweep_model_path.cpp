#include "sweep_model_path.hpp"

#include <cctype>
#include <optional>
#include <stdexcept>

#include "model/yaml_reader.hpp"

namespace msim {

namespace {

bool is_index(const std::string& s) {
  if (s.empty() || s.size() > 9) return false;
  for (const char c : s)
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  return true;
}

// A list entry's name as the loader gives it: `name`, or for an effect
// without one its `type`.
std::string entry_name(const YAML::Node& entry) {
  if (!entry.IsMap()) return {};
  for (const char* key : {"name", "type"})
    if (const YAML::Node n = entry[key]; n && n.IsScalar()) return n.Scalar();
  return {};
}

std::string kind(const YAML::Node& n) {
  if (n.IsMap()) return "a map";
  if (n.IsSequence()) return "a list";
  if (n.IsScalar()) return "the value '" + n.Scalar() + "'";
  return "empty";
}

}  // namespace

ModelPath::ModelPath(const std::string& text) : text_(text) {
  std::size_t i = 0;
  auto fail = [&](const std::string& why) {
    throw std::invalid_argument("'" + text + "' is not a model path: " + why +
                                " (expected keys separated by '.', a list entry by [name] or "
                                "[index], e.g. bodies[rod1].mass)");
  };
  while (i <= text.size()) {
    Step step;
    while (i < text.size() && text[i] != '.' && text[i] != '[') step.key += text[i++];
    if (step.key.empty()) fail("a key is empty");
    while (i < text.size() && text[i] == '[') {
      const std::size_t close = text.find(']', i);
      if (close == std::string::npos) fail("'[' without ']'");
      step.selectors.push_back(text.substr(i + 1, close - i - 1));
      if (step.selectors.back().empty()) fail("'[]' selects nothing");
      i = close + 1;
    }
    steps_.push_back(std::move(step));
    if (i == text.size()) break;
    if (text[i] != '.') fail("expected '.' after ']'");
    ++i;
    if (i == text.size()) fail("it ends with '.'");
  }
}

void ModelPath::assign(YAML::Node root, const SweepValue& value) const {
  YAML::Node node;
  node.reset(root);
  std::string where;  // the path so far, for messages
  for (std::size_t s = 0; s < steps_.size(); ++s) {
    const Step& step = steps_[s];
    const bool last = s + 1 == steps_.size();
    if (!node.IsMap())
      throw std::invalid_argument("'" + text_ + "': " + (where.empty() ? "the model" : where) +
                                  " is " + kind(node) + ", not a map with key '" + step.key + "'");
    where += (where.empty() ? "" : ".") + step.key;
    const YAML::Node& existing = node;  // const lookup: no key is created
    if (!existing[step.key]) {
      if (!step.selectors.empty())
        throw std::invalid_argument("'" + text_ + "': the model has no '" + where + "'");
      node[step.key] = last ? YAML::Node() : YAML::Node(YAML::NodeType::Map);
    }
    node.reset(node[step.key]);  // rebinds the handle (operator= would overwrite the node)
    for (const std::string& sel : step.selectors) {
      if (!node.IsSequence())
        throw std::invalid_argument("'" + text_ + "': " + where + " is " + kind(node) +
                                    ", not a list to select [" + sel + "] from");
      if (is_index(sel)) {
        const std::size_t k = std::stoul(sel);
        if (k >= node.size())
          throw std::invalid_argument("'" + text_ + "': " + where + " has " +
                                      std::to_string(node.size()) + " entries, no [" + sel + "]");
        node.reset(node[k]);
      } else {
        std::vector<std::string> names;
        std::optional<std::size_t> found;
        for (std::size_t k = 0; k < node.size(); ++k) {
          const std::string n = entry_name(node[k]);
          if (n == sel && !found) found = k;
          if (!n.empty()) names.push_back(n);
        }
        if (!found) {
          std::string why = "'" + text_ + "': no entry named '" + sel + "' in " + where;
          if (const auto close = hamilton::closest_match(sel, names))
            why += "; did you mean '" + *close + "'?";
          why += " (entries: " + (names.empty() ? "none" : hamilton::quoted_list(names)) + ")";
          throw std::invalid_argument(why);
        }
        node.reset(node[*found]);
      }
      where += "[" + sel + "]";
    }
  }
  if (value.kind == SweepValue::Kind::Structured) {
    node = YAML::Load(value.cell);
  } else {
    node = value.cell;
    node.SetTag(value.kind == SweepValue::Kind::Quoted ? "!" : "?");  // as yaml-cpp tags them
  }
}

}  // namespace msim
