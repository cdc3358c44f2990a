#pragma once
// The play language's tokens, one line at a time (private to the play module: the language is
// line-based, so every statement and every error recovery ends at a newline).

#include <optional>
#include <string>
#include <string_view>

namespace playmaker::play::detail {

struct Token {
  enum class Kind { kWord, kNumber, kLBrace, kRBrace, kBang, kColon, kParen, kEnd, kBad };
  Kind kind = Kind::kEnd;
  std::string_view text;  // as written, a kParen with its parentheses; empty for kEnd
  int line = 0;           // 1-based
  int column = 0;         // 1-based, in bytes
  double number = 0.0;    // kNumber
  bool integral = false;  // kNumber written without a fraction or exponent
  std::string problem;    // kBad: what is wrong ("malformed number '1x'")
};

// "'x'" for a token, "end of line" at the end: for "expected X, saw Y".
[[nodiscard]] std::string describe(const Token& t);

// Tokens of one line: words [A-Za-z_][A-Za-z0-9_]*, numbers (sign, digits, fraction, exponent),
// `{ } ! :`, a parenthesised field length `( ... )` as one kParen token (the parser reads its
// inside); `#` starts a comment to the end of the line. Anything else is a kBad token.
class Lexer {
 public:
  Lexer(std::string_view line_text, int line);

  [[nodiscard]] Token next();
  [[nodiscard]] const Token& peek();
  [[nodiscard]] bool at_end() { return peek().kind == Token::Kind::kEnd; }
  // The raw text from `column` (1-based) to the comment or the end of the line, trimmed.
  [[nodiscard]] std::string_view raw_rest(int column) const;
  // The column just after the last character before a comment: where "saw end of line" points.
  [[nodiscard]] int end_column() const;

 private:
  [[nodiscard]] Token lex();
  // `t` at a '(': the field length to its ')', as one token (kParen), or a kBad one.
  [[nodiscard]] Token lex_field_length(Token t);
  // `t` at a number whose digits (after any sign) start at `body`.
  [[nodiscard]] Token lex_number(Token t, std::size_t body);

  std::string_view s_;
  std::size_t pos_ = 0;
  int line_ = 0;
  std::optional<Token> peeked_;
};

}  // namespace playmaker::play::detail
