// A Pratt parser: each operator has a binding power, and an operand is parsed with the lowest
// power an operator must have to take it. The powers give the precedence, loosest first:
// assignment, ?:, ||, &&, comparisons, | ^, &, + - .., * /, unary.
#include "script_parser.hpp"

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "script_lexer.hpp"
#include "tactex/executive/errors.hpp"

namespace tactex::bt::detail {
namespace {

constexpr int kAssignPower = 2;
constexpr int kTernaryPower = 4;
constexpr int kComparisonPower = 10;
constexpr int kUnaryPower = 20;

// Deep enough for any script a person writes, shallow enough that neither parsing nor
// evaluation can exhaust a thread's stack on hostile input.
constexpr int kMaxNesting = 200;
constexpr int kMaxHeight = 256;

std::optional<AssignOp> assignOpOf(TokenKind kind) {
  switch (kind) {
    case TokenKind::kColonEqual:
      return AssignOp::kCreate;
    case TokenKind::kEqual:
      return AssignOp::kAssign;
    case TokenKind::kPlusEqual:
      return AssignOp::kAdd;
    case TokenKind::kMinusEqual:
      return AssignOp::kSubtract;
    case TokenKind::kStarEqual:
      return AssignOp::kMultiply;
    case TokenKind::kSlashEqual:
      return AssignOp::kDivide;
    default:
      return std::nullopt;
  }
}

std::optional<CompareOp> compareOpOf(TokenKind kind) {
  switch (kind) {
    case TokenKind::kEqualEqual:
      return CompareOp::kEqual;
    case TokenKind::kBangEqual:
      return CompareOp::kNotEqual;
    case TokenKind::kLess:
      return CompareOp::kLess;
    case TokenKind::kLessEqual:
      return CompareOp::kLessEqual;
    case TokenKind::kGreater:
      return CompareOp::kGreater;
    case TokenKind::kGreaterEqual:
      return CompareOp::kGreaterEqual;
    default:
      return std::nullopt;
  }
}

struct BinaryOperator {
  BinaryOp op;
  int power;
};

std::optional<BinaryOperator> binaryOperatorOf(TokenKind kind) {
  switch (kind) {
    case TokenKind::kOrOr:
      return BinaryOperator{BinaryOp::kLogicOr, 6};
    case TokenKind::kAndAnd:
      return BinaryOperator{BinaryOp::kLogicAnd, 8};
    case TokenKind::kPipe:
      return BinaryOperator{BinaryOp::kBitOr, 12};
    case TokenKind::kCaret:
      return BinaryOperator{BinaryOp::kBitXor, 12};
    case TokenKind::kAmpersand:
      return BinaryOperator{BinaryOp::kBitAnd, 14};
    case TokenKind::kPlus:
      return BinaryOperator{BinaryOp::kAdd, 16};
    case TokenKind::kMinus:
      return BinaryOperator{BinaryOp::kSubtract, 16};
    case TokenKind::kDotDot:
      return BinaryOperator{BinaryOp::kConcat, 16};
    case TokenKind::kStar:
      return BinaryOperator{BinaryOp::kMultiply, 18};
    case TokenKind::kSlash:
      return BinaryOperator{BinaryOp::kDivide, 18};
    default:
      return std::nullopt;
  }
}

std::optional<UnaryOp> unaryOpOf(TokenKind kind) {
  switch (kind) {
    case TokenKind::kMinus:
      return UnaryOp::kNegate;
    case TokenKind::kBang:
      return UnaryOp::kNot;
    case TokenKind::kTilde:
      return UnaryOp::kComplement;
    default:
      return std::nullopt;
  }
}

class Parser {
 public:
  // program owns the text that the tokens view into.
  explicit Parser(ScriptProgram& program)
      : lexer_(program.source()), current_(lexer_.next()), program_(program) {}

  void parseStatements() {
    if (peek().kind == TokenKind::kEnd) fail("empty script", peek());
    while (peek().kind != TokenKind::kEnd) {
      program_.addStatement(parseExpression(0));
      while (peek().kind == TokenKind::kSemicolon)
        advance();
    }
  }

 private:
  // Counts the recursion of parseExpression, which every kind of nesting goes through.
  class NestingGuard {
   public:
    explicit NestingGuard(Parser& parser) : parser_(parser) {
      if (++parser_.nesting_ > kMaxNesting) {
        parser_.fail("expression nested more than " + std::to_string(kMaxNesting) + " levels deep",
                     parser_.peek());
      }
    }
    NestingGuard(const NestingGuard&) = delete;
    NestingGuard& operator=(const NestingGuard&) = delete;
    ~NestingGuard() { --parser_.nesting_; }

   private:
    Parser& parser_;
  };

