// The strict JSON scenario reader.
//
// nlohmann::json does the lexing, as SAX events (json::sax_parse): no
// document tree is built, so memory is the scenario's own vectors however
// large the file (a tree took about 100 bytes per cell, and on a bad_alloc
// its destructor, which allocates, ended the process). Everything about the
// schema is checked, key by key, so that a typo in a hand-written
// scenario is an error naming the key rather than an obstacle silently
// missing from the world. Values are summarised as they stream by (a
// triple's first three elements, an object's known keys), which is all the
// checks look at (scenario_json_fields.cpp), so a hostile value costs no
// memory either.
#include <cstdint>
#include <iterator>
#include <new>
#include <string>
#include <unordered_set>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "mpso_host/scenario.hpp"
#include "scenario_json_fields.hpp"

namespace mpso_host {
namespace {

using nlohmann::json;
using namespace scenario_json;  // NOLINT(google-build-using-namespace): this reader's own vocabulary

// A duplicate key anywhere is an error (a tree would keep the last silently),
// so every open object keeps its keys; and its latest key, so that an error
// the lexer raises inside a value (a number too large for a double) can name
// where. Levels are reused, so a box's two keys cost no allocation.
class KeyCheck {
 public:
  void open() {
    if (depth_ == levels_.size()) levels_.emplace_back();
    Level& l = levels_[depth_++];
    l.few.clear();
    l.many.clear();
    l.latest.clear();
  }
  void close() {
    if (depth_ > 0U) --depth_;
  }
  void key(const std::string& k) {
    if (depth_ == 0U) return;
    Level& l = levels_[depth_ - 1U];
    l.latest = k;
    if (!error_.empty()) return;  // only the first is reported: no need to keep more keys
    bool seen = false;
    if (l.many.empty() && l.few.size() < kFew) {
      for (const std::string& f : l.few) seen = seen || f == k;
      if (!seen) l.few.push_back(k);
    } else {
      if (l.many.empty()) l.many.insert(l.few.begin(), l.few.end());
      seen = !l.many.insert(k).second;
    }
    if (seen) error_ = "duplicate key " + quoted(k);
  }
  const std::string& error() const { return error_; }
  // "frame.cell_size": the latest key of each open object, outermost first.
  std::string path() const {
    std::string p;
    for (std::size_t i = 0; i < depth_ && !levels_[i].latest.empty(); ++i) {
      p += (p.empty() ? "" : ".") + levels_[i].latest;
    }
    return p;
  }

 private:
  static constexpr std::size_t kFew = 16;
  struct Level {
    std::vector<std::string> few;
    std::unordered_set<std::string> many;
    std::string latest;
  };
  std::vector<Level> levels_;
  std::size_t depth_ = 0;
  std::string error_;
};

// "[json.exception.parse_error.101] parse error at line 3, column 5: ..." -> without the bracket tag.
std::string without_tag(const std::string& what) {
  const std::size_t close = what.find("] ");
  return close == std::string::npos ? what : what.substr(close + 2);
}

// The SAX handler. Each value's place in the schema is its role; the stack
// holds one entry per open array or object. Boxes and cells go straight
// into `s`; the checks that need the grid (which may come last) run at the
// end, over what was stored. When a section has a problem, storing it stops
// there: its first problem is the one reported.
class Reader {
 public:
  using number_integer_t = json::number_integer_t;
  using number_unsigned_t = json::number_unsigned_t;
  using number_float_t = json::number_float_t;
  using string_t = json::string_t;
  using binary_t = json::binary_t;

  explicit Reader(Scenario& s) : s_(s) {}

