// Lua binding for session{}: a recorded run (app/session.hpp writes it as DIR/session.lua) read
// into a script::Session for the app to replay. Nothing runs here: the file only describes.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>

#include "engine/param_table.hpp"
#include "script/bindings.hpp"

namespace rainslide::script {
namespace {

constexpr int kMaxDepth = 4;  // session{ journal = { { values = { ... } } } }

// A Lua value copied out of the stack, tables included (string keys in fields, 1..n in items).
struct Node {
  int type = LUA_TNIL;
  double number = 0;
  bool integral = false;  // a Lua integer (exact beyond 2^53)
  lua_Integer integer = 0;
  bool boolean = false;
  std::string text;
  std::vector<std::string> names;  // the fields: names[k] = values[k] (a vector of pairs
  std::vector<Node> values;        // would need Node complete here)
  std::vector<Node> items;
};

// Reads the value at absolute index idx. Uses only non-raising Lua calls (context.hpp).
Node read_node(lua_State* L, int idx, const std::string& where, int depth) {
  Node node;
  node.type = lua_type(L, idx);
  if (node.type == LUA_TNUMBER) {
    node.integral = lua_isinteger(L, idx) != 0;
    node.integer = node.integral ? lua_tointeger(L, idx) : 0;
    node.number = lua_tonumber(L, idx);
  } else if (node.type == LUA_TBOOLEAN) {
    node.boolean = lua_toboolean(L, idx) != 0;
  } else if (node.type == LUA_TSTRING) {
    std::size_t n = 0;
    const char* s = lua_tolstring(L, idx, &n);
    node.text.assign(s, n);
  } else if (node.type == LUA_TTABLE) {
    if (depth >= kMaxDepth) throw std::invalid_argument(where + ": tables nested too deep");
    std::vector<std::pair<lua_Integer, Node>> numbered;
    lua_pushnil(L);
    while (lua_next(L, idx)) {
      const int key_type = lua_type(L, -2);
      if (key_type == LUA_TSTRING) {
        std::string key = lua_tostring(L, -2);
        node.values.push_back(read_node(L, lua_gettop(L), where + "." + key, depth + 1));
        node.names.push_back(std::move(key));
      } else if (key_type == LUA_TNUMBER && lua_isinteger(L, -2)) {
        const lua_Integer k = lua_tointeger(L, -2);
        numbered.emplace_back(k, read_node(L, lua_gettop(L), where + "[" + std::to_string(k) + "]",
                                           depth + 1));
      } else {
        lua_pop(L, 2);
        throw std::invalid_argument(where + ": keys must be names or 1, 2, ...");
      }
      lua_pop(L, 1);
    }
    std::sort(numbered.begin(), numbered.end(),
              [](const auto& a, const auto& b) { return a.first < b.first; });
    for (std::size_t k = 0; k < numbered.size(); ++k) {
      if (numbered[k].first != static_cast<lua_Integer>(k + 1))
        throw std::invalid_argument(where + ": a list must be numbered 1, 2, ... without holes");
      node.items.push_back(std::move(numbered[k].second));
    }
  } else {
    throw std::invalid_argument(where + ": a " + lua_typename(L, node.type) +
                                " cannot be part of a session");
  }
  return node;
}

// Reads the fields of a table node by name, and says which ones were not expected.
class Fields {
 public:
  Fields(const Node& node, std::string where) : node_(node), where_(std::move(where)) {
    if (node.type != LUA_TTABLE || !node.items.empty())
      throw std::invalid_argument(where_ + ": expected a table of name = value");
  }
  const Node* find(std::string_view key) {
    used_.emplace_back(key);
    for (std::size_t k = 0; k < node_.names.size(); ++k)
      if (node_.names[k] == key) return &node_.values[k];
    return nullptr;
  }
  std::string text(std::string_view key, const std::string& fallback = "") {
    const Node* v = find(key);
    if (!v) return fallback;
    if (v->type != LUA_TSTRING) throw error(key, "must be a string");
    return v->text;
  }
  double number(std::string_view key, double fallback) {
    const Node* v = find(key);
    if (!v) return fallback;
    if (v->type != LUA_TNUMBER) throw error(key, "must be a number");
    return v->number;
  }
  std::int64_t whole(std::string_view key, std::int64_t low) {
    const Node* v = find(key);
    if (!v) throw error(key, "is missing");
    // A float with a whole value (1e3) counts too, up to 2^53 where floats stay exact.
    const bool whole_float = v->type == LUA_TNUMBER && !v->integral && std::floor(v->number) == v->number &&
                             std::fabs(v->number) <= 9007199254740992.0;
    if (v->type != LUA_TNUMBER || !(v->integral || whole_float) ||
        (v->integral ? v->integer : static_cast<lua_Integer>(v->number)) < low)
      throw error(key, "must be a whole number >= " + std::to_string(low));
    return v->integral ? v->integer : static_cast<std::int64_t>(v->number);
  }
  // Every field was read by the caller: any other key is a mistake.
  void done() const {
    for (const std::string& k : node_.names)
      if (std::find(used_.begin(), used_.end(), k) == used_.end())
        throw std::invalid_argument(where_ + ": unknown key '" + k + "'");
  }
  [[nodiscard]] std::invalid_argument error(std::string_view key, const std::string& rule) const {
    return std::invalid_argument(where_ + "." + std::string(key) + " " + rule);
  }

