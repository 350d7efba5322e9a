#include "yaml_reader.hpp"

#include <yaml-cpp/eventhandler.h>

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <system_error>

#include "hamilton/errors.hpp"
#include "magnitude_limits.hpp"

namespace hamilton {

namespace {

std::string join_path(const std::string& parent, std::string_view key) {
  std::string out = parent;
  if (!out.empty()) out.append(".");
  out.append(key);
  return out;
}

std::string index_path(const std::string& parent, std::size_t i) {
  std::string out = parent;
  out.append("[").append(std::to_string(i)).append("]");
  return out;
}

std::string single_quoted(std::string_view word) {
  std::string out = "'";
  out.append(word).append("'");
  return out;
}

}  // namespace

void FieldLocation::fail(const std::string& reason) const {
  throw ModelFileError(file, line, column, field, reason);
}

// ---------------------------------------------------------------- YamlField

YamlField::YamlField(const YAML::Node& node, std::string file)
    : YamlField(node, std::make_shared<const std::string>(std::move(file)), "",
                node.Mark().is_null() ? YAML::Mark() : node.Mark()) {}

YamlField::YamlField(YAML::Node node, std::shared_ptr<const std::string> file, std::string path,
                     YAML::Mark mark)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)), mark_(mark) {}

YamlField YamlField::child(const YAML::Node& node, std::string path,
                           const YAML::Mark& fallback) const {
  // yaml-cpp places an empty value at the start of the next token, often the
  // next line: the key (or the parent) is where the user should look.
  const bool use_fallback = node.Mark().is_null() || node.IsNull();
  return YamlField(node, file_, std::move(path), use_fallback ? fallback : node.Mark());
}

FieldLocation YamlField::location() const {
  return {*file_, mark_.line + 1, mark_.column + 1, path_};
}

void YamlField::fail(const std::string& reason) const { location().fail(reason); }

bool YamlField::is_word(std::string_view word) const {
  return node_.IsScalar() && !is_quoted() && node_.Scalar() == word;
}

std::string YamlField::describe() const {
  if (!node_.IsDefined() || node_.IsNull()) return "nothing";
  if (node_.IsMap()) return "a map";
  if (node_.IsSequence()) {
    std::ostringstream s;
    s << "a list of " << node_.size();
    return s.str();
  }
  if (is_quoted()) {
    std::string out = "the string \"";
    out.append(node_.Scalar()).append("\"");
    return out;
  }
  return single_quoted(node_.Scalar());
}

double YamlField::number() const {
  double value = 0.0;
  if (!node_.IsScalar() || is_quoted() || !YAML::convert<double>::decode(node_, value))
    fail("expected a number, got " + describe());
  if (!std::isfinite(value)) fail("must be a finite number, got " + describe());
  if (const auto problem = magnitude_problem(value, false)) fail(*problem);
  return value;
}

double YamlField::positive_number() const {
  const double value = number();
  if (!(value > 0.0)) fail("must be positive, got " + describe());
  if (const auto problem = magnitude_problem(value, true)) fail(*problem);
  return value;
}

int YamlField::positive_integer() const {
  long long value = 0;
  if (!node_.IsScalar() || is_quoted() || !YAML::convert<long long>::decode(node_, value)) {
    double d = 0.0;
    if (node_.IsScalar() && !is_quoted() && YAML::convert<double>::decode(node_, d))
      fail("must be a whole number, got " + describe());
    fail("expected a whole number, got " + describe());
  }
  if (value <= 0) fail("must be positive, got " + describe());
  if (value > INT_MAX) fail("is too large, got " + describe());
  return static_cast<int>(value);
}

bool YamlField::boolean() const {
  bool value = false;
  if (!node_.IsScalar() || is_quoted() || !YAML::convert<bool>::decode(node_, value))
    fail("expected true or false, got " + describe());
  return value;
}

std::string YamlField::string() const {
  if (!node_.IsScalar()) fail("expected a string, got " + describe());
  if (node_.Scalar().empty()) fail("must not be empty");
  return node_.Scalar();
}

std::string YamlField::choice(const std::vector<std::string>& choices) const {
  const std::string value = string();
  if (std::find(choices.begin(), choices.end(), value) != choices.end()) return value;
  std::string reason = single_quoted(value);
  reason.append(" is not one of ").append(quoted_list(choices));
  if (const auto hint = closest_match(value, choices))
    reason.append("; did you mean ").append(single_quoted(*hint)).append("?");
  fail(reason);
}

