#include "cooker/skin/glsl_op_count.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <set>
#include <vector>

namespace glim::cook::skin {
namespace {

struct Token {
  enum Kind { Ident, Number, Symbol, End } kind = End;
  std::string text;
  int line = 0;
};

std::vector<Token> tokenize(const std::string& src) {
  std::vector<Token> out;
  int line = 1;
  for (size_t i = 0; i < src.size();) {
    const char c = src[i];
    if (c == '\n') { ++line; ++i; continue; }
    if (std::isspace(static_cast<unsigned char>(c))) { ++i; continue; }
    if (c == '/' && i + 1 < src.size() && src[i + 1] == '/') {
      while (i < src.size() && src[i] != '\n') ++i;
      continue;
    }
    Token t;
    t.line = line;
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      size_t j = i;
      while (j < src.size() && (std::isalnum(static_cast<unsigned char>(src[j])) || src[j] == '_')) ++j;
      t.kind = Token::Ident;
      t.text = src.substr(i, j - i);
      i = j;
    } else if (std::isdigit(static_cast<unsigned char>(c)) ||
               (c == '.' && i + 1 < src.size() && std::isdigit(static_cast<unsigned char>(src[i + 1])))) {
      size_t j = i;
      while (j < src.size() && (std::isdigit(static_cast<unsigned char>(src[j])) || src[j] == '.')) ++j;
      if (j < src.size() && (src[j] == 'e' || src[j] == 'E')) {
        ++j;
        if (j < src.size() && (src[j] == '+' || src[j] == '-')) ++j;
        while (j < src.size() && std::isdigit(static_cast<unsigned char>(src[j]))) ++j;
      }
      t.kind = Token::Number;
      t.text = src.substr(i, j - i);
      i = j;
    } else {
      t.kind = Token::Symbol;
      const std::string two = src.substr(i, 2);
      if (two == "+=" || two == "-=" || two == "*=" || two == "/=") {
        t.text = two;
        i += 2;
      } else {
        t.text = std::string(1, c);
        ++i;
      }
    }
    out.push_back(t);
  }
  Token end;
  end.line = line;
  out.push_back(end);
  return out;
}

struct Value {
  int width = 1;
  bool constant = false;
  bool product = false;  // an unfused multiply, available to fuse into a MAD
};

int typeWidth(const std::string& t) {
  if (t == "float") return 1;
  if (t == "vec2") return 2;
  if (t == "vec3") return 3;
  if (t == "vec4") return 4;
  return 0;
}

const std::set<std::string> kBuiltins = {"clamp", "mix", "min", "max", "abs", "sqrt",
                                         "inversesqrt", "exp", "exp2", "log", "log2", "pow",
                                         "dot", "normalize", "length", "step", "smoothstep",
                                         "fract", "floor", "sign"};

class Counter {
 public:
  Counter(std::vector<Token> tokens, std::string name) : t_(std::move(tokens)), name_(std::move(name)) {}

  Result<GlslOpCount> run() {
    while (peek().kind != Token::End) {
      if (!function()) return makeError(error_);
    }
    return count_;
  }

 private:
  const Token& peek() const { return t_[pos_]; }
  const Token& next() { return t_[pos_ < t_.size() - 1 ? pos_++ : pos_]; }
  bool fail(const std::string& what) {
    if (error_.empty()) error_ = name_ + ": line " + std::to_string(peek().line) + ": " + what;
    return false;
  }
  bool expect(const std::string& s) {
    if (peek().text != s || peek().kind == Token::End) return fail("expected '" + s + "', got '" + peek().text + "'");
    next();
    return true;
  }

  bool function() {
    const std::string ret = next().text;
    if (ret != "void" && typeWidth(ret) == 0) return fail("unsupported return type '" + ret + "'");
    if (next().kind != Token::Ident) return fail("expected a function name");
    if (!expect("(")) return false;
    vars_.clear();
    while (peek().text != ")") {
      if (peek().text == "in" || peek().text == "out" || peek().text == "inout") next();
      const int w = typeWidth(next().text);
      if (w == 0) return fail("unsupported parameter type");
      if (peek().kind != Token::Ident) return fail("expected a parameter name");
      vars_[next().text] = w;
      if (peek().text == ",") next();
      else if (peek().text != ")") return fail("expected ',' or ')'");
    }
    next();
    if (!expect("{")) return false;
    while (peek().text != "}") {
      if (peek().kind == Token::End) return fail("unterminated function body");
      if (!statement()) return false;
    }
    next();
    return true;
  }

