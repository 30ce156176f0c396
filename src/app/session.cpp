// session.lua: writing a run's recipe and journal as a session{} call, and reading one back.
#include "app/session.hpp"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "script/scenario.hpp"

namespace rainslide::app {
namespace {

// Shortest text that reads back as the same double; always a float literal for Lua ("2.0",
// "-0.0"), since an integer literal would read -0 as 0.
std::string lua_number(double v) {
  if (std::isnan(v)) return "(0/0)";
  if (std::isinf(v)) return v > 0 ? "(1/0)" : "(-1/0)";
  char text[64];
  const auto result = std::to_chars(text, text + sizeof text, v);
  std::string out(text, result.ptr);
  if (out.find_first_of(".e") == std::string::npos) out += ".0";
  return out;
}

// "..." with every byte that could change in transit escaped (\ddd is three digits, so a
// digit after it is never read as part of it).
std::string lua_quoted(std::string_view s) {
  std::string out = "\"";
  for (const char ch : s) {
    const auto u = static_cast<unsigned char>(ch);
    if (ch == '"' || ch == '\\') {
      out += '\\';
      out += ch;
    } else if (u < 0x20 || u == 0x7f) {
      char esc[8];
      std::snprintf(esc, sizeof esc, "\\%03u", static_cast<unsigned>(u));
      out += esc;
    } else {
      out += ch;
    }
  }
  return out + "\"";
}

// [==[ ... ]==] with a level whose closing bracket cannot occur in s; the newline after the
// opening bracket is one Lua drops, so s comes back byte for byte. Lua turns "\r\n" and "\r"
// inside a long string into "\n": text with a '\r' is quoted instead.
std::string lua_long(std::string_view s) {
  if (s.find('\r') != std::string_view::npos) return lua_quoted(s);
  std::string equals;
  while (s.find("]" + equals) != std::string_view::npos) equals += '=';
  return "[" + equals + "[\n" + std::string(s) + "]" + equals + "]";
}

std::string lua_param(const engine::ParamValue& value) {
  if (const auto* r = std::get_if<engine::Real>(&value)) return lua_number(*r);
  if (const auto* b = std::get_if<bool>(&value)) return *b ? "true" : "false";
  return lua_quoted(std::get<std::string>(value));
}

std::string entry_lua(const JournalEntry& e) {
  std::string out = "{step = " + std::to_string(e.step) + ", ";
  if (const auto* line = std::get_if<LuaLine>(&e.what)) return out + "lua = " + lua_long(line->code) + "}";
  if (const auto* side = std::get_if<BranchSide>(&e.what))
    return out + "branch_side = " + std::to_string(side->ordinal) + "}";
  const auto& command = std::get<engine::Command>(e.what);
  if (const auto* rain = std::get_if<engine::SetRainIntensity>(&command))
    return out + "rain = " + lua_number(rain->intensity) + "}";
  if (const auto* set = std::get_if<engine::SetParam>(&command))
    return out + "set = " + lua_quoted(set->name) + ", value = " + lua_param(set->value) + "}";
  const auto region = [](const engine::Region& r) {
    return ", x = " + lua_number(r.x) + ", y = " + lua_number(r.y) + ", w = " + lua_number(r.w) +
           ", h = " + lua_number(r.h);
  };
  if (const auto* iv = std::get_if<engine::Intervene>(&command))
    return out + "intervene = \"" + engine::intervention_name(iv->kind) + "\"" +
           region(iv->region) + ", amount = " + lua_number(iv->amount) + "}";
  if (std::holds_alternative<engine::UndoIntervention>(command)) return out + "undo = true}";
  if (const auto* asset = std::get_if<engine::PlaceAsset>(&command))
    return out + "asset = " + lua_quoted(asset->name) + region(asset->region) + "}";
  const auto& paint = std::get<engine::PaintSurface>(command);
  out += "paint = ";
  out += paint.field == engine::SurfaceField::kCohesion ? "\"cohesion\"" : "\"friction_factor\"";
  out += ", rows = " + std::to_string(paint.values.rows()) +
         ", cols = " + std::to_string(paint.values.cols()) + ",\n     values = {";
  for (Eigen::Index k = 0; k < paint.values.size(); ++k)  // column by column, as Eigen stores it
    out += (k == 0 ? "" : k % 8 == 0 ? ",\n       " : ", ") + lua_number(paint.values.data()[k]);
  return out + "}}";
}

JournalEntry journal_entry(const script::SessionEntry& s) {
  switch (s.kind) {
    case script::SessionEntry::Kind::kLua: return {s.step, LuaLine{s.lua}};
    case script::SessionEntry::Kind::kBranchSide: return {s.step, BranchSide{s.branch_side}};
    case script::SessionEntry::Kind::kCommand: break;
  }
  return {s.step, s.command};
}

bool is_lua_path(const std::string& scenario) {
  return scenario.size() > 4 && scenario.compare(scenario.size() - 4, 4, ".lua") == 0;
}

}  // namespace

std::string session_lua(const Runner& runner) {
  const RunOptions& o = runner.options();
  std::ostringstream out;
  out << "-- A recorded rainslide run: `rainslide run THIS_FILE --out DIR` replays it to the same\n"
         "-- outputs (docs/lua-api.md, \"session{}\"). Written by rainslide; edits are yours.\n"
         "session {\n"
      << "  format = " << script::kSessionFormat << ",\n"
      << "  version = " << lua_quoted(o.version) << ",\n"
      << "  scenario = " << lua_quoted(o.scenario) << ",\n";
  if (runner.scenario_text()) out << "  source = " << lua_long(*runner.scenario_text()) << ",\n";
  if (o.seed) {
    if (*o.seed <= static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()))
      out << "  seed = " << *o.seed << ",\n";
    else
      out << "  seed = \"" << *o.seed << "\",\n";
  }
  if (!o.reading.empty()) out << "  reading = " << lua_quoted(o.reading) << ",\n";
  if (!o.overrides.empty()) {
    out << "  set = {";
    for (const auto& [key, value] : o.overrides)
      out << "{" << lua_quoted(key) << ", " << lua_quoted(value) << "}, ";
    out << "},\n";
  }
  if (o.until > 0) out << "  horizon = " << lua_number(o.until) << ",\n";
  if (o.dynamics_limit > 0) out << "  dynamics_limit = " << lua_number(o.dynamics_limit) << ",\n";
  if (o.frame_interval > 0) out << "  frames = " << lua_number(o.frame_interval) << ",\n";
  if (o.event_frame_interval > 0)
    out << "  frames_during_events = " << lua_number(o.event_frame_interval) << ",\n";
  out << "  quiet_stride = " << o.quiet_stride << ",\n";
  if (!o.initial_frames.empty()) out << "  from = " << lua_quoted(o.initial_frames.string()) << ",\n";
  // The live view's policy decides the data once a callback fails: it goes on without it.
  if (o.script_errors_pause) out << "  script_errors = \"pause\",\n";
  out << "  journal = {\n";
  for (const JournalEntry& e : runner.journal()) out << "    " << entry_lua(e) << ",\n";
  out << "  },\n}\n";
  return out.str();
}