  bool null() { return scalar(Scalar{Kind::kNull}); }
  bool boolean(bool /*val*/) { return scalar(Scalar{Kind::kBoolean}); }
  bool number_integer(number_integer_t v) {
    Scalar x{Kind::kInteger};
    x.i = v;
    return scalar(x);
  }
  bool number_unsigned(number_unsigned_t v) {
    Scalar x{Kind::kUnsigned};
    x.u = v;
    return scalar(x);
  }
  bool number_float(number_float_t v, const string_t& /*text*/) {
    Scalar x{Kind::kFloat};
    x.d = v;
    return scalar(x);
  }
  bool string(string_t& v) {
    if (!stack_.empty() && stack_.back().object && stack_.back().child == Role::kName) name_ = std::move(v);
    return scalar(Scalar{Kind::kString});
  }
  bool binary(binary_t& /*val*/) { return scalar(Scalar{Kind::kNone}); }  // not in JSON text
  bool start_object(std::size_t /*elements*/) {
    keys_.open();
    return open(Kind::kObject);
  }
  bool key(string_t& k) {
    keys_.key(k);
    Open& o = stack_.back();
    o.child = Role::kSkip;
    switch (o.role) {
      case Role::kTop: {
        for (int i = 0; i < kTopKeyCount; ++i) {
          if (k == kTopKeys[i]) {
            top_.present |= 1U << static_cast<unsigned>(i);
            o.child = kTopRoles[i];
            return true;
          }
        }
        top_.add_unknown(k);
        return true;
      }
      case Role::kBox: return known_key(k, kBoxKeys, box_.keys, {Role::kBoxMin, Role::kBoxMax}, o);
      case Role::kFrame: return known_key(k, kFrameKeys, frame_.keys, {Role::kCellSize, Role::kOrigin}, o);
      default: return true;
    }
  }
  bool end_object() {
    keys_.close();
    return close();
  }
  bool start_array(std::size_t /*elements*/) { return open(Kind::kArray); }
  bool end_array() { return close(); }
  bool parse_error(std::size_t /*position*/, const std::string& /*last_token*/, const json::exception& ex) {
    const int family = ex.id / 100;
    if (family == 1) {
      syntax_ = "malformed JSON: " + without_tag(ex.what());
    } else if (family == 4) {  // "number overflow parsing '1e400'"
      const std::string at = quoted(keys_.path());  // escaped, so the message stays one line
      syntax_ = (at == "\"\"" ? std::string("scenario") : at.substr(1, at.size() - 2)) + ": " + without_tag(ex.what());
    } else {
      syntax_ = std::string("scenario could not be read: ") + ex.what();
    }
    return false;
  }

  const std::string& syntax_error() const { return syntax_; }

  // After the whole text parsed: the first problem, in the order the checks
  // of a document tree met them; "" with `s` complete.
  std::string finish() {
    if (!keys_.error().empty()) return "malformed scenario: " + keys_.error();
    if (top_kind_ != Kind::kObject) return "scenario: expected a JSON object at the top level";
    std::string e = check_keys(top_, "", kTopKeys, {kGoal, kGrid, kName, kObstacles, kStart});
    if (!e.empty()) return e;
    if (name_kind_ != Kind::kString) return "name: expected a string";
    s_.name = std::move(name_);
    if (grid_.kind != Kind::kArray || grid_.size != 3) return "grid: expected an array of 3 positive integers";
    for (std::size_t i = 0; i < 3; ++i) {
      e = read_int(grid_.e[i], "grid[" + std::to_string(i) + "]", 1, kMaxScenarioExtent, s_.extent[i]);
      if (!e.empty()) return e + " (grid extents are 1.." + std::to_string(kMaxScenarioExtent) + ")";
    }
    if (!(e = read_cell(start_, "start", s_.extent, s_.start)).empty()) return e;
    if (!(e = read_cell(goal_, "goal", s_.extent, s_.goal)).empty()) return e;
    if (obstacles_kind_ != Kind::kArray) return "obstacles: expected an array of boxes";
    for (std::size_t i = 0; i < s_.boxes.size(); ++i) {
      if (!(e = box_range(s_.boxes[i], i, s_.extent)).empty()) return e;
    }
    if (!obstacles_error_.empty()) return obstacles_error_;
    if ((top_.present & (1U << kCells)) != 0U) {
      if (cells_kind_ != Kind::kArray) return "cells: expected an array of [x, y, z] cells";
      for (std::size_t i = 0; i < s_.cells.size(); ++i) {
        if (!(e = cell_outside(s_.cells[i], "cells[" + std::to_string(i) + "]", s_.extent)).empty()) return e;
      }
      if (!cells_error_.empty()) return cells_error_;
    }
    s_.frame = Frame{};
    if ((top_.present & (1U << kFrame)) != 0U && !(e = read_frame(frame_, s_.frame)).empty()) return e;
    return {};
  }

