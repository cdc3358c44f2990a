// The play language's parser: one function per grammar rule of play-language-facts.md §1.2
// (plays/README.md is the reference), over the per-line tokens of lexer.h.

#include "playmaker/play/parser.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include <fmt/format.h>

#include "lexer.h"
#include "playmaker/play/tactic_registry.h"

namespace playmaker::play {

using detail::Lexer;
using detail::Token;
using TK = Token::Kind;

std::string Diagnostic::to_string() const {
  if (line <= 0) return fmt::format("{}: error: {}", file, message);
  return fmt::format("{}:{}:{}: error: {}", file, line, column, message);
}

namespace {

// Millimetres to metres. A division, so that 1400 mm is exactly the double nearest 1.4 m (as the
// literal 1.4 is); multiplying by 0.001 is one ulp off for many values.
double mm_to_m(double mm) {
  return mm / 1000.0;
}
// Play and playbook files are small text; anything bigger is not one.
constexpr std::uintmax_t kMaxFileBytes = 1 << 20;

constexpr std::array<std::string_view, 7> kPlayKeywords{
    "PLAY", "APPLICABLE", "DONE", "TIMEOUT", "FIXEDROLES", "OROLE", "ROLE"};
constexpr std::array<std::string_view, 4> kDoneStatuses{"succeeded", "failed", "aborted",
                                                        "completed"};

// Edit distance, for "did you mean".
std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

// "; did you mean 'x'?" for the nearest candidate within a third of the word's length, or "".
template <typename Range, typename Name>
std::string suggestion(std::string_view word, const Range& candidates, Name name_of) {
  std::string_view best;
  if (word.size() < 3) return {};  // one or two letters: any guess is noise
  std::size_t best_d = std::max<std::size_t>(1, word.size() / 3) + 1;
  for (const auto& c : candidates) {
    const std::string_view n = name_of(c);
    const std::size_t d = edit_distance(word, n);
    if (d < best_d) {
      best_d = d;
      best = n;
    }
  }
  return best.empty() ? std::string() : fmt::format("; did you mean '{}'?", best);
}

std::string join(std::span<const std::string_view> words, std::string_view last_sep) {
  std::string s;
  for (std::size_t i = 0; i < words.size(); ++i) {
    if (i > 0) s += (i + 1 == words.size()) ? last_sep : ", ";
    s += words[i];
  }
  return s;
}

// "unknown <what> 'word'", then "; did you mean 'x'?" when a name is close, else the list of
// names when it is short enough to read ("; expected a, b or c").
template <typename Range, typename Name>
std::string unknown(std::string_view what, std::string_view word, const Range& candidates,
                    Name name_of, bool list, std::string_view context = "") {
  std::string msg = fmt::format("unknown {} '{}'{}", what, word, context);
  const std::string hint = suggestion(word, candidates, name_of);
  if (!hint.empty()) return msg + hint;
  if (!list) return msg;
  std::vector<std::string_view> names;
  for (const auto& c : candidates) names.push_back(name_of(c));
  return msg + "; expected " + join(names, " or ");
}
constexpr auto kSame = [](std::string_view s) { return s; };

std::string describe_kind(const ParamSpec& spec) {
  switch (spec.kind) {
    case Param::Kind::kNumber:
      return "a number";
    case Param::Kind::kLength:
      return "a length in mm";
    case Param::Kind::kAngle:
      return "an angle in radians";
    case Param::Kind::kInteger:
      return "an integer";
    case Param::Kind::kRole:
      return "a role index, counted from 0";
    case Param::Kind::kOpponentRole:
      return "an OROLE index, counted from 0";
    case Param::Kind::kKeyword:
      return join(spec.keywords, " or ");
    case Param::Kind::kCoordinate:
      return "a coordinate {[side][origin][d] x y}";
    case Param::Kind::kDirection:
      return "a direction {[side][origin][d] angle}";
    case Param::Kind::kRegion:
      return "a region {R p1 p2 w} or {C c r}";
  }
  return "?";
}

std::optional<std::string> read_file(const std::filesystem::path& path, std::string* error) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    *error = std::filesystem::exists(path, ec) ? "not a regular file" : "no such file";
    return std::nullopt;
  }
  if (std::filesystem::file_size(path, ec) > kMaxFileBytes) {
    *error = fmt::format("larger than {} bytes: not a play file", kMaxFileBytes);
    return std::nullopt;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    *error = "cannot be opened";
    return std::nullopt;
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Splits text into lines (LF or CRLF; a CR is stripped by the lexer as blank).
std::vector<std::string_view> split_lines(std::string_view text) {
  std::vector<std::string_view> lines;
  std::size_t b = 0;
  while (b <= text.size()) {
    std::size_t e = text.find('\n', b);
    if (e == std::string_view::npos) {
      if (b < text.size()) lines.push_back(text.substr(b));
      break;
    }
    lines.push_back(text.substr(b, e - b));
    b = e + 1;
  }
  return lines;
}

// Collects the diagnostics of one file, up to the cap.
class Diagnostics {
 public:
  explicit Diagnostics(std::string file) : file_(std::move(file)) {}

  void error(int line, int column, std::string message) {
    if (full()) return;
    out_.push_back({file_, line, column, std::move(message)});
    if (++count_ == kMaxErrorsPerFile)
      out_.push_back({file_, line, column,
                      fmt::format("too many errors ({}); the rest of the file is not checked",
                                  kMaxErrorsPerFile)});
  }
  // An error that points at a malformed token says what is wrong with the token instead.
  void error(const Token& t, std::string message) {
    error(t.line, t.column, t.kind == Token::Kind::kBad ? t.problem : std::move(message));
  }
  void error(const SourceSpan& s, std::string message) {
    error(s.line, s.column, std::move(message));
  }
  void append(const std::vector<Diagnostic>& more) {
    out_.insert(out_.end(), more.begin(), more.end());
  }
  [[nodiscard]] bool full() const { return count_ >= kMaxErrorsPerFile; }
  [[nodiscard]] int count() const { return count_; }
  [[nodiscard]] bool empty() const { return out_.empty(); }
  [[nodiscard]] const std::string& file() const { return file_; }
  [[nodiscard]] std::vector<Diagnostic> take() { return std::move(out_); }

 private:
  std::string file_;
  std::vector<Diagnostic> out_;
  int count_ = 0;
};

SourceSpan span_of(const Token& t) {
  return {t.line, t.column};
}

// ---------------------------------------------------------------------------------------------
// Plays.

class PlayParser {
 public:
  PlayParser(std::string_view text, std::string file) : text_(text), diags_(std::move(file)) {
    play_.file = diags_.file();
  }

  ParseResult<Play> run() {
    const auto lines = split_lines(text_);
    for (std::size_t i = 0; i < lines.size() && !diags_.full(); ++i) {
      Lexer lex(lines[i], static_cast<int>(i) + 1);
      statement(lex);
    }
    if (!diags_.full()) finish(static_cast<int>(lines.size()));
    ParseResult<Play> result;
    if (diags_.empty()) result.value = std::move(play_);
    result.diagnostics = diags_.take();
    return result;
  }

 private:
  // A reference to a role or OROLE index, checked once the whole play is read.
  struct IndexRef {
    int index;
    SourceSpan span;
    std::string tactic;
    int in_role;  // 0-based role the reference is in
  };

  // statement := play | applicable | done | timeout | fixedroles | orole | role | tactic-line
  void statement(Lexer& lex) {
    const Token first = lex.peek();
    if (first.kind == TK::kEnd) return;
    if (first.kind == TK::kBad) {
      diags_.error(first, first.problem);
      return;
    }
    if (first.kind != TK::kWord) {
      diags_.error(first, in_roles() ? "expected a tactic, saw " + describe(first)
                                     : "expected a keyword (" + join(kPlayKeywords, " or ") +
                                           "), saw " + describe(first));
      return;
    }
    const std::string_view kw = first.text;
    if (kw != "PLAY" && !play_seen_ && !missing_play_reported_) {
      missing_play_reported_ = true;
      diags_.error(first, "expected 'PLAY <name>' before " + describe(first) +
                              ": a play file starts with its PLAY line");
    }
    if (kw == "PLAY") return play_line(lex);
    if (kw == "ROLE") return role_line(lex);
    const bool header =
        std::find(kPlayKeywords.begin(), kPlayKeywords.end(), kw) != kPlayKeywords.end();
    if (header && in_roles()) {
      diags_.error(first, fmt::format("'{}' after the first ROLE: APPLICABLE, DONE, TIMEOUT, "
                                      "FIXEDROLES and OROLE come before the roles",
                                      kw));
      return;
    }
    if (kw == "APPLICABLE") return applicable_line(lex);
    if (kw == "DONE") return done_line(lex);
    if (kw == "TIMEOUT") return timeout_line(lex);
    if (kw == "FIXEDROLES") return fixedroles_line(lex);
    if (kw == "OROLE") return orole_line(lex);
    if (in_roles()) return tactic_line(lex);
    if (find_tactic(kw) != nullptr || is_no_tactic(kw)) {
      diags_.error(first,
                   fmt::format("tactic '{}' before the first ROLE: write 'ROLE 1' above it", kw));
      return;
    }
    diags_.error(first, unknown("keyword", kw, kPlayKeywords, kSame, true));
  }

  [[nodiscard]] bool in_roles() const { return !play_.roles.empty(); }

  // play := "PLAY" <rest of line>
  void play_line(Lexer& lex) {
    const Token kw = lex.next();
    if (play_seen_) {
      diags_.error(kw, fmt::format("second PLAY line (the first is at line {}): one play per file",
                                   play_.span.line));
      return;
    }
    play_seen_ = true;
    play_.span = span_of(kw);
    play_.name = std::string(lex.raw_rest(kw.column + 4));
    if (play_.name.empty())
      diags_.error(kw.line, lex.end_column(),
                   "expected the play's name after PLAY, saw end of line");
  }

  // applicable := "APPLICABLE" conj
  void applicable_line(Lexer& lex) {
    const Token kw = lex.next();
    if (auto c = conjunction(lex, kw)) play_.applicable.push_back(std::move(*c));
  }

  // done := "DONE" status conj
  void done_line(Lexer& lex) {
    const Token kw = lex.next();
    const Token status = lex.next();
    if (status.kind != TK::kWord) {
      diags_.error(status, "expected a DONE status (" + join(kDoneStatuses, " or ") + "), saw " +
                               describe(status));
      return;
    }
    DoneCondition d;
    d.span = span_of(kw);
    if (status.text == "succeeded")
      d.outcome = Outcome::kSucceeded;
    else if (status.text == "failed")
      d.outcome = Outcome::kFailed;
    else if (status.text == "aborted")
      d.outcome = Outcome::kAborted;
    else if (status.text == "completed")
      d.outcome = Outcome::kCompleted;
    else {
      diags_.error(status, unknown("DONE status", status.text, kDoneStatuses, kSame, true));
      return;
    }
    if (auto c = conjunction(lex, kw)) {
      d.terms = std::move(*c);
      play_.done.push_back(std::move(d));
    }
  }

  // timeout := "TIMEOUT" <seconds>
  void timeout_line(Lexer& lex) {
    const Token kw = lex.next();
    if (timeout_span_.line > 0) {
      diags_.error(kw, fmt::format("second TIMEOUT (the first is at line {})", timeout_span_.line));
      return;
    }
    timeout_span_ = span_of(kw);
    const Token t = lex.next();
    if (t.kind != TK::kNumber) {
      diags_.error(t, "expected the timeout in seconds after TIMEOUT, saw " + describe(t));
      return;
    }
    if (t.number < 0) {
      diags_.error(t, "the timeout must be >= 0 seconds, saw " + describe(t));
      return;
    }
    play_.timeout_s = t.number;
    expect_end(lex, "the timeout");
  }

  // fixedroles := "FIXEDROLES" int... (1-based robot slots in the file, 0-based in the tree)
  void fixedroles_line(Lexer& lex) {
    const Token kw = lex.next();
    if (fixedroles_span_.line > 0) {
      diags_.error(
          kw, fmt::format("second FIXEDROLES (the first is at line {})", fixedroles_span_.line));
      return;
    }
    fixedroles_span_ = span_of(kw);
    std::vector<int> slots;
    while (!lex.at_end()) {
      const Token t = lex.next();
      if (t.kind != TK::kNumber || !t.integral) {
        diags_.error(t, fmt::format("expected a robot slot (1 to {}) in FIXEDROLES, saw {}",
                                    kMaxRoles, describe(t)));
        return;
      }
      if (t.number < 1 || t.number > kMaxRoles) {
        diags_.error(
            t, fmt::format("FIXEDROLES slots count from 1 to {}, saw {}", kMaxRoles, describe(t)));
        return;
      }
      slots.push_back(static_cast<int>(t.number) - 1);
    }
    if (slots.empty()) {
      diags_.error(lex.peek(), fmt::format("expected a robot slot (1 to {}) in FIXEDROLES, saw end "
                                           "of line",
                                           kMaxRoles));
      return;
    }
    play_.fixed_roles = std::move(slots);
  }

  // orole := "OROLE" int selector
  void orole_line(Lexer& lex) {
    const Token kw = lex.next();
    const Token n = lex.next();
    if (n.kind != TK::kNumber || !n.integral) {
      diags_.error(n, "expected the OROLE's number after OROLE, saw " + describe(n));
      return;
    }
    const int position = static_cast<int>(play_.opponent_roles.size());
    if (n.number != position) {
      diags_.error(n, fmt::format("OROLE {} is declared as number {}: tactics refer to OROLEs in "
                                  "declaration order, so number them 0, 1, 2...",
                                  n.text, position));
      return;
    }
    const Token sel = lex.next();
    if (sel.kind != TK::kWord) {
      diags_.error(sel,
                   "expected an opponent selector after the OROLE's number, saw " + describe(sel));
      return;
    }
    const auto selector = world::find_opponent_selector(sel.text);
    if (!selector) {
      diags_.error(sel, unknown(
                            "opponent selector", sel.text, world::kOpponentSelectors,
                            [](const auto& s) { return s.name; }, true));
      return;
    }
    play_.opponent_roles.push_back({static_cast<int>(n.number), *selector, span_of(kw)});
    expect_end(lex, "the selector");
  }

  // role := "ROLE" [int] [rest ignored]
  void role_line(Lexer& lex) {
    const Token kw = lex.next();
    const int ordinal = static_cast<int>(play_.roles.size()) + 1;
    if (ordinal > kMaxRoles) {
      diags_.error(kw,
                   fmt::format("a play has at most {} roles; this is role {}", kMaxRoles, ordinal));
    } else if (const Token& n = lex.peek(); n.kind == TK::kNumber && n.number != ordinal) {
      diags_.error(n, fmt::format("ROLE {} is the play's role {}: number the roles 1, 2, 3... "
                                  "in order",
                                  n.text, ordinal));
    }
    Role r;
    r.span = span_of(kw);
    play_.roles.push_back(std::move(r));
    role_had_error_.push_back(false);
    role_ended_ = false;
  }

  // tactic-line := tactic-name params... | "none"
  void tactic_line(Lexer& lex) {
    const int before = diags_.count();
    tactic_call(lex);
    if (diags_.count() != before) role_had_error_.back() = true;
  }
  void tactic_call(Lexer& lex) {
    const Token name = lex.next();
    Role& role = play_.roles.back();
    const int role_index = static_cast<int>(play_.roles.size()) - 1;
    if (role_ended_) {
      diags_.error(name, fmt::format("{} after 'none' in ROLE {} is never run: 'none' ends the "
                                     "role's tactics",
                                     describe(name), role_index + 1));
      return;
    }
    if (is_no_tactic(name.text)) {
      role_ended_ = true;
      expect_end(lex, "'" + std::string(name.text) + "'");
      return;
    }
    const TacticInfo* info = find_tactic(name.text);
    if (info == nullptr) {
      diags_.error(name, unknown(
                             "tactic", name.text, tactic_registry(),
                             [](const TacticInfo& t) { return t.name; }, false) +
                             " (plays/README.md lists the tactics)");
      return;
    }
    TacticCall call;
    call.name = std::string(name.text);
    call.span = span_of(name);
    // Index references are checked at the end, and only for lines that parsed.
    const std::size_t role_refs = role_refs_.size(), orole_refs = orole_refs_.size();
    const auto drop_refs = [&] {
      role_refs_.resize(role_refs);
      orole_refs_.resize(orole_refs);
    };
    std::string_view last_keyword;
    for (const ParamSpec& spec : info->params) {
      if (!spec.only_after_keyword.empty()) {
        if (last_keyword != spec.only_after_keyword) continue;
      } else if (spec.optional && lex.at_end()) {
        if (spec.kind == Param::Kind::kKeyword && !spec.default_keyword.empty()) {
          Param p;
          p.kind = Param::Kind::kKeyword;
          p.keyword = std::string(spec.default_keyword);
          p.span = call.span;
          last_keyword = spec.default_keyword;
          call.params.push_back(std::move(p));
        }
        continue;
      }
      auto p = param(lex, spec, *info, role_index);
      if (!p) return drop_refs();
      if (p->kind == Param::Kind::kKeyword) {
        for (auto k : spec.keywords)
          if (k == p->keyword) last_keyword = k;
      }
      call.params.push_back(std::move(*p));
    }
    if (!lex.at_end()) {
      const Token extra = lex.peek();
      diags_.error(extra, fmt::format("unexpected {} after the parameters of '{}' ({})",
                                      describe(extra), info->name, signature(*info)));
      return drop_refs();
    }
    role.tactics.push_back(std::move(call));
  }

  // One tactic parameter of the kind its signature says.
  std::optional<Param> param(Lexer& lex, const ParamSpec& spec, const TacticInfo& info,
                             int role_index) {
    const std::string what = fmt::format("<{}> of '{}'", spec.name, info.name);
    const auto expected = [&](const Token& t) {
      diags_.error(t,
                   fmt::format("expected {} ({}), saw {}", what, describe_kind(spec), describe(t)));
    };
    Param p;
    p.kind = spec.kind;
    p.span = span_of(lex.peek());
    switch (spec.kind) {
      case Param::Kind::kNumber:
      case Param::Kind::kAngle: {
        const Token t = lex.next();
        if (t.kind != TK::kNumber) return expected(t), std::nullopt;
        p.number = t.number;
        return p;
      }
      case Param::Kind::kLength: {
        const Token& t = lex.peek();
        if (t.kind != TK::kNumber && t.kind != TK::kParen)
          return expected(lex.next()), std::nullopt;
        const auto l = length(lex, what);
        if (!l) return std::nullopt;
        p.number = l->m;
        p.per_size = l->per_size;
        return p;
      }
      case Param::Kind::kInteger:
      case Param::Kind::kRole:
      case Param::Kind::kOpponentRole: {
        const Token t = lex.next();
        if (t.kind != TK::kNumber || !t.integral) return expected(t), std::nullopt;
        const int lo = spec.kind == Param::Kind::kInteger ? spec.min_integer : 0;
        const int hi = spec.kind == Param::Kind::kInteger ? spec.max_integer : 1000;
        if (t.number < lo || t.number > hi) {
          diags_.error(t, fmt::format("{} must be {} to {}, saw {}", what, lo, hi, describe(t)));
          return std::nullopt;
        }
        p.integer = static_cast<int>(t.number);
        if (spec.kind == Param::Kind::kRole)
          role_refs_.push_back({p.integer, p.span, std::string(info.name), role_index});
        if (spec.kind == Param::Kind::kOpponentRole)
          orole_refs_.push_back({p.integer, p.span, std::string(info.name), role_index});
        return p;
      }
      case Param::Kind::kKeyword: {
        const Token t = lex.next();
        if (t.kind != TK::kWord) return expected(t), std::nullopt;
        if (std::find(spec.keywords.begin(), spec.keywords.end(), t.text) == spec.keywords.end()) {
          diags_.error(t, unknown("keyword", t.text, spec.keywords, kSame, true, " for " + what));
          return std::nullopt;
        }
        p.keyword = std::string(t.text);
        return p;
      }
      case Param::Kind::kCoordinate: {
        auto c = coordinate(lex, what);
        if (!c) return std::nullopt;
        p.coordinate = *c;
        return p;
      }
      case Param::Kind::kDirection: {
        auto d = direction(lex, what);
        if (!d) return std::nullopt;
        p.direction = *d;
        return p;
      }
      case Param::Kind::kRegion: {
        auto r = region(lex, what);
        if (!r) return std::nullopt;
        p.region = *r;
        return p;
      }
    }
    return std::nullopt;
  }

  struct Prefix {
    SideRef side = SideRef::kAbsolute;
    OriginRef origin = OriginRef::kAbsolute;
    bool dynamic = false;
  };

  // prefix := [A|B|S|O|G][A|B][d], written as one word
  std::optional<Prefix> prefix(Lexer& lex) {
    Prefix p;
    if (lex.peek().kind != TK::kWord) return p;
    const Token w = lex.next();
    const std::string_view s = w.text;
    std::size_t i = 0;
    if (i < s.size() && std::string_view("ABSOG").find(s[i]) != std::string_view::npos) {
      switch (s[i++]) {
        case 'B':
          p.side = SideRef::kBall;
          break;
        case 'S':
          p.side = SideRef::kStrong;
          break;
        case 'O':
          p.side = SideRef::kBallOrStrong;
          break;
        case 'G':
          p.side = SideRef::kField;
          break;
        default:
          break;
      }
    }
    if (i < s.size() && (s[i] == 'A' || s[i] == 'B'))
      p.origin = s[i++] == 'B' ? OriginRef::kBall : OriginRef::kAbsolute;
    if (i < s.size() && s[i] == 'd') {
      p.dynamic = true;
      ++i;
    }
    if (i != s.size()) {
      diags_.error(w, fmt::format("bad coordinate prefix '{}': expected a side letter A, B, S, O "
                                  "or G, then an origin letter A or B, then d, e.g. 'BBd'",
                                  s));
      return std::nullopt;
    }
    return p;
  }

  // Parses an optional '{' and returns whether it was there.
  static bool open_brace(Lexer& lex, Token* brace) {
    if (lex.peek().kind != TK::kLBrace) return false;
    *brace = lex.next();
    return true;
  }
  bool close_brace(Lexer& lex, const Token& open, std::string_view what) {
    const Token t = lex.next();
    if (t.kind == TK::kRBrace) return true;
    diags_.error(t, fmt::format("expected '}}' to close {} opened at column {}, saw {}", what,
                                open.column, describe(t)));
    return false;
  }
  std::optional<double> number(Lexer& lex, std::string_view what) {
    const Token t = lex.next();
    if (t.kind == TK::kNumber) return t.number;
    diags_.error(t, fmt::format("expected {}, saw {}", what, describe(t)));
    return std::nullopt;
  }
  // length := number (mm) | field-length
  std::optional<FieldLength> length(Lexer& lex, std::string_view what) {
    const Token t = lex.next();
    if (t.kind == TK::kNumber) return FieldLength{mm_to_m(t.number), {}};
    if (t.kind == TK::kParen) return field_length(t);
    diags_.error(t, fmt::format("expected {}, saw {}", what, describe(t)));
    return std::nullopt;
  }

  // field-length := "(" [sign] term { sign term } ")"   sign := "+" | "-"
  // term := number [name] | name      (a number in mm; a name a field size or a landmark)
  // The inside of a kParen token, read by character: `0.5hl` is one term, `hl-300` two.
  std::optional<FieldLength> field_length(const Token& t) {
    const std::string_view s = t.text;  // with its parentheses
    const std::size_t end = s.size() - 1;
    const auto col = [&](std::size_t i) { return t.column + static_cast<int>(i); };
    const auto fail = [&](std::size_t i, std::string message) {
      diags_.error(t.line, col(i), std::move(message));
      return std::nullopt;
    };
    const auto space = [&](std::size_t i) { return s[i] == ' ' || s[i] == '\t' || s[i] == '\r'; };
    const auto digit = [&](std::size_t i) { return i < end && s[i] >= '0' && s[i] <= '9'; };
    const auto word_start = [&](std::size_t i) {
      return i < end && (std::isalpha(static_cast<unsigned char>(s[i])) != 0 || s[i] == '_');
    };
    const auto word_char = [&](std::size_t i) { return word_start(i) || digit(i); };
    const auto seen = [&](std::size_t i) {
      return i >= end ? std::string("')'") : fmt::format("'{}'", s[i]);
    };
    std::size_t i = 1;
    const auto skip = [&] {
      while (i < end && space(i)) ++i;
    };
    skip();
    if (i == end)
      return fail(0,
                  "empty field length '()': write millimetres and field sizes, e.g. "
                  "(their_defense - 300) or (0.5 hl)");
    double mm = 0.0;
    FieldCoefficients k{};
    bool first = true;
    while (true) {
      skip();
      double sign = 1.0;
      std::string after = "at the start of";
      if (i < end && (s[i] == '+' || s[i] == '-')) {
        sign = s[i] == '-' ? -1.0 : 1.0;
        after = fmt::format("after '{}' in", s[i]);
        ++i;
        skip();
      } else if (!first) {
        return fail(i,
                    fmt::format("expected '+' or '-' between the terms of {}, saw {}", s, seen(i)));
      }
      first = false;
      // number := digits [. digits] [e [sign] digits]
      std::optional<double> factor;
      if (digit(i) || (i < end && s[i] == '.' && digit(i + 1))) {
        const std::size_t b = i;
        while (digit(i)) ++i;
        if (i < end && s[i] == '.') {
          ++i;
          while (digit(i)) ++i;
        }
        if (i < end && (s[i] == 'e' || s[i] == 'E')) {
          std::size_t j = i + 1;
          if (j < end && (s[j] == '+' || s[j] == '-')) ++j;
          if (digit(j)) {
            i = j;
            while (digit(i)) ++i;
          }
        }
        double v = 0.0;
        const auto r = std::from_chars(s.data() + b, s.data() + i, v);
        if (r.ec != std::errc() || !std::isfinite(v))
          return fail(b, fmt::format("number '{}' in {} is out of range", s.substr(b, i - b), s));
        factor = v;
        skip();
      }
      if (word_start(i)) {
        const std::size_t b = i;
        while (word_char(i)) ++i;
        const std::string_view name = s.substr(b, i - b);
        const auto per_size = find_field_term(name);
        if (!per_size) return fail(b, unknown_field_term(name, s));
        skip();
        if (word_start(i)) {
          std::size_t e = i;
          while (word_char(e)) ++e;
          return fail(i,
                      fmt::format("'{} {}' in {} multiplies a field size by a field size: a term "
                                  "is a number, a name, or a number times a name",
                                  name, s.substr(i, e - i), s));
        }
        const double c = sign * factor.value_or(1.0);
        for (std::size_t n = 0; n < kFieldSizes; ++n) k[n] += c * (*per_size)[n];
      } else if (factor) {
        mm += sign * *factor;
      } else {
        return fail(
            i, fmt::format("expected a number or a field size {} {}, saw {}", after, s, seen(i)));
      }
      skip();
      if (i >= end) break;
    }
    return FieldLength{mm_to_m(mm), k};
  }

  static std::string unknown_field_term(std::string_view name, std::string_view expr) {
    std::vector<std::string_view> names;
    for (const auto& n : kFieldSizeNames) names.push_back(n.name);
    for (const auto& l : kFieldLandmarks) names.push_back(l.name);
    std::string sizes, landmarks;
    for (const auto& n : kFieldSizeNames) sizes += (sizes.empty() ? "" : " ") + std::string(n.name);
    for (const auto& l : kFieldLandmarks)
      landmarks += (landmarks.empty() ? "" : " ") + std::string(l.name);
    return fmt::format("unknown field size '{}' in {}: the sizes are {} and the landmarks {}{}",
                       name, expr, sizes, landmarks, suggestion(name, names, kSame));
  }

  // coordinate := ["{"] [prefix] x y ["}"]   (mm)
  std::optional<Coordinate> coordinate(Lexer& lex, std::string_view what) {
    Coordinate c;
    c.span = span_of(lex.peek());
    Token open;
    const bool braced = open_brace(lex, &open);
    const auto pre = prefix(lex);
    if (!pre) return std::nullopt;
    c.side = pre->side;
    c.origin = pre->origin;
    c.dynamic = pre->dynamic;
    const std::string x_what = fmt::format("the x of {} (mm)", what);
    const auto x = length(lex, x_what);
    if (!x) return std::nullopt;
    const auto y = length(lex, fmt::format("the y of {} (mm)", what));
    if (!y) return std::nullopt;
    if (braced && !close_brace(lex, open, "the coordinate")) return std::nullopt;
    c.vec_m = Vec2(x->m, y->m);
    c.x_per_size = x->per_size;
    c.y_per_size = y->per_size;
    return c;
  }

  // direction := ["{"] [prefix] angle ["}"]   (radians)
  std::optional<Direction> direction(Lexer& lex, std::string_view what) {
    Direction d;
    d.span = span_of(lex.peek());
    Token open;
    const bool braced = open_brace(lex, &open);
    const auto pre = prefix(lex);
    if (!pre) return std::nullopt;
    d.side = pre->side;
    d.origin = pre->origin;
    d.dynamic = pre->dynamic;
    const auto a = number(lex, fmt::format("the angle of {} (radians)", what));
    if (!a) return std::nullopt;
    if (braced && !close_brace(lex, open, "the direction")) return std::nullopt;
    d.angle_rad = *a;
    return d;
  }

  // region := ["{"] ("R" coordinate coordinate half-width | "C" coordinate radius) ["}"]
  std::optional<Region> region(Lexer& lex, std::string_view what) {
    Region r;
    r.span = span_of(lex.peek());
    Token open;
    const bool braced = open_brace(lex, &open);
    const Token k = lex.next();
    if (k.kind != TK::kWord || (k.text != "R" && k.text != "C")) {
      diags_.error(
          k, fmt::format("expected {} ({{R p1 p2 w}} or {{C c r}}), saw {}", what, describe(k)));
      return std::nullopt;
    }
    const bool rect = k.text == "R";
    r.kind = rect ? Region::Kind::kRectangle : Region::Kind::kCircle;
    auto p1 = coordinate(lex, rect ? "the region's first point" : "the circle's centre");
    if (!p1) return std::nullopt;
    r.p1 = *p1;
    if (rect) {
      auto p2 = coordinate(lex, "the region's second point");
      if (!p2) return std::nullopt;
      r.p2 = *p2;
    }
    const Token t = lex.peek();
    if (t.kind != TK::kNumber && t.kind != TK::kParen) {
      diags_.error(t, fmt::format("expected the region's {} (mm), saw {}",
                                  rect ? "half-width" : "radius", describe(t)));
      return std::nullopt;
    }
    const auto w = length(lex, "");
    if (!w) return std::nullopt;
    // A field-relative one can only be checked on a field (play/coordinates.h clamps it at 0).
    if (!w->relative() && w->m < 0) {
      diags_.error(t, fmt::format("the region's {} must be >= 0, saw {}",
                                  rect ? "half-width" : "radius", describe(t)));
      return std::nullopt;
    }
    (rect ? r.half_width_m : r.radius_m) = w->m;
    (rect ? r.half_width_per_size : r.radius_per_size) = w->per_size;
    if (braced && !close_brace(lex, open, "the region")) return std::nullopt;
    return r;
  }

  // conj := term { term }
  std::optional<Conjunction> conjunction(Lexer& lex, const Token& keyword) {
    Conjunction c;
    while (!lex.at_end()) {
      auto t = term(lex);
      if (!t) return std::nullopt;
      c.push_back(*t);
    }
    if (c.empty()) {
      diags_.error(lex.peek(),
                   fmt::format("expected a predicate after {}, saw end of line", keyword.text));
      return std::nullopt;
    }
    return c;
  }

  // term := ["!"] pred | "{" ["!"] pred [number] "}"
  std::optional<PredicateTerm> term(Lexer& lex) {
    PredicateTerm term;
    term.span = span_of(lex.peek());
    Token open;
    const bool braced = open_brace(lex, &open);
    if (lex.peek().kind == TK::kBang) {
      (void)lex.next();
      term.negated = true;
    }
    const Token name = lex.next();
    if (name.kind != TK::kWord) {
      diags_.error(name, name.kind == TK::kBad ? name.problem
                                               : "expected a predicate, saw " + describe(name));
      return std::nullopt;
    }
    const auto info = world::find_predicate(name.text);
    if (!info) {
      diags_.error(name, unknown(
                             "predicate", name.text, world::kPredicates,
                             [](const auto& p) { return p.name; }, false) +
                             " (plays/README.md lists the predicates)");
      return std::nullopt;
    }
    term.predicate = info->predicate;
    if (info->arg != world::PredicateArg::kNone) {
      if (!braced) {
        diags_.error(name, fmt::format("predicate '{}' takes an argument: write {{{}{} X}}",
                                       name.text, term.negated ? "!" : "", name.text));
        return std::nullopt;
      }
      const bool count = info->arg == world::PredicateArg::kCount;
      if (!count && lex.peek().kind == TK::kParen) {
        const auto l = field_length(lex.next());
        if (!l) return std::nullopt;
        term.arg = l->m;
        term.arg_per_size = l->per_size;
      } else {
        const Token a = lex.next();
        if (a.kind != TK::kNumber || (count && (!a.integral || a.number < 0))) {
          diags_.error(a, fmt::format("expected the argument of '{}' ({}), saw {}", name.text,
                                      count ? "a count of robots" : "a length in mm", describe(a)));
          return std::nullopt;
        }
        term.arg = count ? a.number : mm_to_m(a.number);
      }
    }
    if (braced) {
      const Token t = lex.next();
      if (t.kind != TK::kRBrace) {
        if (info->arg == world::PredicateArg::kNone && t.kind == TK::kNumber)
          diags_.error(
              t, fmt::format("predicate '{}' takes no argument, saw {}", name.text, describe(t)));
        else
          diags_.error(t, fmt::format("expected '}}' to close the predicate opened at column {}, "
                                      "saw {}",
                                      open.column, describe(t)));
        return std::nullopt;
      }
    }
    return term;
  }

  void expect_end(Lexer& lex, std::string_view after) {
    if (lex.at_end()) return;
    const Token t = lex.peek();
    diags_.error(t, fmt::format("unexpected {} after {}", describe(t), after));
  }

  // Checks that need the whole play.
  void finish(int line_count) {
    if (!play_seen_ && !missing_play_reported_) {
      diags_.error(1, 1,
                   text_.find_first_not_of(" \t\r\n") == std::string_view::npos
                       ? "empty play file: expected 'PLAY <name>'"
                       : "expected 'PLAY <name>': a play file starts with its PLAY line");
      return;
    }
    if (play_.roles.empty()) {
      diags_.error(std::max(line_count, 1), 1,
                   fmt::format("the play has no ROLE: a play has 1 to {} roles", kMaxRoles));
      return;
    }
    for (std::size_t i = 0; i < play_.roles.size(); ++i)
      if (play_.roles[i].tactics.empty() && !role_had_error_[i])
        diags_.error(play_.roles[i].span,
                     fmt::format("ROLE {} has no tactic: a role runs at least one", i + 1));
    const int n_roles = static_cast<int>(play_.roles.size());
    for (const auto& ref : role_refs_) {
      if (ref.index >= n_roles)
        diags_.error(ref.span, fmt::format("'{}' refers to role {}, but the play's roles are 0 to "
                                           "{} (role indices count from 0: ROLE 1 is 0)",
                                           ref.tactic, ref.index, n_roles - 1));
      else if (ref.index == ref.in_role)
        diags_.error(ref.span, fmt::format("'{}' in ROLE {} refers to its own role (index {})",
                                           ref.tactic, ref.in_role + 1, ref.index));
    }
    const int n_oroles = static_cast<int>(play_.opponent_roles.size());
    for (const auto& ref : orole_refs_) {
      if (ref.index >= n_oroles)
        diags_.error(ref.span,
                     n_oroles == 0
                         ? fmt::format("'{}' refers to OROLE {}, but the play declares no OROLE",
                                       ref.tactic, ref.index)
                         : fmt::format("'{}' refers to OROLE {}, but the play declares {}",
                                       ref.tactic, ref.index,
                                       n_oroles == 1 ? std::string("only OROLE 0")
                                                     : fmt::format("OROLE 0 to {}", n_oroles - 1)));
    }
    if (!play_.fixed_roles.empty()) {
      if (static_cast<int>(play_.fixed_roles.size()) != n_roles) {
        diags_.error(fixedroles_span_,
                     fmt::format("FIXEDROLES lists {} robot slot{} but the play has {} role{}",
                                 play_.fixed_roles.size(), play_.fixed_roles.size() == 1 ? "" : "s",
                                 n_roles, n_roles == 1 ? "" : "s"));
      } else {
        std::vector<bool> seen(static_cast<std::size_t>(n_roles), false);
        for (const int slot : play_.fixed_roles) {  // 0-based: the reader checked >= 0
          if (slot >= n_roles || seen[static_cast<std::size_t>(slot)]) {
            diags_.error(fixedroles_span_,
                         fmt::format("FIXEDROLES must list each slot 1 to {} once", n_roles));
            break;
          }
          seen[static_cast<std::size_t>(slot)] = true;
        }
      }
    }
  }

  std::string_view text_;
  Diagnostics diags_;
  Play play_;
  bool play_seen_ = false;
  bool missing_play_reported_ = false;
  bool role_ended_ = false;
  std::vector<bool> role_had_error_;  // per role: a tactic line failed (no "has no tactic" then)
  SourceSpan timeout_span_;
  SourceSpan fixedroles_span_;
  std::vector<IndexRef> role_refs_;
  std::vector<IndexRef> orole_refs_;
};

}  // namespace

ParseResult<Play> parse_play(std::string_view text, std::string file) {
  return PlayParser(text, std::move(file)).run();
}

ParseResult<Play> load_play(const std::filesystem::path& path) {
  std::string error;
  const auto text = read_file(path, &error);
  if (!text) return {std::nullopt, {{path.string(), 0, 0, "cannot read the play: " + error}}};
  return parse_play(*text, path.string());
}

// ---------------------------------------------------------------------------------------------
// Playbooks.

namespace {

// robots := "robots" N ["-" M]   (team sizes, the goalie included; at most once per playbook)
void robots_line(Lexer& lex, Diagnostics& diags, Playbook& book, SourceSpan* seen) {
  const Token kw = lex.next();
  if (seen->line > 0) {
    diags.error(kw, fmt::format("second 'robots' line (the first is at line {}): a playbook says "
                                "its team sizes once",
                                seen->line));
    return;
  }
  *seen = span_of(kw);
  const std::string expected = fmt::format(
      "a team size N or N-M (robots on the field, the goalie included, 1 to {})", kMaxTeamRobots);
  const Token n = lex.next();
  if (n.kind != TK::kNumber || !n.integral || n.text.front() == '-' || n.text.front() == '+') {
    diags.error(n, fmt::format("expected {} after 'robots', saw {}", expected, describe(n)));
    return;
  }
  double lo = n.number, hi = n.number;
  if (!lex.at_end()) {
    // "2-4" lexes as the numbers 2 and -4.
    const Token m = lex.next();
    if (m.kind != TK::kNumber || !m.integral || m.text.front() != '-' || m.text.size() < 2) {
      diags.error(m, fmt::format("expected {} after 'robots', saw {}", expected, describe(m)));
      return;
    }
    hi = -m.number;
    if (!lex.at_end()) {
      const Token extra = lex.peek();
      diags.error(extra, fmt::format("unexpected {} after the team sizes", describe(extra)));
      return;
    }
  }
  if (lo < 1 || hi > kMaxTeamRobots) {
    diags.error(
        n, fmt::format("team sizes count from 1 to {} robots, saw {}-{}", kMaxTeamRobots, lo, hi));
    return;
  }
  if (lo > hi) {
    diags.error(n, fmt::format("'robots {}-{}': the smaller team size comes first", lo, hi));
    return;
  }
  book.min_robots = static_cast<int>(lo);
  book.max_robots = static_cast<int>(hi);
}

}  // namespace

ParseResult<Playbook> parse_playbook(std::string_view text, std::string file,
                                     const PlayLoader& load) {
  Diagnostics diags(file);
  std::vector<Diagnostic> play_diags;
  SourceSpan robots_span;
  Playbook book;
  book.file = file;
  const auto lines = split_lines(text);
  for (std::size_t i = 0; i < lines.size() && !diags.full(); ++i) {
    Lexer lex(lines[i], static_cast<int>(i) + 1);
    if (lex.at_end()) continue;
    if (const Token& first = lex.peek(); first.kind == TK::kWord && first.text == "robots") {
      robots_line(lex, diags, book, &robots_span);
      continue;
    }
    // entry := weight name
    const Token w = lex.next();
    if (w.kind != TK::kNumber) {
      diags.error(w, w.kind == TK::kBad
                         ? w.problem
                         : "expected a weight (a number > 0) and a play name, saw " + describe(w));
      continue;
    }
    if (!(w.number > 0)) {
      diags.error(w, "a play's weight must be > 0, saw " + describe(w));
      continue;
    }
    // A name is any run of characters up to a blank or a comment (file names are the author's).
    const std::string_view rest = lex.raw_rest(w.column + static_cast<int>(w.text.size()));
    const int name_column = lex.end_column() - static_cast<int>(rest.size());
    if (rest.empty()) {
      diags.error(w.line, lex.end_column(),
                  "expected a play name after the weight, saw end of line");
      continue;
    }
    const std::size_t blank = rest.find_first_of(" \t");
    const std::string name(rest.substr(0, blank));
    if (blank != std::string_view::npos) {
      const std::size_t extra = rest.find_first_not_of(" \t", blank);
      diags.error(
          w.line, name_column + static_cast<int>(extra),
          fmt::format("unexpected '{}' after the play name '{}'", rest.substr(extra), name));
      continue;
    }
    if (name.ends_with(".ply")) {
      diags.error(w.line, name_column,
                  fmt::format("write the play's name without '.ply': '{}'",
                              name.substr(0, name.size() - 4)));
      continue;
    }
    const auto dup = std::find_if(book.entries.begin(), book.entries.end(),
                                  [&](const PlaybookEntry& e) { return e.name == name; });
    if (dup != book.entries.end()) {
      diags.error(
          w.line, name_column,
          fmt::format("play '{}' is listed twice (first at line {})", name, dup->span.line));
      continue;
    }
    auto loaded = load(name);
    if (!loaded) {
      diags.error(
          w.line, name_column,
          fmt::format("play '{}' not found: there is no {}.ply beside the playbook", name, name));
      continue;
    }
    if (!loaded->value) {
      diags.error(w.line, name_column,
                  fmt::format("play '{}' has errors and is left out of the playbook", name));
      play_diags.insert(play_diags.end(), loaded->diagnostics.begin(), loaded->diagnostics.end());
      continue;
    }
    book.entries.push_back({name, w.number, std::move(*loaded->value), {w.line, w.column}});
  }
  if (book.entries.empty() && diags.empty() && play_diags.empty())
    diags.error(1, 1, "the playbook lists no play: write 'weight name' lines");
  ParseResult<Playbook> result;
  result.value = std::move(book);
  result.diagnostics = diags.take();
  result.diagnostics.insert(result.diagnostics.end(), play_diags.begin(), play_diags.end());
  return result;
}

ParseResult<Playbook> load_playbook(const std::filesystem::path& path) {
  std::string error;
  const auto text = read_file(path, &error);
  if (!text) return {std::nullopt, {{path.string(), 0, 0, "cannot read the playbook: " + error}}};
  const std::filesystem::path dir = path.parent_path();
  const PlayLoader load = [&dir](const std::string& name) -> std::optional<ParseResult<Play>> {
    const std::filesystem::path ply = dir / (name + ".ply");
    std::error_code ec;
    if (!std::filesystem::exists(ply, ec)) return std::nullopt;
    return load_play(ply);
  };
  return parse_playbook(*text, path.string(), load);
}

}  // namespace playmaker::play
