// The lexer: comments, numbers (with fractional exponents), strings, names,
// punctuation and #import. Bytes that start no token are reported once per run.
#include "compiler/frontend/Lexer.h"

#include <charconv>
#include <cmath>
#include <string>

namespace imagin {

namespace {

bool isDigit(char c) { return c >= '0' && c <= '9'; }
bool isIdentStart(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
bool isIdentChar(char c) { return isIdentStart(c) || isDigit(c); }
bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }

// Whether a byte can begin some token (or whitespace, or a comment).
bool startsSomething(char c) {
  if (isSpace(c) || isIdentStart(c) || isDigit(c)) return true;
  switch (c) {
  case '"': case '#': case '(': case ')': case '[': case ']': case '{': case '}':
  case ',': case '?': case ':': case '+': case '-': case '*': case '/': case '^':
  case '%': case '<': case '>': case '=': case '&': case '|': case '!': case '.':
    return true;
  default:
    return false;
  }
}

// The order of magnitude of a decimal mantissa written as digits[.digits]
// times 10^exponent, for telling overflow from underflow.
long orderOfMagnitude(std::string_view mantissa, double exponent) {
  size_t dot = mantissa.find('.');
  std::string_view intPart = mantissa.substr(0, dot);
  std::string_view fracPart = dot == std::string_view::npos ? std::string_view{} : mantissa.substr(dot + 1);
  size_t firstNonZero = intPart.find_first_not_of('0');
  long order;
  if (firstNonZero != std::string_view::npos) {
    order = static_cast<long>(intPart.size() - firstNonZero) - 1;
  } else {
    size_t f = fracPart.find_first_not_of('0');
    if (f == std::string_view::npos) return -100000;   // zero
    order = -static_cast<long>(f) - 1;
  }
  if (exponent > 1e6) return 100000;
  if (exponent < -1e6) return -100000;
  return order + static_cast<long>(std::floor(exponent));
}

} // namespace

std::string_view tokenKindName(TokenKind kind) {
  switch (kind) {
  case TokenKind::End: return "end of file";
  case TokenKind::Identifier: return "a name";
  case TokenKind::Number: return "a number";
  case TokenKind::String: return "a string";
  case TokenKind::Import: return "'#import'";
  case TokenKind::LParen: return "'('";
  case TokenKind::RParen: return "')'";
  case TokenKind::LBracket: return "'['";
  case TokenKind::RBracket: return "']'";
  case TokenKind::LBrace: return "'{'";
  case TokenKind::RBrace: return "'}'";
  case TokenKind::Comma: return "','";
  case TokenKind::Question: return "'?'";
  case TokenKind::Colon: return "':'";
  case TokenKind::Plus: return "'+'";
  case TokenKind::Minus: return "'-'";
  case TokenKind::Star: return "'*'";
  case TokenKind::Slash: return "'/'";
  case TokenKind::Caret: return "'^'";
  case TokenKind::Percent: return "'%'";
  case TokenKind::Less: return "'<'";
  case TokenKind::Greater: return "'>'";
  case TokenKind::LessEqual: return "'<='";
  case TokenKind::GreaterEqual: return "'>='";
  case TokenKind::NotEqual: return "'!='";
  case TokenKind::Equal: return "'='";
  case TokenKind::Amp: return "'&'";
  case TokenKind::Pipe: return "'|'";
  case TokenKind::Bang: return "'!'";
  }
  return "a token";
}

Lexer::Lexer(const SourceManager &sources, FileId file, Diagnostics &diags)
    : Lexer(sources, file, 0, static_cast<uint32_t>(sources.file(file).text.size()), diags) {}

Lexer::Lexer(const SourceManager &sources, FileId file, uint32_t begin, uint32_t end, Diagnostics &diags)
    : sources_(sources), file_(file), diags_(diags), text_(sources.file(file).text), pos_(begin),
      end_(end) {}

const Token &Lexer::peek(size_t ahead) {
  while (ahead_.size() <= ahead) ahead_.push_back(lexOne());
  return ahead_[ahead];
}

Token Lexer::next() {
  peek();
  Token t = ahead_.front();
  ahead_.pop_front();
  return t;
}

// From the line of the last position located: SourceManager::locate's binary
// search over the file's lines for each end of each token was a tenth of a
// front end's time on a file of 650 declarations.
SourceRange Lexer::rangeOf(uint32_t start, uint32_t end) {
  return {sources_.locate(file_, start, line_), sources_.locate(file_, end, line_)};
}

Token Lexer::make(TokenKind kind, uint32_t start, uint32_t end) {
  Token t;
  t.kind = kind;
  t.range = rangeOf(start, end);
  t.text = text_.substr(start, end - start);
  return t;
}

void Lexer::skipSpaceAndComments() {
  while (pos_ < end_) {
    char c = text_[pos_];
    if (isSpace(c)) {
      ++pos_;
    } else if (c == '/' && pos_ + 1 < end_ && text_[pos_ + 1] == '/') {
      while (pos_ < end_ && text_[pos_] != '\n') ++pos_;
    } else if (c == '/' && pos_ + 1 < end_ && text_[pos_ + 1] == '*') {
      uint32_t start = pos_;
      pos_ += 2;
      // Comments do not nest: the first "*/" ends this one.
      while (pos_ + 1 < end_ && !(text_[pos_] == '*' && text_[pos_ + 1] == '/')) ++pos_;
      if (pos_ + 1 >= end_) {
        pos_ = end_;
        diags_.error(rangeOf(start, start + 2), "unterminated comment: '/*' has no matching '*/'");
        return;
      }
      pos_ += 2;
    } else {
      return;
    }
  }
}

void Lexer::reportInvalidBytes(uint32_t start) {
  uint32_t end = start;
  while (end < end_ && !startsSomething(text_[end])) ++end;
  pos_ = end;
  std::string message;
  unsigned char first = static_cast<unsigned char>(text_[start]);
  if (end - start == 1 && first >= 0x21 && first < 0x7F) {
    message = "invalid character '";
    message += static_cast<char>(first);
    message += "'";
  } else {
    static const char hex[] = "0123456789ABCDEF";
    message = end - start == 1 ? "invalid byte" : "invalid bytes";
    for (uint32_t i = start; i < end && i < start + 4; ++i) {
      unsigned char b = static_cast<unsigned char>(text_[i]);
      message += " 0x";
      message += hex[b >> 4];
      message += hex[b & 15];
    }
    if (end - start > 4) message += " … (" + std::to_string(end - start) + " bytes)";
    if (first >= 0x80) message += ": only ASCII is allowed outside strings and comments";
  }
  diags_.error(rangeOf(start, end), message);
}

Token Lexer::lexNumber(uint32_t start) {
  uint32_t p = start;
  while (p < end_ && isDigit(text_[p])) ++p;
  if (p < end_ && text_[p] == '.') {
    ++p;
    while (p < end_ && isDigit(text_[p])) ++p;
  }
  uint32_t mantissaEnd = p;
  // An exponent: e or E, an optional sign, then digits with an optional
  // fraction (0.25e-1.2). Without a digit after it, the 'e' is not part of the number.
  uint32_t expStart = 0, expEnd = 0;
  bool fractionalExponent = false;
  if (p < end_ && (text_[p] == 'e' || text_[p] == 'E')) {
    uint32_t q = p + 1;
    if (q < end_ && (text_[q] == '+' || text_[q] == '-')) ++q;
    bool digits = q < end_ && isDigit(text_[q]);
    bool dotDigit = q + 1 < end_ && text_[q] == '.' && isDigit(text_[q + 1]);
    if (digits || dotDigit) {
      expStart = p + 1;
      while (q < end_ && isDigit(text_[q])) ++q;
      if (q + 1 < end_ && text_[q] == '.' && isDigit(text_[q + 1])) {
        fractionalExponent = true;
        ++q;
        while (q < end_ && isDigit(text_[q])) ++q;
      }
      expEnd = q;
      p = q;
    }
  }
  Token t = make(TokenKind::Number, start, p);
  std::string_view mantissa = text_.substr(start, mantissaEnd - start);
  double exponent = 0;
  if (expEnd > expStart) {
    std::string_view e = text_.substr(expStart, expEnd - expStart);
    if (!e.empty() && e[0] == '+') e.remove_prefix(1);
    if (e.size() >= 2 && e[0] == '-' && e[1] == '.') {
      exponent = -std::strtod(std::string(e.substr(1)).c_str(), nullptr);   // from_chars wants a digit
    } else if (!e.empty() && e[0] == '.') {
      exponent = std::strtod(std::string(e).c_str(), nullptr);
    } else {
      auto r = std::from_chars(e.data(), e.data() + e.size(), exponent);
      if (r.ec == std::errc::result_out_of_range) exponent = e[0] == '-' ? -1e9 : 1e9;
    }
  }
  double value = 0;
  bool ok = true;
  if (!fractionalExponent) {
    // The whole spelling at once: correctly rounded.
    std::string_view all = t.text;
    auto r = std::from_chars(all.data(), all.data() + all.size(), value);
    if (r.ec == std::errc::result_out_of_range) {
      if (orderOfMagnitude(mantissa, exponent) > 0) ok = false;
      else value = 0;   // underflow: as close to zero as a double gets
    } else if (r.ec != std::errc() || r.ptr != all.data() + all.size()) {
      // "5." and ".5" are fine for from_chars; anything else here is a bug,
      // but fall back to the slower path rather than trust it.
      value = std::strtod(std::string(all).c_str(), nullptr);
    }
  } else {
    double m = 0;
    auto r = std::from_chars(mantissa.data(), mantissa.data() + mantissa.size(), m);
    if (r.ec == std::errc::result_out_of_range) {
      m = orderOfMagnitude(mantissa, 0) > 0 ? HUGE_VAL : 0;
    }
    value = m == 0 ? 0 : m * std::pow(10.0, exponent);
    if (!std::isfinite(value)) ok = false;
  }
  if (!ok || !std::isfinite(value)) {
    diags_.error(t.range, "number out of range (numbers lie between -1.7e308 and 1.7e308)");
    value = 0;
  }
  t.number = value;
  return t;
}

Token Lexer::lexString(uint32_t start) {
  uint32_t p = start + 1;
  while (p < end_ && text_[p] != '"') ++p;
  if (p >= end_) {
    diags_.error(rangeOf(start, start + 1), "unterminated string: '\"' has no closing '\"'");
    Token t = make(TokenKind::String, start, end_);
    t.text = text_.substr(start + 1, end_ - start - 1);
    return t;
  }
  Token t = make(TokenKind::String, start, p + 1);
  t.text = text_.substr(start + 1, p - start - 1);
  return t;
}

Token Lexer::lexOne() {
  for (;;) {
    skipSpaceAndComments();
    if (pos_ >= end_ || diags_.tooManyErrors()) {
      pos_ = end_;
      return make(TokenKind::End, end_, end_);
    }
    uint32_t start = pos_;
    char c = text_[pos_];
    if (isIdentStart(c)) {
      while (pos_ < end_ && isIdentChar(text_[pos_])) ++pos_;
      return make(TokenKind::Identifier, start, pos_);
    }
    if (isDigit(c) || (c == '.' && pos_ + 1 < end_ && isDigit(text_[pos_ + 1]))) {
      Token t = lexNumber(start);
      pos_ = start + static_cast<uint32_t>(t.text.size());
      return t;
    }
    if (c == '"') {
      Token t = lexString(start);
      pos_ = start + static_cast<uint32_t>(t.text.size()) + 1;
      if (pos_ < end_ && text_[pos_] == '"') ++pos_;   // the closing quote
      return t;
    }
    auto one = [&](TokenKind k) {
      pos_ = start + 1;
      return make(k, start, pos_);
    };
    auto two = [&](TokenKind k) {
      pos_ = start + 2;
      return make(k, start, pos_);
    };
    char d = pos_ + 1 < end_ ? text_[pos_ + 1] : '\0';
    switch (c) {
    case '(': return one(TokenKind::LParen);
    case ')': return one(TokenKind::RParen);
    case '[': return one(TokenKind::LBracket);
    case ']': return one(TokenKind::RBracket);
    case '{': return one(TokenKind::LBrace);
    case '}': return one(TokenKind::RBrace);
    case ',': return one(TokenKind::Comma);
    case '?': return one(TokenKind::Question);
    case ':': return one(TokenKind::Colon);
    case '+': return one(TokenKind::Plus);
    case '-': return one(TokenKind::Minus);
    case '*': return one(TokenKind::Star);
    case '/': return one(TokenKind::Slash);
    case '^': return one(TokenKind::Caret);
    case '%': return one(TokenKind::Percent);
    case '&': return one(TokenKind::Amp);
    case '|': return one(TokenKind::Pipe);
    case '=': return one(TokenKind::Equal);
    case '<': return d == '=' ? two(TokenKind::LessEqual) : one(TokenKind::Less);
    case '>': return d == '=' ? two(TokenKind::GreaterEqual) : one(TokenKind::Greater);
    case '!': return d == '=' ? two(TokenKind::NotEqual) : one(TokenKind::Bang);
    case '#': {
      uint32_t p = pos_ + 1;
      while (p < end_ && isIdentChar(text_[p])) ++p;
      std::string_view word = text_.substr(pos_ + 1, p - pos_ - 1);
      pos_ = p;
      if (word == "import") return make(TokenKind::Import, start, p);
      diags_.error(rangeOf(start, p), word.empty() ? std::string("expected 'import' after '#'")
                                                   : "unknown directive '#" + std::string(word) +
                                                         "' (the only one is '#import')");
      continue;
    }
    case '.':
      // A '.' not followed by a digit starts nothing.
      pos_ = start + 1;
      diags_.error(rangeOf(start, pos_), "invalid character '.'");
      continue;
    default:
      reportInvalidBytes(start);
      continue;
    }
  }
}

} // namespace imagin