 private:
  enum class Role : unsigned char {
    kSkip,  // a value whose contents no check looks at
    kTop,
    kName,
    kGrid,
    kStart,
    kGoal,
    kObstacles,
    kBox,
    kBoxMin,
    kBoxMax,
    kCells,
    kCell,
    kFrame,
    kCellSize,
    kOrigin,
    kElement,  // of a triple
  };
  static constexpr Role kTopRoles[kTopKeyCount] = {Role::kName,      Role::kGrid,  Role::kStart, Role::kGoal,
                                                   Role::kObstacles, Role::kCells, Role::kFrame};

  struct Open {
    Role role;
    bool object;
    Role child;              // an object's: set by each key; an array's: its elements'
    Triple* triple;          // an array read as a triple
    std::size_t count;       // elements so far (arrays)
    std::size_t index;       // this value's index in its array
  };

  bool known_key(const std::string& k, const char* const* names, Keys& keys, std::initializer_list<Role> roles,
                 Open& o) {
    int i = 0;
    for (const Role r : roles) {
      // NOLINTNEXTLINE(clang-analyzer-core.CallAndMessage): names has an entry per role (every caller's lists match)
      if (k == names[i]) {
        keys.present |= 1U << static_cast<unsigned>(i);
        o.child = r;
        return true;
      }
      ++i;
    }
    keys.add_unknown(k);
    return true;
  }

  // The role of the value that starts now, its index in its array, and the
  // triple it is an element of.
  Role next(std::size_t& index, Triple*& triple) {
    index = 0;
    triple = nullptr;
    if (stack_.empty()) return Role::kTop;
    Open& o = stack_.back();
    if (o.object) return o.child;
    index = o.count++;
    triple = o.triple;
    return o.child;
  }

  Triple* triple_for(Role r) {
    switch (r) {
      case Role::kGrid: return &grid_;
      case Role::kStart: return &start_;
      case Role::kGoal: return &goal_;
      case Role::kBoxMin: return &box_.min;
      case Role::kBoxMax: return &box_.max;
      case Role::kCell: return &cell_;
      case Role::kOrigin: return &frame_.origin;
      default: return nullptr;
    }
  }

  // A value of kind `v.kind` begins in role `r`: note its kind (and a
  // scalar's value) where the checks will look.
  void begin(Role r, const Scalar& v, std::size_t index, Triple* parent) {
    if (Triple* t = triple_for(r)) {
      *t = Triple{};
      t->kind = v.kind;
    }
    switch (r) {
      case Role::kTop: top_kind_ = v.kind; break;
      case Role::kName: name_kind_ = v.kind; break;
      case Role::kObstacles: obstacles_kind_ = v.kind; break;
      case Role::kBox: box_ = Box{}; box_.kind = v.kind; break;
      case Role::kCells: cells_kind_ = v.kind; break;
      case Role::kFrame: frame_ = FrameValue{}; frame_.kind = v.kind; break;
      case Role::kCellSize: frame_.cell_size = v; break;
      case Role::kElement:
        if (index < 3U && parent != nullptr) parent->e[index] = v;
        break;
      default: break;
    }
  }

  void end_box(std::size_t index) {
    if (!obstacles_error_.empty()) return;
    mpso::CellBox b{};
    obstacles_error_ = box_shape(box_, index, b);
    if (obstacles_error_.empty()) s_.boxes.push_back(b);
  }

  void end_cell(std::size_t index) {
    if (!cells_error_.empty()) return;
    int c[3] = {0, 0, 0};
    if (!quick_triple(cell_, c)) cells_error_ = read_triple(cell_, "cells[" + std::to_string(index) + "]", c);
    if (cells_error_.empty()) s_.cells.push_back(mpso::Cell{c[0], c[1], c[2]});
  }

  bool scalar(const Scalar& v) {
    std::size_t index = 0;
    Triple* parent = nullptr;
    const Role r = next(index, parent);
    begin(r, v, index, parent);
    if (r == Role::kBox) end_box(index);
    if (r == Role::kCell) end_cell(index);
    return true;
  }