Vector3 YamlField::vector3() const {
  if (!node_.IsSequence() || node_.size() != 3)
    fail("expected a list of 3 numbers [x, y, z], got " + describe());
  const std::vector<YamlField> entries = list();
  return {entries[0].number(), entries[1].number(), entries[2].number()};
}

std::vector<YamlField> YamlField::list(std::size_t min_size) const {
  std::vector<YamlField> out;
  // An empty value is an empty list, so that "joints:" with every entry
  // commented out still reads.
  if (node_.IsNull() && min_size == 0) return out;
  if (!node_.IsSequence()) fail("expected a list, got " + describe());
  if (node_.size() < min_size) {
    std::ostringstream s;
    if (min_size == 1)
      s << "must not be empty";
    else
      s << "must have at least " << min_size << " entries, got " << node_.size();
    fail(s.str());
  }
  std::size_t i = 0;
  for (const auto& element : node_) {
    out.push_back(child(element, index_path(path_, i), mark_));
    ++i;
  }
  return out;
}

YamlMap YamlField::map() const {
  if (!node_.IsMap()) fail("expected a map (key: value entries), got " + describe());
  return YamlMap(*this);
}

// ------------------------------------------------------------------ YamlMap

YamlMap::YamlMap(YamlField self) : self_(std::move(self)) {
  // Copies: yaml-cpp's map iterator yields a temporary pair of node handles.
  for (const auto& pair : self_.node_) {
    const YAML::Node key = pair.first;
    const YAML::Mark mark = key.Mark().is_null() ? self_.mark_ : key.Mark();
    if (!key.IsScalar()) {
      FieldLocation{self_.file(), mark.line + 1, mark.column + 1, self_.path()}.fail(
          "keys must be plain names");
    }
    const std::string name = key.Scalar();
    // yaml-cpp reads a merge key as a plain key named "<<": it would be an
    // "unknown key", and the fields it was to bring in "missing".
    if (name == "<<" && key.Tag() != "!")
      FieldLocation{self_.file(), mark.line + 1, mark.column + 1, self_.path()}.fail(
          "YAML merge keys ('<<: *anchor') are not supported; write the fields out (an alias "
          "'*anchor' may stand for a whole value)");
    if (const Entry* first = find(name)) {
      std::ostringstream s;
      s << "duplicate key (first given at line " << first->key_node.Mark().line + 1 << ")";
      FieldLocation{self_.file(), mark.line + 1, mark.column + 1, join_path(self_.path(), name)}
          .fail(s.str());
    }
    entries_.push_back({name, key, pair.second});
  }
}

const YamlMap::Entry* YamlMap::find(std::string_view key) const {
  for (const Entry& e : entries_)
    if (e.key == key) return &e;
  return nullptr;
}

YamlField YamlMap::value_of(const Entry& e) const {
  const YAML::Mark key_mark = e.key_node.Mark().is_null() ? self_.mark_ : e.key_node.Mark();
  return self_.child(e.value, join_path(self_.path(), e.key), key_mark);
}

bool YamlMap::has(std::string_view key) const { return find(key) != nullptr; }

void YamlMap::remember(std::string_view key) {
  if (std::find(known_.begin(), known_.end(), key) == known_.end()) known_.emplace_back(key);
}

YamlField YamlMap::required(std::string_view key) {
  remember(key);
  if (const Entry* e = find(key)) return value_of(*e);
  // A key nobody has asked for yet that is close to this one is most likely
  // its misspelling: point there instead of at the map.
  std::vector<std::string> unclaimed;
  for (const Entry& e : entries_)
    if (std::find(known_.begin(), known_.end(), e.key) == known_.end()) unclaimed.push_back(e.key);
  FieldLocation where = self_.location();
  where.field = join_path(self_.path(), key);
  std::string reason = "required field is missing";
  if (const auto typo = closest_match(key, unclaimed)) {
    const YAML::Mark mark = find(*typo)->key_node.Mark();
    if (!mark.is_null()) {
      where.line = mark.line + 1;
      where.column = mark.column + 1;
    }
    reason.append(" (is ").append(single_quoted(*typo)).append(" a misspelling of it?)");
  }
  where.fail(reason);
}

std::optional<YamlField> YamlMap::optional(std::string_view key) {
  remember(key);
  if (const Entry* e = find(key)) return value_of(*e);
  return std::nullopt;
}