  bool statement() {
    if (peek().text == "return") {
      next();
      Value v;
      return expression(v) && expect(";");
    }
    const int declared = typeWidth(peek().text);
    if (declared > 0) {
      next();
      if (peek().kind != Token::Ident) return fail("expected a variable name");
      const std::string var = next().text;
      Value v;
      if (!expect("=") || !expression(v) || !expect(";")) return false;
      vars_[var] = declared;
      return true;
    }
    Value lhs;
    if (!postfix(lhs)) return false;
    const std::string op = next().text;
    Value rhs;
    if (!expression(rhs) || !expect(";")) return false;
    if (op == "=") return true;
    if (op != "+=" && op != "-=" && op != "*=" && op != "/=") return fail("unsupported assignment '" + op + "'");
    lhs.constant = false;
    lhs.product = false;
    binary(op.substr(0, 1), lhs, rhs);
    return true;
  }

  bool expression(Value& v) {
    if (!term(v)) return false;
    while (peek().text == "+" || peek().text == "-") {
      const std::string op = next().text;
      Value r;
      if (!term(r)) return false;
      v = binary(op, v, r);
    }
    return true;
  }

  bool term(Value& v) {
    if (!unary(v)) return false;
    while (peek().text == "*" || peek().text == "/") {
      const std::string op = next().text;
      Value r;
      if (!unary(r)) return false;
      v = binary(op, v, r);
    }
    return true;
  }

  bool unary(Value& v) {
    if (peek().text == "-") {
      next();
      if (!unary(v)) return false;
      if (!v.constant) charge(v.width);
      v.product = false;
      return true;
    }
    return postfix(v);
  }

  bool postfix(Value& v) {
    if (!primary(v)) return false;
    while (peek().text == ".") {
      next();
      if (peek().kind != Token::Ident) return fail("expected a swizzle");
      v.width = int(next().text.size());
      v.product = false;
    }
    return true;
  }

  bool primary(Value& v) {
    const Token tok = next();
    if (tok.kind == Token::Number) {
      v = {1, true, false};
      return true;
    }
    if (tok.text == "(") {
      if (!expression(v)) return false;
      return expect(")");
    }
    if (tok.kind != Token::Ident) return fail("unexpected '" + tok.text + "'");
    if (peek().text == "(") {
      next();
      std::vector<Value> args;
      while (peek().text != ")") {
        Value a;
        if (!expression(a)) return false;
        args.push_back(a);
        if (peek().text == ",") next();
        else if (peek().text != ")") return fail("expected ',' or ')'");
      }
      next();
      return call(tok.text, args, v);
    }
    auto it = vars_.find(tok.text);
    if (it == vars_.end()) return fail("unknown variable '" + tok.text + "'");
    v = {it->second, false, false};
    return true;
  }

  bool call(const std::string& fn, const std::vector<Value>& args, Value& v) {
    bool allConstant = true;
    int width = 1;
    for (const Value& a : args) {
      allConstant = allConstant && a.constant;
      width = std::max(width, a.width);
    }
    if (const int w = typeWidth(fn); w > 0) {  // constructor: a register move
      v = {w, allConstant, false};
      return true;
    }
    if (!kBuiltins.count(fn)) return fail("unsupported function '" + fn + "'");
    if (!allConstant) {
      charge(width);
      ++count_.builtinCalls;
    }
    const bool scalarResult = fn == "dot" || fn == "length";
    v = {scalarResult ? 1 : width, allConstant, false};
    return true;
  }

  Value binary(const std::string& op, const Value& a, const Value& b) {
    const int width = std::max(a.width, b.width);
    if (a.constant && b.constant) return {width, true, false};
    if (op == "+" || op == "-") {
      // A multiply of the full result width feeding this add becomes one MAD.
      if ((a.product && a.width == width) || (b.product && b.width == width)) {
        ++count_.mads;
        return {width, false, false};
      }
      charge(width);
      return {width, false, false};
    }
    charge(width);
    if (op == "/") {
      ++count_.divisions;
      return {width, false, false};
    }
    return {width, false, true};
  }

  void charge(int width) {
    ++count_.instructions;
    count_.scalarOps += width;
  }

  std::vector<Token> t_;
  size_t pos_ = 0;
  std::string name_;
  std::string error_;
  std::map<std::string, int> vars_;
  GlslOpCount count_;
};

}  // namespace

Result<GlslOpCount> countGlslOps(const std::string& source, const std::string& name) {
  Counter counter(tokenize(source), name);
  return counter.run();
}

}  // namespace glim::cook::skin
