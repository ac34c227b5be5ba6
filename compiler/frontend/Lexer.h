// Splits scene text into tokens, on demand, with a few tokens of lookahead.
#pragma once

#include "compiler/frontend/Diagnostics.h"
#include "compiler/frontend/Token.h"

#include <deque>

namespace imagin {

class Lexer {
public:
  // Lexes the whole file.
  Lexer(const SourceManager &sources, FileId file, Diagnostics &diags);
  // Lexes only the bytes [begin, end) of the file (the inside of a function string),
  // so that positions still point into the file.
  Lexer(const SourceManager &sources, FileId file, uint32_t begin, uint32_t end, Diagnostics &diags);

  // The token `ahead` tokens after the current one (0: the current one).
  const Token &peek(size_t ahead = 0);
  Token next();
  FileId file() const { return file_; }

private:
  Token lexOne();
  void skipSpaceAndComments();
  Token lexNumber(uint32_t start);
  Token lexString(uint32_t start);
  Token make(TokenKind kind, uint32_t start, uint32_t end);
  SourceRange rangeOf(uint32_t start, uint32_t end);
  void reportInvalidBytes(uint32_t start);

  const SourceManager &sources_;
  FileId file_;
  Diagnostics &diags_;
  std::string_view text_;   // the whole file
  uint32_t pos_;
  uint32_t end_;
  // The line of the last position located (an index into the file's line
  // starts): tokens come in order, so the next one is on it or a few lines on.
  size_t line_ = 0;
  std::deque<Token> ahead_;
};

} // namespace imagin
