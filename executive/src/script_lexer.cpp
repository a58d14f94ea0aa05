#include "script_lexer.hpp"

#include <charconv>
#include <climits>
#include <cstdio>
#include <system_error>

#include "tactex/executive/errors.hpp"

namespace tactex::bt::detail {
namespace {

// ASCII-only classification: std::isalpha and friends depend on the locale and are undefined
// for the negative chars that non-ASCII bytes become.
bool isDigit(char c) {
  return c >= '0' && c <= '9';
}
bool isHexDigit(char c) {
  return isDigit(c) || (c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F');
}
bool isLetter(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z');
}
bool isIdentifierStart(char c) {
  return isLetter(c) || c == '_' || c == '@';
}
bool isIdentifierChar(char c) {
  return isLetter(c) || isDigit(c) || c == '_';
}
bool isSpace(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}

struct OperatorSpelling {
  std::string_view text;
  TokenKind kind;
};

// Two-character operators come first so that ":=" is not read as ':' followed by '='.
constexpr OperatorSpelling kOperators[] = {
    {"..", TokenKind::kDotDot},       {"&&", TokenKind::kAndAnd},
    {"||", TokenKind::kOrOr},         {"==", TokenKind::kEqualEqual},
    {"!=", TokenKind::kBangEqual},    {"<=", TokenKind::kLessEqual},
    {">=", TokenKind::kGreaterEqual}, {":=", TokenKind::kColonEqual},
    {"+=", TokenKind::kPlusEqual},    {"-=", TokenKind::kMinusEqual},
    {"*=", TokenKind::kStarEqual},    {"/=", TokenKind::kSlashEqual},
    {"+", TokenKind::kPlus},          {"-", TokenKind::kMinus},
    {"*", TokenKind::kStar},          {"/", TokenKind::kSlash},
    {"&", TokenKind::kAmpersand},     {"|", TokenKind::kPipe},
    {"^", TokenKind::kCaret},         {"~", TokenKind::kTilde},
    {"!", TokenKind::kBang},          {"<", TokenKind::kLess},
    {">", TokenKind::kGreater},       {"=", TokenKind::kEqual},
    {"?", TokenKind::kQuestion},      {":", TokenKind::kColon},
    {"(", TokenKind::kLeftParen},     {")", TokenKind::kRightParen},
    {";", TokenKind::kSemicolon},
};

std::string describeCharacter(char c) {
  const auto byte = static_cast<unsigned char>(c);
  if (byte >= 0x20 && byte < 0x7f) return std::string("'") + c + "'";
  char hex[8];
  std::snprintf(hex, sizeof(hex), "0x%02x", byte);
  return std::string("byte ") + hex;
}

[[noreturn]] void fail(const std::string& message, std::size_t offset) {
  throw ScriptSyntaxError(message, columnOf(offset));
}

}  // namespace

int columnOf(std::size_t offset) {
  return offset >= static_cast<std::size_t>(INT_MAX) ? INT_MAX : static_cast<int>(offset) + 1;
}

std::string describe(const Token& token) {
  switch (token.kind) {
    case TokenKind::kEnd:
      return "end of script";
    case TokenKind::kString:
      return "string '" + std::string(token.text) + "'";
    default:
      return "'" + std::string(token.text) + "'";
  }
}

Token Lexer::next() {
  while (!atEnd() && isSpace(code_[pos_]))
    ++pos_;
  if (atEnd()) {
    Token end;
    end.offset = code_.size();
    return end;
  }
  const char c = peek();
  if (isDigit(c)) return number();
  if (c == '\'') return string();
  if (isIdentifierStart(c)) return identifier();
  return punctuation();
}

Token Lexer::make(TokenKind kind, std::size_t start) const {
  Token token;
  token.kind = kind;
  token.offset = start;
  token.text = code_.substr(start, pos_ - start);
  return token;
}

// A number glued to letters, a dot or '@' ("3foo", "65.", "0x1g", "1.2.3"): report the whole
// run so the message shows what was written.
void Lexer::failMalformedNumber(std::size_t start) {
  while (!atEnd() && (isIdentifierChar(peek()) || peek() == '.' || peek() == '@'))
    ++pos_;
  fail("malformed number '" + std::string(code_.substr(start, pos_ - start)) + "'", start);
}

// True when the character after a number would make it malformed. ".." is allowed because it
// is the concatenation operator ("65..'x'").
bool Lexer::numberIsGlued() const {
  if (isIdentifierStart(peek())) return true;
  return peek() == '.' && peek(1) != '.';
}

Token Lexer::number() {
  const std::size_t start = pos_;
  if (peek() == '0' && (peek(1) == 'x' || peek(1) == 'X')) return hexNumber(start);
  while (isDigit(peek()))
    ++pos_;
  bool is_real = false;
  if (peek() == '.' && peek(1) != '.') {
    ++pos_;
    if (!isDigit(peek())) failMalformedNumber(start);
    while (isDigit(peek()))
      ++pos_;
    is_real = true;
  }
  if (peek() == 'e' || peek() == 'E') {
    ++pos_;
    if (peek() == '+' || peek() == '-') ++pos_;
    if (!isDigit(peek())) failMalformedNumber(start);
    while (isDigit(peek()))
      ++pos_;
    is_real = true;
  }
  if (numberIsGlued()) failMalformedNumber(start);
  Token token = make(is_real ? TokenKind::kReal : TokenKind::kInteger, start);
  const char* first = token.text.data();
  const char* last = first + token.text.size();
  const std::errc error = is_real ? std::from_chars(first, last, token.real).ec
                                  : std::from_chars(first, last, token.integer).ec;
  if (error != std::errc()) fail("number '" + std::string(token.text) + "' is out of range", start);
  return token;
}

Token Lexer::hexNumber(std::size_t start) {
  pos_ += 2;  // "0x"
  const std::size_t digits = pos_;
  while (isHexDigit(peek()))
    ++pos_;
  if (pos_ == digits || numberIsGlued()) failMalformedNumber(start);
  Token token = make(TokenKind::kInteger, start);
  const char* last = code_.data() + pos_;
  if (std::from_chars(code_.data() + digits, last, token.integer, 16).ec != std::errc()) {
    fail("number '" + std::string(token.text) + "' does not fit in 64 bits", start);
  }
  return token;
}

// 'text': no escapes, everything up to the next quote is taken verbatim.
Token Lexer::string() {
  const std::size_t start = pos_;
  const std::size_t close = code_.find('\'', start + 1);
  if (close == std::string_view::npos) fail("unterminated string", start);
  pos_ = close + 1;
  Token token = make(TokenKind::kString, start);
  token.text = code_.substr(start + 1, close - start - 1);
  return token;
}

Token Lexer::identifier() {
  const std::size_t start = pos_;
  ++pos_;  // the first character may be '@' (root blackboard), the others may not
  while (isIdentifierChar(peek()))
    ++pos_;
  Token token = make(TokenKind::kIdentifier, start);
  if (token.text == "@") fail("'@' must be followed by a name", start);
  if (token.text == "true" || token.text == "false") {
    token.kind = TokenKind::kBoolean;
    token.real = token.text == "true" ? 1.0 : 0.0;
  }
  return token;
}

Token Lexer::punctuation() {
  const std::size_t start = pos_;
  const std::string_view rest = code_.substr(pos_);
  for (const OperatorSpelling& spelling : kOperators) {
    if (rest.substr(0, spelling.text.size()) == spelling.text) {
      pos_ += spelling.text.size();
      return make(spelling.kind, start);
    }
  }
  std::string message = "invalid character " + describeCharacter(peek());
  if (peek() == '"') message += " (strings use single quotes)";
  fail(message, start);
}

}  // namespace tactex::bt::detail
