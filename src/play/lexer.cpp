#include "lexer.h"

#include <cctype>
#include <charconv>
#include <cmath>

#include <fmt/format.h>

namespace playmaker::play::detail {
namespace {

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}
bool is_digit(char c) {
  return c >= '0' && c <= '9';
}
bool is_word_start(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
}
bool is_word_char(char c) {
  return is_word_start(c) || is_digit(c);
}

// A character as a message shows it: itself when printable, else \xNN.
std::string show_char(char c) {
  const auto u = static_cast<unsigned char>(c);
  if (u >= 0x20 && u < 0x7f) return std::string(1, c);
  return fmt::format("\\x{:02x}", u);
}

}  // namespace

std::string describe(const Token& t) {
  if (t.kind == Token::Kind::kEnd) return "end of line";
  std::string shown;
  for (char c : t.text) shown += show_char(c);
  return "'" + shown + "'";
}

Lexer::Lexer(std::string_view line_text, int line) : s_(line_text), line_(line) {}

const Token& Lexer::peek() {
  if (!peeked_) peeked_ = lex();
  return *peeked_;
}

Token Lexer::next() {
  if (peeked_) {
    Token t = std::move(*peeked_);
    peeked_.reset();
    return t;
  }
  return lex();
}

std::string_view Lexer::raw_rest(int column) const {
  std::size_t b = column > 0 ? static_cast<std::size_t>(column - 1) : 0;
  if (b > s_.size()) b = s_.size();
  std::size_t e = s_.find('#', b);
  if (e == std::string_view::npos) e = s_.size();
  while (b < e && is_space(s_[b])) ++b;
  while (e > b && is_space(s_[e - 1])) --e;
  return s_.substr(b, e - b);
}

int Lexer::end_column() const {
  std::size_t e = s_.find('#');
  if (e == std::string_view::npos) e = s_.size();
  while (e > 0 && is_space(s_[e - 1])) --e;
  return static_cast<int>(e) + 1;
}

Token Lexer::lex_field_length(Token t) {
  // To the matching ')': field lengths do not nest, so the first ')' closes it; a '(' or a
  // comment before it is left to the parser's reading of the inside to report.
  const std::size_t close = s_.find_first_of(")#", pos_ + 1);
  if (close == std::string_view::npos || s_[close] == '#') {
    t.kind = Token::Kind::kBad;
    t.text = s_.substr(pos_, 1);
    t.problem =
        "unbalanced '(': expected ')' to close the field length before the end of "
        "the line";
    pos_ = s_.size();
    return t;
  }
  t.kind = Token::Kind::kParen;
  t.text = s_.substr(pos_, close + 1 - pos_);
  pos_ = close + 1;
  return t;
}

Token Lexer::lex_number(Token t, std::size_t body) {
  const std::size_t start = pos_;
  const auto digit_at = [&](std::size_t i) { return i < s_.size() && is_digit(s_[i]); };
  std::size_t i = body;
  bool integral = true;
  while (digit_at(i)) ++i;
  if (i < s_.size() && s_[i] == '.') {
    integral = false;
    ++i;
    while (digit_at(i)) ++i;
  }
  if (i < s_.size() && (s_[i] == 'e' || s_[i] == 'E')) {
    std::size_t j = i + 1;
    if (j < s_.size() && (s_[j] == '+' || s_[j] == '-')) ++j;
    if (digit_at(j)) {
      integral = false;
      i = j;
      while (digit_at(i)) ++i;
    }
  }
  // A number runs into a letter or another dot: "12ab", "1.2.3" are one malformed token.
  bool malformed = false;
  while (i < s_.size() && (is_word_char(s_[i]) || s_[i] == '.')) {
    malformed = true;
    ++i;
  }
  pos_ = i;
  t.text = s_.substr(start, i - start);
  if (malformed) {
    t.kind = Token::Kind::kBad;
    t.problem = "malformed number " + describe(t);
    return t;
  }
  // from_chars takes no leading '+'.
  std::string_view digits = t.text;
  if (digits.front() == '+') digits.remove_prefix(1);
  double v = 0.0;
  const auto r = std::from_chars(digits.data(), digits.data() + digits.size(), v);
  if (r.ec != std::errc() || r.ptr != digits.data() + digits.size() || !std::isfinite(v)) {
    t.kind = Token::Kind::kBad;
    t.problem = "number " + describe(t) + " is out of range";
    return t;
  }
  t.kind = Token::Kind::kNumber;
  t.number = v;
  t.integral = integral;
  return t;
}

Token Lexer::lex() {
  while (pos_ < s_.size() && is_space(s_[pos_])) ++pos_;
  Token t;
  t.line = line_;
  t.column = static_cast<int>(pos_) + 1;
  if (pos_ >= s_.size() || s_[pos_] == '#') {
    t.column = end_column();
    pos_ = s_.size();
    return t;  // kEnd
  }
  const std::size_t start = pos_;
  const char c = s_[pos_];
  auto single = [&](Token::Kind k) {
    t.kind = k;
    t.text = s_.substr(pos_++, 1);
    return t;
  };
  switch (c) {
    case '{':
      return single(Token::Kind::kLBrace);
    case '}':
      return single(Token::Kind::kRBrace);
    case '!':
      return single(Token::Kind::kBang);
    case ':':
      return single(Token::Kind::kColon);
    case '(':
      return lex_field_length(t);
    case ')':
      t.kind = Token::Kind::kBad;
      t.text = s_.substr(pos_++, 1);
      t.problem = "unbalanced ')': no '(' opens it";
      return t;
    default:
      break;
  }
  if (is_word_start(c)) {
    while (pos_ < s_.size() && is_word_char(s_[pos_])) ++pos_;
    t.kind = Token::Kind::kWord;
    t.text = s_.substr(start, pos_ - start);
    return t;
  }
  const bool signed_start = (c == '-' || c == '+');
  const std::size_t body = signed_start ? pos_ + 1 : pos_;
  const auto digit_at = [&](std::size_t i) { return i < s_.size() && is_digit(s_[i]); };
  if (digit_at(body) || (body < s_.size() && s_[body] == '.' && digit_at(body + 1)))
    return lex_number(t, body);
  // Anything else is one bad character (one byte: a UTF-8 sequence shows as several \xNN).
  t.kind = Token::Kind::kBad;
  t.text = s_.substr(pos_++, 1);
  t.problem = "unexpected character " + describe(t);
  return t;
}

}  // namespace playmaker::play::detail