RunOptions session_options(RunOptions options, const script::Session& s) {
  RunOptions o = options;
  o.scenario = s.scenario;
  o.scenario_source.reset();
  if (s.source) o.scenario_source = as_loaded(*s.source);
  if (!options.seed) o.seed = s.seed;
  if (options.reading.empty()) o.reading = s.reading;
  o.overrides = s.overrides;
  o.overrides.insert(o.overrides.end(), options.overrides.begin(), options.overrides.end());
  if (!(options.until > 0)) o.until = s.horizon;
  if (!(options.dynamics_limit > 0)) o.dynamics_limit = s.dynamics_limit;
  if (!(options.frame_interval > 0)) o.frame_interval = s.frame_interval;
  if (!(options.event_frame_interval > 0)) o.event_frame_interval = s.event_frame_interval;
  o.quiet_stride = s.quiet_stride;
  if (options.initial_frames.empty()) o.initial_frames = s.initial_frames;
  o.script_errors_pause = options.script_errors_pause || s.script_errors_pause;
  o.journal.clear();
  for (const script::SessionEntry& e : s.journal) o.journal.push_back(journal_entry(e));
  return o;
}

RunOptions open_session(RunOptions options) {
  if (options.scenario_source || !is_lua_path(options.scenario)) return options;
  std::ifstream in(options.scenario, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  // Only a file that may call session{} is read twice (the scenario proper loads it again).
  if (!in || text.str().find("session") == std::string::npos) return options;
  script::ScenarioOptions script_options;
  script_options.lua_dir = options.lua_dir;
  const auto scenario = script::Scenario::load(options.scenario, script_options);
  if (!scenario->session()) return options;
  return session_options(std::move(options), *scenario->session());
}

RunOptions open_session_text(RunOptions options, const std::string& text,
                             const std::string& chunk_name) {
  script::ScenarioOptions script_options;
  script_options.lua_dir = options.lua_dir;
  const auto scenario = script::Scenario::load_string(text, chunk_name, script_options);
  if (!scenario->session())
    throw std::invalid_argument(chunk_name + ": holds no session{} (not a recorded run)");
  return session_options(std::move(options), *scenario->session());
}

std::string as_loaded(std::string text) {
  if (text.rfind("\xEF\xBB\xBF", 0) == 0) text.erase(0, 3);
  if (!text.empty() && text[0] == '#') text.insert(0, "--");
  return text;
}

void write_file_atomically(const std::filesystem::path& file, const std::string& text) {
  std::filesystem::path tmp = file;
  tmp += ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    out.flush();
    if (!out) throw std::runtime_error(tmp.string() + ": cannot write (" + std::strerror(errno) + ")");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, file, ec);
  if (ec) throw std::runtime_error(file.string() + ": cannot write (" + ec.message() + ")");
}

}  // namespace rainslide::app
