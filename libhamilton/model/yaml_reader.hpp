#pragma once
// Typed, located reading of a YAML model document.
//
// A YamlField is one node together with the file it came from and its field
// path ("bodies[0].mass"), so that every check can fail with a
// ModelFileError "FILE:LINE:COLUMN: FIELD: reason". A YamlMap records which
// keys its reader asked for; finish() then turns every other key into an
// error, with a "did you mean" when a known key is close. That is how a typo
// in an optional field ("velocty:") is caught instead of silently ignored.
//
// This header includes yaml-cpp: it is for component builders inside
// hamilton_model (or code that links yaml-cpp itself), not for users of the
// loader, who include yaml_loader.hpp.

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "hamilton/errors.hpp"
#include "hamilton/types.hpp"

namespace hamilton {

// Where a field is, for errors raised after reading (e.g. by the consistency check).
struct FieldLocation {
  std::string file;
  int line = 0;    // 1-based; 0: unknown
  int column = 0;  // 1-based; 0: unknown
  std::string field;
  [[noreturn]] void fail(const std::string& reason) const;
};

class YamlMap;

class YamlField {
 public:
  // The document root; `file` is the name used in messages.
  YamlField(const YAML::Node& node, std::string file);

  const std::string& path() const { return path_; }
  const std::string& file() const { return *file_; }
  const YAML::Node& node() const { return node_; }
  FieldLocation location() const;
  [[noreturn]] void fail(const std::string& reason) const;

  bool is_null() const { return node_.IsNull(); }
  bool is_map() const { return node_.IsMap(); }
  bool is_list() const { return node_.IsSequence(); }
  // An unquoted scalar spelled exactly `word` (the `free` of a position entry).
  bool is_word(std::string_view word) const;
  // "a list", "a map", "nothing", "the string \"1\"", "'abc'": for "got ..." in messages.
  std::string describe() const;

  double number() const;  // finite, at most kLargestMagnitude in size (magnitude_limits.hpp)
  double positive_number() const;  // > 0, at least kSmallestPositive
  int positive_integer() const;
  bool boolean() const;
  std::string string() const;  // a scalar that is not empty
  // One of `choices`; otherwise an error listing them (with a did-you-mean).
  std::string choice(const std::vector<std::string>& choices) const;
  Vector3 vector3() const;  // a list of exactly three finite numbers, m or m/s or m/s^2
  // A list with at least `min_size` entries.
  std::vector<YamlField> list(std::size_t min_size = 0) const;
  YamlMap map() const;

 private:
  friend class YamlMap;
  YamlField(YAML::Node node, std::shared_ptr<const std::string> file, std::string path,
            YAML::Mark mark);
  YamlField child(const YAML::Node& node, std::string path, const YAML::Mark& fallback) const;
  bool is_quoted() const { return node_.IsScalar() && node_.Tag() == "!"; }

  YAML::Node node_;
  std::shared_ptr<const std::string> file_;
  std::string path_;
  YAML::Mark mark_;  // 0-based, as yaml-cpp gives it
};

class YamlMap {
 public:
  // Throws on keys that are not plain strings, and on duplicate keys
  // (yaml-cpp would keep both silently).
  explicit YamlMap(YamlField self);

  const YamlField& field() const { return self_; }
  bool has(std::string_view key) const;
  // Marks `key` as known; a missing key is an error at the map, naming the
  // field and, when an unknown key looks like a typo of it, that key.
  YamlField required(std::string_view key);
  std::optional<YamlField> optional(std::string_view key);
  // Errors for the first key nobody asked about.
  void finish() const;
  // Every entry, in file order, each key counted as known: for maps whose
  // keys are names from elsewhere (joint names in `joint_positions:`).
  std::vector<std::pair<std::string, YamlField>> all();

 private:
  struct Entry {
    std::string key;
    YAML::Node key_node;
    YAML::Node value;
  };
  const Entry* find(std::string_view key) const;
  void remember(std::string_view key);
  YamlField value_of(const Entry& e) const;

  YamlField self_;
  std::vector<Entry> entries_;
  std::vector<std::string> known_;
};

// The most YAML nodes a model document may hold, aliases expanded
// (docs/model-format.md: yaml-cpp's tree takes some 100-200 bytes a node).
inline constexpr std::uint64_t kMaxYamlNodes = 1'000'000;
// Parses a whole document; a syntax error becomes a ModelFileError at the
// parser's line and column; a larger document one at the node past the limit.
YamlField parse_yaml(const std::string& text, const std::string& file);
// The largest model file read (YAML or URDF), bytes (docs/model-format.md).
inline constexpr std::uintmax_t kMaxModelFileBytes = 16u * 1024 * 1024;
// The contents of a model file; "FILE: cannot read model file (reason)" otherwise
// (not a regular file, larger than kMaxModelFileBytes, unreadable).
std::string read_model_file(const std::string& path);
// "it is a directory" (a device, a pipe, ...) when `path` exists and is not a
// regular file; nothing otherwise.
std::optional<std::string> not_a_regular_file(const std::string& path);

// Optimal-string-alignment edit distance (insertions, deletions,
// substitutions, adjacent transpositions).
std::size_t edit_distance(std::string_view a, std::string_view b);
// The candidate closest to `word` when it is close enough to be a typo.
std::optional<std::string> closest_match(std::string_view word,
                                         const std::vector<std::string>& candidates);
// "'a', 'b' and 'c'", for "known types are ..." messages.
std::string quoted_list(const std::vector<std::string>& words);

// Runs a builder; a ModelError from a component's own checks (which knows no
// file) is reported at `where`, the component's node.
template <class F>
auto located(const YamlField& where, F&& build) -> decltype(build()) {
  try {
    return build();
  } catch (const ModelFileError&) {
    throw;
  } catch (const ModelError& e) {
    where.fail(e.what());
  }
}

}  // namespace hamilton