 private:
  const Node& node_;
  std::string where_;
  std::vector<std::string> used_;
};

engine::ParamValue param_value(const Node& v, const std::string& where) {
  if (v.type == LUA_TNUMBER) return v.number;
  if (v.type == LUA_TBOOLEAN) return v.boolean;
  if (v.type == LUA_TSTRING) return v.text;
  throw std::invalid_argument(where + ".value must be a number, a boolean or a name");
}

SessionEntry read_entry(const Node& node, const std::string& where) {
  Fields f(node, where);
  SessionEntry e;
  e.step = f.whole("step", 0);
  const Node* lua = f.find("lua");
  const Node* rain = f.find("rain");
  const Node* set = f.find("set");
  const Node* paint = f.find("paint");
  const Node* side = f.find("branch_side");
  const Node* intervene = f.find("intervene");
  const Node* undo = f.find("undo");
  const Node* asset = f.find("asset");
  if ((lua != nullptr) + (rain != nullptr) + (set != nullptr) + (paint != nullptr) +
          (side != nullptr) + (intervene != nullptr) + (undo != nullptr) + (asset != nullptr) !=
      1)
    throw std::invalid_argument(where +
                                ": give exactly one of lua, rain, set, paint, branch_side, "
                                "intervene, undo, asset");
  const auto region = [&f] {
    return engine::Region{f.number("x", 0), f.number("y", 0), f.number("w", 0), f.number("h", 0)};
  };
  if (lua) {
    e.kind = SessionEntry::Kind::kLua;
    e.lua = f.text("lua");
  } else if (side) {
    e.kind = SessionEntry::Kind::kBranchSide;
    e.branch_side = static_cast<int>(std::min<std::int64_t>(f.whole("branch_side", 1), 1 << 30));
  } else if (intervene) {
    e.kind = SessionEntry::Kind::kCommand;
    const std::string kind = f.text("intervene");
    engine::Intervene iv;
    if (!engine::intervention_kind(kind, iv.kind))
      throw f.error("intervene", "must be one of cut, load, drain, roots, wall");
    iv.region = region();
    iv.amount = f.number("amount", 0);
    e.command = iv;
  } else if (undo) {
    e.kind = SessionEntry::Kind::kCommand;
    if (undo->type != LUA_TBOOLEAN || !undo->boolean) throw f.error("undo", "must be true");
    e.command = engine::UndoIntervention{};
  } else if (asset) {
    e.kind = SessionEntry::Kind::kCommand;
    e.command = engine::PlaceAsset{f.text("asset"), region()};
  } else if (rain) {
    e.kind = SessionEntry::Kind::kCommand;
    e.command = engine::SetRainIntensity{f.number("rain", 0)};
  } else if (set) {
    e.kind = SessionEntry::Kind::kCommand;
    const Node* value = f.find("value");
    if (!value) throw f.error("value", "is missing");
    e.command = engine::SetParam{f.text("set"), param_value(*value, where)};
  } else {
    e.kind = SessionEntry::Kind::kCommand;
    const std::string field = f.text("paint");
    if (field != "cohesion" && field != "friction_factor")
      throw f.error("paint", "must be \"cohesion\" or \"friction_factor\"");
    const std::int64_t rows = f.whole("rows", 0), cols = f.whole("cols", 0);
    constexpr std::int64_t kMaxSide = 1 << 24;  // so rows * cols cannot overflow
    if (rows > kMaxSide || cols > kMaxSide) throw f.error("rows", "and cols must be at most 16777216");
    const Node* values = f.find("values");
    if (!values || values->type != LUA_TTABLE ||
        static_cast<std::int64_t>(values->items.size()) != rows * cols)
      throw f.error("values", "must list rows x cols numbers, column by column");
    engine::PaintSurface p{field == "cohesion" ? engine::SurfaceField::kCohesion
                                               : engine::SurfaceField::kFrictionFactor,
                           {}};
    p.values.resize(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(cols));
    for (std::size_t k = 0; k < values->items.size(); ++k) {
      if (values->items[k].type != LUA_TNUMBER) throw f.error("values", "must be numbers");
      p.values.data()[k] = values->items[k].number;
    }
    e.command = std::move(p);
  }
  f.done();
  return e;
}

std::uint64_t read_seed(const Node& v) {
  if (v.type == LUA_TNUMBER && v.integral && v.integer >= 0)
    return static_cast<std::uint64_t>(v.integer);
  std::uint64_t seed = 0;
  if (v.type == LUA_TSTRING) {
    const auto r = std::from_chars(v.text.data(), v.text.data() + v.text.size(), seed);
    if (r.ec == std::errc() && r.ptr == v.text.data() + v.text.size() && !v.text.empty()) return seed;
  }
  throw std::invalid_argument(
      "session{}: seed must be a whole number >= 0 (a string beyond 2^63: \"18446744073709551615\")");
}

Session read_session(const Node& table) {
  Fields f(table, "session{}");
  const std::int64_t format = f.find("format") ? f.whole("format", 1) : kSessionFormat;
  if (format != kSessionFormat)
    throw std::invalid_argument("session{}: format " + std::to_string(format) + ": this rainslide reads format " +
                                std::to_string(kSessionFormat) + " (written by rainslide " +
                                f.text("version", "?") + ")");
  (void)f.text("version");  // who wrote it; informative
  Session s;
  s.scenario = f.text("scenario");
  if (s.scenario.empty()) throw f.error("scenario", "is missing (a preset name or a file's path)");
  if (const Node* source = f.find("source")) {
    if (source->type != LUA_TSTRING) throw f.error("source", "must be a string");
    s.source = source->text;
  }
  if (const Node* seed = f.find("seed")) s.seed = read_seed(*seed);
  s.reading = f.text("reading");
  if (const Node* set = f.find("set")) {
    if (set->type != LUA_TTABLE || !set->names.empty())
      throw f.error("set", "must be a list of {key, value} pairs");
    for (std::size_t k = 0; k < set->items.size(); ++k) {
      const Node& pair = set->items[k];
      if (pair.type != LUA_TTABLE || pair.items.size() != 2 || !pair.names.empty() ||
          pair.items[0].type != LUA_TSTRING || pair.items[1].type != LUA_TSTRING)
        throw std::invalid_argument("session{}.set[" + std::to_string(k + 1) +
                                    "] must be {\"key\", \"value\"} (as --set key=value)");
      s.overrides.emplace_back(pair.items[0].text, pair.items[1].text);
    }
  }
  s.horizon = f.number("horizon", -1);
  s.dynamics_limit = f.number("dynamics_limit", -1);
  s.frame_interval = f.number("frames", -1);
  s.event_frame_interval = f.number("frames_during_events", -1);
  if (f.find("quiet_stride"))
    s.quiet_stride = static_cast<int>(std::min<std::int64_t>(f.whole("quiet_stride", 1), 1 << 30));
  s.initial_frames = f.text("from");
  const std::string errors = f.text("script_errors", "end");
  if (errors != "end" && errors != "pause")
    throw f.error("script_errors", "must be \"end\" (a headless run's policy) or \"pause\" (the live view's)");
  s.script_errors_pause = errors == "pause";
  if (const Node* journal = f.find("journal")) {
    if (journal->type != LUA_TTABLE || !journal->names.empty())
      throw f.error("journal", "must be a list of entries");
    for (std::size_t k = 0; k < journal->items.size(); ++k) {
      s.journal.push_back(read_entry(journal->items[k], "session{}.journal[" + std::to_string(k + 1) + "]"));
      if (k > 0 && s.journal[k].step < s.journal[k - 1].step)
        throw std::invalid_argument("session{}.journal[" + std::to_string(k + 1) +
                                    "]: steps must not decrease");
    }
  }
  f.done();
  return s;
}

// session{ scenario = ..., source = ..., journal = { ... } }: see docs/lua-api.md "session{}".
int l_session(lua_State* L) {
  luaL_checktype(L, 1, LUA_TTABLE);
  luaL_checkstack(L, 4 * kMaxDepth + 8, "session{}");
  Context& c = context(L);
  if (c.phase != Phase::kSetup) {
    c.fail("session{} belongs at the top of a session file, not in a callback or a ':' line");
    return raise(L, c);
  }
  if (c.session || c.scenario_called || c.set_called || c.callback_count() > 0 || !c.paints.empty()) {
    c.fail("session{} stands alone in its file: once, with no scenario{}, set{} or callbacks "
           "(the recorded scenario is inside it)");
    return raise(L, c);
  }
  if (!guarded(c, [&] { c.session = read_session(read_node(L, 1, "session{}", 0)); }))
    return raise(L, c);
  return 0;
}

}  // namespace

void open_session_api(lua_State* L, int base) {
  lua_pushcfunction(L, l_session);
  lua_setfield(L, base, "session");
}

}  // namespace rainslide::script