std::vector<std::pair<std::string, YamlField>> YamlMap::all() {
  std::vector<std::pair<std::string, YamlField>> out;
  for (const Entry& e : entries_) {
    remember(e.key);
    out.emplace_back(e.key, value_of(e));
  }
  return out;
}

void YamlMap::finish() const {
  for (const Entry& e : entries_) {
    if (std::find(known_.begin(), known_.end(), e.key) != known_.end()) continue;
    const YAML::Mark mark = e.key_node.Mark().is_null() ? self_.mark_ : e.key_node.Mark();
    std::string reason = "unknown key";
    if (const auto hint = closest_match(e.key, known_))
      reason.append("; did you mean ").append(single_quoted(*hint)).append("?");
    else if (!known_.empty())
      reason.append("; expected one of ").append(quoted_list(known_));
    FieldLocation{self_.file(), mark.line + 1, mark.column + 1, join_path(self_.path(), e.key)}
        .fail(reason);
  }
}

// ------------------------------------------------------------ free functions

namespace {

// Where each document of a stream starts and whether it holds a node, and
// how many nodes the first one holds with every alias expanded (what the
// loader will walk). yaml-cpp 0.7's LoadAll never ends on a stray ','
// outside any collection (it yields empty documents without consuming it,
// forever, found by fuzz/fuzz_yaml_loader), so the documents are counted
// through the event parser first, stopping at the second one; and a
// document too large to hold is refused here, by this streaming pass, before
// yaml-cpp builds its tree (hundreds of bytes per node).
class DocumentCounter final : public YAML::EventHandler {
 public:
  DocumentCounter(const std::string& text, std::string file)
      : text_(text), file_(std::move(file)) {}
  struct Document {
    YAML::Mark start;       // of the document, or of its first node once there is one
    bool has_node = false;  // other than the null of an empty document
  };
  std::vector<Document> documents;

  void OnDocumentStart(const YAML::Mark& mark) override { documents.push_back({mark, false}); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override { leaf(mark, anchor, 1); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    node(mark);
    const auto it = anchored_.find(anchor);
    add(mark, it == anchored_.end() ? 1 : it->second);
  }
  void OnScalar(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                const std::string&) override {
    node(mark);
    if (tag == "!") check_closed(mark);
    leaf(mark, anchor, 1);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    node(mark);
    open_.push_back({anchor, expanded_});
  }
  void OnSequenceEnd() override { close(); }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value) override {
    node(mark);
    open_.push_back({anchor, expanded_});
  }
  void OnMapEnd() override { close(); }

 private:
  void node(const YAML::Mark& mark) {
    if (documents.empty() || documents.back().has_node) return;
    documents.back() = {mark, true};
  }
  void leaf(const YAML::Mark& mark, YAML::anchor_t anchor, std::uint64_t size) {
    if (anchor) anchored_[anchor] = size;
    add(mark, size);
  }
  void close() {
    if (open_.empty()) return;
    const Open o = open_.back();
    open_.pop_back();
    add(YAML::Mark::null_mark(), 1);  // the collection itself
    if (o.anchor) anchored_[o.anchor] = expanded_ - o.before;
  }
  void add(const YAML::Mark& mark, std::uint64_t size) {
    expanded_ += size;
    if (expanded_ <= kMaxYamlNodes) return;
    std::ostringstream s;
    s << "the document holds more than " << kMaxYamlNodes
      << " YAML nodes (values, keys, lists and maps; an alias counts as what it stands for), "
         "the most a model file may have";
    throw ModelFileError(file_, mark.is_null() ? 0 : mark.line + 1,
                         mark.is_null() ? 0 : mark.column + 1, "", s.str());
  }
  // yaml-cpp ends a quoted scalar that is never closed at the end of the
  // file without a word, and the loader would then miss every field after
  // the quote: that is a syntax error at the quote.
  void check_closed(const YAML::Mark& mark) const {
    if (mark.pos < 0 || static_cast<std::size_t>(mark.pos) >= text_.size()) return;
    const char quote = text_[static_cast<std::size_t>(mark.pos)];
    if (quote != '"' && quote != '\'') return;
    for (std::size_t i = static_cast<std::size_t>(mark.pos) + 1; i < text_.size(); ++i) {
      if (quote == '"' && text_[i] == '\\') {
        ++i;  // an escape: the next character is not the end
      } else if (text_[i] == quote) {
        if (quote == '\'' && i + 1 < text_.size() && text_[i + 1] == '\'') {
          ++i;  // '' is a quote inside a single-quoted string
          continue;
        }
        return;
      }
    }
    throw ModelFileError(file_, mark.line + 1, mark.column + 1, "",
                         std::string("YAML syntax error: the string quoted with ") + quote +
                             " here is never closed (it runs to the end of the file)");
  }
  struct Open {
    YAML::anchor_t anchor;
    std::uint64_t before;  // nodes before this collection started
  };
  const std::string& text_;
  std::string file_;
  std::vector<Open> open_;
  std::map<YAML::anchor_t, std::uint64_t> anchored_;
  std::uint64_t expanded_ = 0;
};

[[noreturn]] void fail_at(const std::string& file, const YAML::Mark& mark,
                          const std::string& reason) {
  throw ModelFileError(file, mark.is_null() ? 0 : mark.line + 1,
                       mark.is_null() ? 0 : mark.column + 1, "", reason);
}

}  // namespace

