// Lua patterns matched by backtracking, each step charged to the instruction budget.
//
// The matcher follows the pattern language of Lua 5.4 (manual, section 6.4.1) item by item:
// single-character classes with '*', '+', '-' or '?', captures, position captures, back
// references, %b and %f, the anchors '^' and '$'. Its results and error messages are Lua's own
// (tests/script/test_sandbox.cpp compares them with the real string library).
//
// Discipline: a raised error (a malformed pattern, the budget) longjmps over these frames, so
// they hold plain data only; Lua strings end in '\0', which the matcher reads at their ends as
// Lua's matcher does.
#include "script/pattern_match.hpp"

#include <cctype>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <new>

#include "script/sandbox.hpp"

namespace rainslide::script {
namespace {

constexpr int kMaxCaptures = 32;  // as LUA_MAXCAPTURES
constexpr int kMaxDepth = 200;    // nested items before "pattern too complex", as Lua's MAXCCALLS
constexpr std::ptrdiff_t kUnfinished = -1;
constexpr std::ptrdiff_t kPosition = -2;
// Steps are charged to the budget in blocks (the charge also polls the interruption).
constexpr std::uint64_t kChargeEvery = 1024;
// A memcmp of this many bytes counts as one step.
constexpr std::size_t kBytesPerStep = 16;
constexpr char kEscape = '%';

struct Capture {
  const char* init;
  std::ptrdiff_t len;  // or kUnfinished, kPosition
};

struct Matcher {
  lua_State* L;
  const char* subject;
  const char* subject_end;
  const char* pattern_end;
  int depth_left;
  int level;            // captures opened so far
  std::uint64_t steps;  // done and not yet charged
  Capture capture[kMaxCaptures];
};

void init_matcher(Matcher& m, lua_State* L, const char* s, std::size_t ls, const char* p,
                  std::size_t lp) {
  m.L = L;
  m.subject = s;
  m.subject_end = s + ls;
  m.pattern_end = p + lp;
  m.depth_left = kMaxDepth;
  m.level = 0;
  m.steps = 0;
}

void reset(Matcher& m) {
  m.level = 0;
  m.depth_left = kMaxDepth;
}

void step(Matcher& m, std::uint64_t n = 1) {
  m.steps += n;
  if (m.steps < kChargeEvery) return;
  const std::uint64_t due = m.steps;
  m.steps = 0;
  charge_budget(m.L, due);
}

int uchar(char c) { return static_cast<unsigned char>(c); }

// The end of the single-character class that starts at p (a character, '.', %x or a set).
const char* class_end(Matcher& m, const char* p) {
  switch (*p++) {
    case kEscape:
      if (p == m.pattern_end) luaL_error(m.L, "malformed pattern (ends with '%%')");
      return p + 1;
    case '[':
      if (*p == '^') ++p;
      do {  // the first character of a set is a member even when it is ']'
        if (p == m.pattern_end) luaL_error(m.L, "malformed pattern (missing ']')");
        if (*(p++) == kEscape && p < m.pattern_end) ++p;
      } while (*p != ']');
      return p + 1;
    default:
      return p;
  }
}

// %a, %d ... (upper case: the complement); any other character stands for itself.
bool in_class(int c, int cl) {
  bool member = false;
  switch (std::tolower(cl)) {
    case 'a': member = std::isalpha(c) != 0; break;
    case 'c': member = std::iscntrl(c) != 0; break;
    case 'd': member = std::isdigit(c) != 0; break;
    case 'g': member = std::isgraph(c) != 0; break;
    case 'l': member = std::islower(c) != 0; break;
    case 'p': member = std::ispunct(c) != 0; break;
    case 's': member = std::isspace(c) != 0; break;
    case 'u': member = std::isupper(c) != 0; break;
    case 'w': member = std::isalnum(c) != 0; break;
    case 'x': member = std::isxdigit(c) != 0; break;
    case 'z': member = c == 0; break;  // deprecated since Lua 5.2, still matched by 5.4
    default: return cl == c;
  }
  return std::isupper(cl) ? !member : member;
}

// The set [...] from p (its '[') to last (its ']').
bool in_set(int c, const char* p, const char* last) {
  bool found = true;  // what membership answers: false in a complemented set [^...]
  if (*(p + 1) == '^') {
    found = false;
    ++p;
  }
  while (++p < last) {
    if (*p == kEscape) {
      ++p;
      if (in_class(c, uchar(*p))) return found;
    } else if (*(p + 1) == '-' && p + 2 < last) {
      p += 2;
      if (uchar(*(p - 2)) <= c && c <= uchar(*p)) return found;
    } else if (uchar(*p) == c) {
      return found;
    }
  }
  return !found;
}

bool single_match(const Matcher& m, const char* s, const char* p, const char* ep) {
  if (s >= m.subject_end) return false;
  const int c = uchar(*s);
  switch (*p) {
    case '.': return true;
    case kEscape: return in_class(c, uchar(*(p + 1)));
    case '[': return in_set(c, p, ep - 1);
    default: return uchar(*p) == c;
  }
}

const char* match(Matcher& m, const char* s, const char* p);

// %bxy: from an x to its balancing y.
const char* match_balance(Matcher& m, const char* s, const char* p) {
  if (p >= m.pattern_end - 1) luaL_error(m.L, "malformed pattern (missing arguments to '%%b')");
  if (s >= m.subject_end || *s != *p) return nullptr;
  const char open = *p, close = *(p + 1);
  int depth = 1;
  while (++s < m.subject_end) {
    step(m);
    if (*s == close) {
      if (--depth == 0) return s + 1;
    } else if (*s == open) {
      ++depth;
    }
  }
  return nullptr;
}

// x* and x+: the longest run first, then shorter ones.
const char* match_greedy(Matcher& m, const char* s, const char* p, const char* ep) {
  std::ptrdiff_t count = 0;
  while (single_match(m, s + count, p, ep)) {
    ++count;
    step(m);
  }
  for (; count >= 0; --count)
    if (const char* end = match(m, s + count, ep + 1)) return end;
  return nullptr;
}

// x-: the shortest run first, then longer ones.
const char* match_lazy(Matcher& m, const char* s, const char* p, const char* ep) {
  for (;;) {
    if (const char* end = match(m, s, ep + 1)) return end;
    if (!single_match(m, s, p, ep)) return nullptr;
    ++s;
  }
}

const char* start_capture(Matcher& m, const char* s, const char* p, std::ptrdiff_t what) {
  if (m.level >= kMaxCaptures) luaL_error(m.L, "too many captures");
  m.capture[m.level].init = s;
  m.capture[m.level].len = what;
  ++m.level;
  const char* end = match(m, s, p);
  if (!end) --m.level;  // the capture is undone with the match
  return end;
}

int capture_to_close(Matcher& m) {
  for (int level = m.level - 1; level >= 0; --level)
    if (m.capture[level].len == kUnfinished) return level;
  return luaL_error(m.L, "invalid pattern capture");
}

const char* end_capture(Matcher& m, const char* s, const char* p) {
  const int l = capture_to_close(m);
  m.capture[l].len = s - m.capture[l].init;
  const char* end = match(m, s, p);
  if (!end) m.capture[l].len = kUnfinished;
  return end;
}

// %1 ... %9: the text of an earlier capture again.
const char* match_back_reference(Matcher& m, const char* s, int digit) {
  const int l = digit - '1';
  if (l < 0 || l >= m.level || m.capture[l].len == kUnfinished)
    luaL_error(m.L, "invalid capture index %%%d", l + 1);
  if (m.capture[l].len < 0) return nullptr;  // a position capture matches no text
  const auto len = static_cast<std::size_t>(m.capture[l].len);
  step(m, len / kBytesPerStep);
  if (static_cast<std::size_t>(m.subject_end - s) >= len &&
      std::memcmp(m.capture[l].init, s, len) == 0)
    return s + len;
  return nullptr;
}

// The end of the match of the pattern from p against the subject from s, or nullptr.
const char* match(Matcher& m, const char* s, const char* p) {
  if (m.depth_left-- == 0) luaL_error(m.L, "pattern too complex");
  for (;;) {  // one item a pass; items that need no backtracking continue the loop
    step(m);
    if (p == m.pattern_end) break;
    if (*p == '(') {
      s = *(p + 1) == ')' ? start_capture(m, s, p + 2, kPosition)
                          : start_capture(m, s, p + 1, kUnfinished);
      break;
    }
    if (*p == ')') {
      s = end_capture(m, s, p + 1);
      break;
    }
    if (*p == '$' && p + 1 == m.pattern_end) {
      if (s != m.subject_end) s = nullptr;
      break;
    }
    if (*p == kEscape && *(p + 1) == 'b') {
      s = match_balance(m, s, p + 2);
      if (!s) break;
      p += 4;
      continue;
    }
    if (*p == kEscape && *(p + 1) == 'f') {
      p += 2;
      if (*p != '[') luaL_error(m.L, "missing '[' after '%%f' in pattern");
      const char* ep = class_end(m, p);
      const int previous = s == m.subject ? '\0' : uchar(*(s - 1));
      if (!in_set(previous, p, ep - 1) && in_set(uchar(*s), p, ep - 1)) {
        p = ep;
        continue;
      }
      s = nullptr;
      break;
    }
    if (*p == kEscape && std::isdigit(uchar(*(p + 1)))) {
      s = match_back_reference(m, s, uchar(*(p + 1)));
      if (!s) break;
      p += 2;
      continue;
    }
    // A single-character class, perhaps with a quantifier.
    const char* ep = class_end(m, p);
    if (!single_match(m, s, p, ep)) {
      if (*ep == '*' || *ep == '?' || *ep == '-') {  // zero repetitions are a match
        p = ep + 1;
        continue;
      }
      s = nullptr;
      break;
    }
    if (*ep == '?') {
      if (const char* end = match(m, s + 1, ep + 1)) {
        s = end;
        break;
      }
      p = ep + 1;
      continue;
    }
    if (*ep == '+') {
      s = match_greedy(m, s + 1, p, ep);
      break;
    }
    if (*ep == '*') {
      s = match_greedy(m, s, p, ep);
      break;
    }
    if (*ep == '-') {
      s = match_lazy(m, s, p, ep);
      break;
    }
    ++s;
    p = ep;
  }
  ++m.depth_left;
  return s;
}

// Capture i (the whole match s..e when the pattern has none).
void push_capture(Matcher& m, int i, const char* s, const char* e) {
  if (i >= m.level) {
    if (i != 0) luaL_error(m.L, "invalid capture index %%%d", i + 1);
    lua_pushlstring(m.L, s, static_cast<std::size_t>(e - s));
    return;
  }
  const std::ptrdiff_t len = m.capture[i].len;
  if (len == kUnfinished) luaL_error(m.L, "unfinished capture");
  if (len == kPosition)
    lua_pushinteger(m.L, static_cast<lua_Integer>(m.capture[i].init - m.subject) + 1);
  else
    lua_pushlstring(m.L, m.capture[i].init, static_cast<std::size_t>(len));
}

// Every capture; s == nullptr (find): none when the pattern has none.
int push_captures(Matcher& m, const char* s, const char* e) {
  const int n = (m.level == 0 && s) ? 1 : m.level;
  luaL_checkstack(m.L, n, "too many captures");
  for (int i = 0; i < n; ++i) push_capture(m, i, s, e);
  return n;
}

// A 1-based, possibly negative start position as an index from 1 into a string of length len.
lua_Integer start_position(lua_Integer pos, std::size_t len) {
  if (pos > 0) return pos;
  if (pos == 0 || pos < -static_cast<lua_Integer>(len)) return 1;
  return static_cast<lua_Integer>(len) + pos + 1;
}

bool has_specials(const char* p, std::size_t len) {
  for (std::size_t i = 0; i < len; ++i)
    if (p[i] != '\0' && std::strchr("^$*+?.([%-", p[i])) return true;
  return false;
}

// A plain substring search, charged by the bytes it compares.
const char* find_plain(Matcher& m, const char* s, std::size_t ls, const char* p, std::size_t lp) {
  if (lp == 0) return s;
  if (lp > ls) return nullptr;
  const char* last = s + (ls - lp);  // the last place a match can start
  const std::uint64_t cost = 1 + lp / kBytesPerStep;
  while (s <= last) {
    const void* hit = std::memchr(s, *p, static_cast<std::size_t>(last - s) + 1);
    if (!hit) return nullptr;
    s = static_cast<const char*>(hit);
    step(m, cost);
    if (std::memcmp(s + 1, p + 1, lp - 1) == 0) return s;
    ++s;
  }
  return nullptr;
}

int find_or_match(lua_State* L, bool find) {
  std::size_t ls = 0, lp = 0;
  const char* s = luaL_checklstring(L, 1, &ls);
  const char* p = luaL_checklstring(L, 2, &lp);
  const lua_Integer init = start_position(luaL_optinteger(L, 3, 1), ls) - 1;
  if (init > static_cast<lua_Integer>(ls)) {
    luaL_pushfail(L);
    return 1;
  }
  Matcher m;
  if (find && (lua_toboolean(L, 4) || !has_specials(p, lp))) {
    init_matcher(m, L, s, ls, p, lp);
    if (const char* hit = find_plain(m, s + init, ls - static_cast<std::size_t>(init), p, lp)) {
      lua_pushinteger(L, static_cast<lua_Integer>(hit - s) + 1);
      lua_pushinteger(L, static_cast<lua_Integer>(hit - s + static_cast<std::ptrdiff_t>(lp)));
      return 2;
    }
  } else {
    const bool anchored = *p == '^';
    if (anchored) {
      ++p;
      --lp;
    }
    init_matcher(m, L, s, ls, p, lp);
    const char* from = s + init;
    do {
      reset(m);
      if (const char* end = match(m, from, p)) {
        if (!find) return push_captures(m, from, end);
        lua_pushinteger(L, static_cast<lua_Integer>(from - s) + 1);
        lua_pushinteger(L, static_cast<lua_Integer>(end - s));
        return push_captures(m, nullptr, nullptr) + 2;
      }
    } while (from++ < m.subject_end && !anchored);
  }
  luaL_pushfail(L);
  return 1;
}

int l_find(lua_State* L) { return find_or_match(L, true); }
int l_match(lua_State* L) { return find_or_match(L, false); }

struct Gmatch {
  const char* next;        // where the next search starts
  const char* last_match;  // the end of the last match (an empty match there is skipped)
  const char* pattern;
  Matcher m;
};

int gmatch_next(lua_State* L) {
  auto* g = static_cast<Gmatch*>(lua_touserdata(L, lua_upvalueindex(3)));
  g->m.L = L;
  for (const char* from = g->next; from <= g->m.subject_end; ++from) {
    reset(g->m);
    const char* end = match(g->m, from, g->pattern);
    if (end && end != g->last_match) {
      g->next = g->last_match = end;
      return push_captures(g->m, from, end);
    }
  }
  return 0;
}

int l_gmatch(lua_State* L) {
  std::size_t ls = 0, lp = 0;
  const char* s = luaL_checklstring(L, 1, &ls);
  const char* p = luaL_checklstring(L, 2, &lp);
  lua_Integer init = start_position(luaL_optinteger(L, 3, 1), ls) - 1;
  if (init > static_cast<lua_Integer>(ls)) init = static_cast<lua_Integer>(ls) + 1;  // no match
  lua_settop(L, 2);  // the subject and the pattern stay alive as the iterator's upvalues
  auto* g = new (lua_newuserdatauv(L, sizeof(Gmatch), 0)) Gmatch{};
  init_matcher(g->m, L, s, ls, p, lp);
  g->next = s + init;
  g->last_match = nullptr;
  g->pattern = p;
  lua_pushcclosure(L, gmatch_next, 3);
  return 1;
}

// gsub's replacement string: %0 the match, %1 ... %9 captures, %% a '%'.
void add_replacement(Matcher& m, luaL_Buffer* b, const char* s, const char* e) {
  std::size_t length = 0;
  const char* text = lua_tolstring(m.L, 3, &length);
  const char* p = nullptr;
  while ((p = static_cast<const char*>(std::memchr(text, kEscape, length))) != nullptr) {
    luaL_addlstring(b, text, static_cast<std::size_t>(p - text));
    ++p;
    if (*p == kEscape) {
      luaL_addchar(b, *p);
    } else if (*p == '0') {
      luaL_addlstring(b, s, static_cast<std::size_t>(e - s));
    } else if (std::isdigit(uchar(*p))) {
      push_capture(m, *p - '1', s, e);
      luaL_addvalue(b);
    } else {
      luaL_error(m.L, "invalid use of '%c' in replacement string", kEscape);
    }
    length -= static_cast<std::size_t>(p + 1 - text);
    text = p + 1;
  }
  luaL_addlstring(b, text, length);
}

// Adds the replacement of the match s..e; false when it keeps the match (nil or false).
bool add_value(Matcher& m, luaL_Buffer* b, const char* s, const char* e, int kind) {
  lua_State* L = m.L;
  if (kind == LUA_TFUNCTION) {
    lua_pushvalue(L, 3);
    const int n = push_captures(m, s, e);
    lua_call(L, n, 1);
  } else if (kind == LUA_TTABLE) {
    push_capture(m, 0, s, e);
    lua_gettable(L, 3);
  } else {
    add_replacement(m, b, s, e);
    return true;
  }
  if (!lua_toboolean(L, -1)) {
    lua_pop(L, 1);
    luaL_addlstring(b, s, static_cast<std::size_t>(e - s));
    return false;
  }
  if (!lua_isstring(L, -1))
    luaL_error(L, "invalid replacement value (a %s)", luaL_typename(L, -1));
  luaL_addvalue(b);
  return true;
}

int l_gsub(lua_State* L) {
  std::size_t ls = 0, lp = 0;
  const char* src = luaL_checklstring(L, 1, &ls);
  const char* p = luaL_checklstring(L, 2, &lp);
  const char* last_match = nullptr;
  const int kind = lua_type(L, 3);
  const lua_Integer max_n = luaL_optinteger(L, 4, static_cast<lua_Integer>(ls) + 1);
  const bool anchored = *p == '^';
  luaL_argexpected(L, kind == LUA_TNUMBER || kind == LUA_TSTRING || kind == LUA_TFUNCTION ||
                          kind == LUA_TTABLE,
                   3, "string/function/table");
  luaL_Buffer b;
  luaL_buffinit(L, &b);
  if (anchored) {
    ++p;
    --lp;
  }
  Matcher m;
  init_matcher(m, L, src, ls, p, lp);
  lua_Integer n = 0;
  bool changed = false;
  while (n < max_n) {
    reset(m);
    const char* end = match(m, src, p);
    if (end && end != last_match) {
      ++n;
      changed = add_value(m, &b, src, end, kind) || changed;
      src = last_match = end;
    } else if (src < m.subject_end) {
      luaL_addchar(&b, *src++);
    } else {
      break;
    }
    if (anchored) break;
  }
  if (!changed) {
    lua_pushvalue(L, 1);
  } else {
    luaL_addlstring(&b, src, static_cast<std::size_t>(m.subject_end - src));
    luaL_pushresult(&b);
  }
  lua_pushinteger(L, n);
  return 2;
}

}  // namespace

void replace_pattern_functions(lua_State* L, int idx) {
  idx = lua_absindex(L, idx);
  const luaL_Reg functions[] = {
      {"find", l_find}, {"match", l_match}, {"gmatch", l_gmatch}, {"gsub", l_gsub}};
  for (const auto& f : functions) {
    lua_pushcfunction(L, f.func);
    lua_setfield(L, idx, f.name);
  }
}

}  // namespace rainslide::script