  [[nodiscard]] const Token& peek() const { return current_; }
  // Consumes the current token and returns it.
  Token advance() {
    Token token = current_;
    if (token.kind != TokenKind::kEnd) current_ = lexer_.next();
    return token;
  }

  [[noreturn]] void fail(const std::string& message, const Token& where) const {
    throw ScriptSyntaxError(message, columnOf(where.offset));
  }

  void expect(TokenKind kind, const char* what) {
    if (peek().kind != kind)
      fail(std::string("expected ") + what + ", got " + describe(peek()), peek());
    advance();
  }

  // Adds a node, refusing trees so tall that evaluating them could overflow the stack (a long
  // chain like 1+1+1+... grows the tree without nesting the parser).
  template <typename Node, typename... Args>
  const Expr* add(const Token& where, Args&&... args) {
    const Expr* node = program_.add<Node>(columnOf(where.offset), std::forward<Args>(args)...);
    if (node->height() > kMaxHeight) {
      fail(
          "expression too complex (more than " + std::to_string(kMaxHeight) + " nested operations)",
          where);
    }
    return node;
  }

  const Expr* parseExpression(int min_power) {
    NestingGuard guard(*this);
    const Expr* left = parseOperand();
    while (true) {
      const Token token = peek();
      if (auto assign = assignOpOf(token.kind); assign && min_power <= kAssignPower) {
        return parseAssignment(left, *assign);
      }
      if (token.kind == TokenKind::kQuestion && min_power <= kTernaryPower) {
        return parseTernary(left);
      }
      if (compareOpOf(token.kind) && min_power <= kComparisonPower) {
        left = parseComparisonChain(left);
        continue;
      }
      const auto binary = binaryOperatorOf(token.kind);
      if (!binary || binary->power < min_power) return left;
      advance();
      // power + 1: the right side takes only tighter operators, so equal ones associate left.
      const Expr* right = parseExpression(binary->power + 1);
      left = add<BinaryExpr>(token, binary->op, left, right);
    }
  }

  const Expr* parseOperand() {
    const Token token = advance();
    if (auto unary = unaryOpOf(token.kind)) {
      const Expr* operand = parseExpression(kUnaryPower);
      return add<UnaryExpr>(token, *unary, operand);
    }
    switch (token.kind) {
      case TokenKind::kLeftParen: {
        const Expr* inner = parseExpression(0);
        expect(TokenKind::kRightParen, "')'");
        return inner;
      }
      case TokenKind::kInteger:
        return add<LiteralExpr>(token, Value(token.integer));
      case TokenKind::kReal:
      case TokenKind::kBoolean:
        return add<LiteralExpr>(token, Value(token.real));
      case TokenKind::kString:
        return add<LiteralExpr>(token, Value(token.text));
      case TokenKind::kIdentifier:
        return add<NameExpr>(token, program_.variable(token.text));
      default:
        fail("expected operand, got " + describe(token), token);
    }
  }

  // The right side is a full expression, so a := b := 3 assigns both.
  const Expr* parseAssignment(const Expr* target, AssignOp op) {
    const Token token = advance();
    const auto* name = dynamic_cast<const NameExpr*>(target);
    if (name == nullptr) {
      fail(std::string("the left side of '") + symbolOf(op) + "' must be a variable name", token);
    }
    const Expr* value = parseExpression(0);
    return add<AssignExpr>(token, op, name->variable(), value);
  }

  // The then-branch is a full expression; the else-branch stops before assignments but takes
  // another ternary, so a ? b : c ? d : e nests to the right.
  const Expr* parseTernary(const Expr* condition) {
    const Token token = advance();
    const Expr* if_true = parseExpression(0);
    expect(TokenKind::kColon, "':' of the ternary ?:");
    const Expr* if_false = parseExpression(kTernaryPower);
    return add<TernaryExpr>(token, condition, if_true, if_false);
  }

  // 1 < a <= 5 is one node that checks both pairs.
  const Expr* parseComparisonChain(const Expr* first) {
    const Token first_op = peek();
    std::vector<const Expr*> operands{first};
    std::vector<CompareOp> ops;
    std::vector<int> op_columns;
    while (auto op = compareOpOf(peek().kind)) {
      op_columns.push_back(columnOf(advance().offset));
      ops.push_back(*op);
      operands.push_back(parseExpression(kComparisonPower + 1));
    }
    return add<ComparisonExpr>(first_op, std::move(operands), std::move(ops),
                               std::move(op_columns));
  }

  Lexer lexer_;
  Token current_;  // one token of lookahead is all the grammar needs
  ScriptProgram& program_;
  int nesting_ = 0;
};

}  // namespace

std::unique_ptr<ScriptProgram> parseScript(std::string_view code) {
  auto program = std::make_unique<ScriptProgram>(std::string(code));
  Parser(*program).parseStatements();
  return program;
}

}  // namespace tactex::bt::detail