YamlField parse_yaml(const std::string& text, const std::string& file) {
  try {
    {
      std::istringstream in(text);
      YAML::Parser parser(in);
      DocumentCounter counter(text, file);
      while (counter.documents.size() < 2 && parser.HandleNextDocument(counter)) {
      }
      if (counter.documents.size() > 1) {
        // A second document would otherwise be ignored without a word.
        const auto& second = counter.documents[1];
        if (!second.has_node)
          fail_at(file, second.start,
                  "a model file holds one YAML document, and a second, empty one starts here "
                  "(a '---' separator, or a stray ',' outside any map or list)");
        fail_at(file, second.start,
                "a model file holds one YAML document; remove the '---' separators");
      }
    }
    return YamlField(YAML::Load(text), file);
  } catch (const YAML::Exception& e) {
    fail_at(file, e.mark, "YAML syntax error: " + e.msg);
  }
}

std::optional<std::string> not_a_regular_file(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st) || fs::is_regular_file(st)) return std::nullopt;
  if (fs::is_directory(st)) return "it is a directory";
  if (fs::is_character_file(st) || fs::is_block_file(st)) return "it is a device";
  if (fs::is_fifo(st)) return "it is a pipe";
  return "it is not a regular file";
}

std::string read_model_file(const std::string& path) {
  // A device or a pipe may never end (/dev/zero): only regular files are read.
  if (const auto why = not_a_regular_file(path))
    throw ModelFileError(path, 0, 0, "", "cannot read model file (" + *why + ")");
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (!ec && size > kMaxModelFileBytes) {
    std::ostringstream s;
    s << "cannot read model file: it has " << size << " bytes, more than the "
      << kMaxModelFileBytes / (1024 * 1024) << " MiB a model file may have";
    throw ModelFileError(path, 0, 0, "", s.str());
  }
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const int err = errno;
    const std::string why = err ? std::generic_category().message(err) : "cannot open";
    throw ModelFileError(path, 0, 0, "", "cannot read model file (" + why + ")");
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw ModelFileError(path, 0, 0, "", "cannot read model file (read error)");
  return text.str();
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= n; ++i) {
    for (std::size_t j = 1; j <= m; ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[n][m];
}

std::optional<std::string> closest_match(std::string_view word,
                                         const std::vector<std::string>& candidates) {
  std::optional<std::string> best;
  std::size_t best_score = 0;
  for (const std::string& c : candidates) {
    const std::size_t dist = edit_distance(word, c);
    std::size_t score = 0;
    // At most two edits, and not so many that a short word could be anything;
    // or an abbreviation ("max_iter" for "max_iterations"), ranked after typos.
    if (dist > 0 && dist <= 2 && 2 * dist <= word.size())
      score = dist;
    else if (word.size() >= 3 && c.size() > word.size() && c.compare(0, word.size(), word) == 0)
      score = 3;
    else
      continue;
    if (!best || score < best_score) {
      best = c;
      best_score = score;
    }
  }
  return best;
}

std::string quoted_list(const std::vector<std::string>& words) {
  std::string out;
  for (std::size_t i = 0; i < words.size(); ++i) {
    if (i > 0) out.append(", ");
    out.append(single_quoted(words[i]));
  }
  return out;
}

}  // namespace hamilton
