// Splits script text into tokens. Private to the executive.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace tactex::bt::detail {

enum class TokenKind : std::uint8_t {
  kEnd,  // always the last token; its offset is the length of the script
  kInteger,
  kReal,
  kBoolean,
  kString,
  kIdentifier,
  kPlus,
  kMinus,
  kStar,
  kSlash,
  kDotDot,
  kAmpersand,
  kPipe,
  kCaret,
  kTilde,
  kBang,
  kAndAnd,
  kOrOr,
  kEqualEqual,
  kBangEqual,
  kLess,
  kLessEqual,
  kGreater,
  kGreaterEqual,
  kColonEqual,
  kEqual,
  kPlusEqual,
  kMinusEqual,
  kStarEqual,
  kSlashEqual,
  kQuestion,
  kColon,
  kLeftParen,
  kRightParen,
  kSemicolon,
};

struct Token {
  TokenKind kind = TokenKind::kEnd;
  std::size_t offset = 0;  // byte offset of the token's first character
  // The characters of the token; for a string literal only the text between the quotes.
  std::string_view text;
  std::int64_t integer = 0;  // kInteger
  double real = 0.0;         // kReal and kBoolean (true is 1.0, as in BehaviorTree.CPP 4)
};

// 1-based column of a byte offset, as ScriptSyntaxError reports it.
int columnOf(std::size_t offset);

// How a token reads in an error message: "'+'", "string 'abc'", "end of script".
std::string describe(const Token& token);

// Reads tokens one at a time, so that a parser that gives up early (too deep, bad token) never
// scans the rest of a long input. Throws ScriptSyntaxError for a character or number the
// language does not have. The tokens view into code, which must outlive them.
class Lexer {
 public:
  explicit Lexer(std::string_view code) : code_(code) {}

  // The next token; kEnd, at the length of the code, once it is used up.
  Token next();

 private:
  [[nodiscard]] bool atEnd() const { return pos_ >= code_.size(); }
  // The character at pos_ + ahead, or '\0' past the end (no token starts with '\0').
  [[nodiscard]] char peek(std::size_t ahead = 0) const {
    return pos_ + ahead < code_.size() ? code_[pos_ + ahead] : '\0';
  }
  [[nodiscard]] bool numberIsGlued() const;
  [[nodiscard]] Token make(TokenKind kind, std::size_t start) const;
  [[noreturn]] void failMalformedNumber(std::size_t start);

  Token number();
  Token hexNumber(std::size_t start);
  Token string();
  Token identifier();
  Token punctuation();

  std::string_view code_;
  std::size_t pos_ = 0;
};

}  // namespace tactex::bt::detail