  bool open(Kind kind) {
    std::size_t index = 0;
    Triple* parent = nullptr;
    const Role r = next(index, parent);
    begin(r, Scalar{kind}, index, parent);
    Open o{Role::kSkip, kind == Kind::kObject, Role::kSkip, nullptr, 0, index};
    if (kind == Kind::kObject) {
      if (r == Role::kTop || r == Role::kBox || r == Role::kFrame) o.role = r;
      if (r == Role::kCell) end_cell(index);  // not an array: its contents do not matter
    } else {
      o.triple = triple_for(r);
      if (o.triple != nullptr) {
        o.role = r;
        o.child = Role::kElement;
      } else if (r == Role::kObstacles) {
        o.role = r;
        o.child = Role::kBox;
      } else if (r == Role::kCells) {
        o.role = r;
        o.child = Role::kCell;
      } else if (r == Role::kBox) {
        end_box(index);  // not an object
      }
    }
    stack_.push_back(o);
    return true;
  }

  bool close() {
    const Open o = stack_.back();
    stack_.pop_back();
    if (o.triple != nullptr) o.triple->size = o.count;
    if (o.role == Role::kBox) end_box(o.index);
    if (o.role == Role::kCell) end_cell(o.index);
    return true;
  }

  Scenario& s_;
  std::vector<Open> stack_;
  KeyCheck keys_;
  std::string syntax_;
  Kind top_kind_ = Kind::kNone, name_kind_ = Kind::kNone, obstacles_kind_ = Kind::kNone, cells_kind_ = Kind::kNone;
  Keys top_;
  std::string name_;
  Triple grid_, start_, goal_, cell_;
  Box box_;
  FrameValue frame_;
  std::string obstacles_error_, cells_error_;
};

// The file's bytes as the input iterator sax_parse() reads, a buffer at a time.
class FileBytes {
 public:
  explicit FileBytes(InputFile& in) : in_(in), buf_(std::size_t{1} << 16U) {}
  bool at_end() {
    if (pos_ == len_) {
      pos_ = 0;
      len_ = in_.read(buf_.data(), buf_.size());
    }
    return pos_ == len_;
  }
  char get() const { return buf_[pos_]; }
  void advance() { ++pos_; }

 private:
  InputFile& in_;
  std::vector<char> buf_;
  std::size_t pos_ = 0, len_ = 0;
};

class FileIterator {
 public:
  using iterator_category = std::input_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = char;

  FileIterator() = default;  // the end
  explicit FileIterator(FileBytes* bytes) : bytes_(bytes) {}
  char operator*() const { return bytes_->get(); }
  FileIterator& operator++() {
    bytes_->advance();
    return *this;
  }
  // Only ever compared with the end, as iterator_input_adapter does.
  bool operator==(const FileIterator& other) const { return ended() == other.ended(); }
  bool operator!=(const FileIterator& other) const { return !(*this == other); }

 private:
  bool ended() const { return bytes_ == nullptr || bytes_->at_end(); }
  FileBytes* bytes_ = nullptr;
};

// Parses with `parse(reader)` into a scratch Scenario, so that `out` is
// untouched on failure; every exception (std::bad_alloc above all) becomes
// the error line. `read_error` names a failed read, which ends the input early.
template <class Parse>
std::string run_reader(Scenario& out, Parse&& parse, const std::string* read_error) {
  try {
    Scenario s;
    Reader reader(s);
    const bool parsed = parse(reader);
    if (read_error != nullptr && !read_error->empty()) return *read_error;
    if (!parsed) return reader.syntax_error().empty() ? "malformed JSON" : reader.syntax_error();
    std::string e = reader.finish();
    if (e.empty()) out = std::move(s);
    return e;
  } catch (const std::bad_alloc&) {
    return "scenario could not be read: out of memory";
  } catch (const std::exception& ex) {
    return std::string("scenario could not be read: ") + ex.what();
  }
}

}  // namespace

std::string parse_scenario_json(const std::string& text, Scenario& out) {
  return run_reader(out, [&text](Reader& r) { return json::sax_parse(text, &r); }, nullptr);
}

std::string load_scenario_json(const std::string& path, Scenario& out) {
  InputFile in;
  std::string e = in.open(path, InputKind::kScenarioJson);
  if (!e.empty()) return e;
  std::string pe;
  try {
    FileBytes bytes(in);
    pe = run_reader(
        out, [&bytes](Reader& r) { return json::sax_parse(FileIterator(&bytes), FileIterator(), &r); }, &in.error());
  } catch (const std::bad_alloc&) {
    pe = "scenario could not be read: out of memory";
  }
  if (pe.empty() || pe == in.error()) return pe;
  return path + ": " + pe;
}

}  // namespace mpso_host
