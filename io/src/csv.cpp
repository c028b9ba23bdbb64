// RFC 4180 records from CSV text (io/src/csv.h).
#include "csv.h"

#include <algorithm>

namespace morph::io_detail {
namespace {

bool isSpace(char c) { return c == ' ' || c == '\t'; }

}  // namespace

std::string lowerAscii(std::string s) {
  for (char& c : s)
    if (c >= 'A' && c <= 'Z') c = char(c - 'A' + 'a');
  return s;
}

CsvReader::CsvReader(const std::string& text, bool comments) : text_(text), comments_(comments) {
  if (text_.compare(0, 3, "\xEF\xBB\xBF") == 0) pos_ = 3;  // a UTF-8 byte order mark, as spreadsheets write
}

bool CsvReader::field(std::string* out, std::string* error) {
  const size_t n = text_.size();
  while (pos_ < n && isSpace(text_[pos_])) ++pos_;
  out->clear();
  if (pos_ < n && text_[pos_] == '"') {
    const size_t opened = line_;
    for (++pos_;; ++pos_) {
      if (pos_ >= n) {
        *error = std::to_string(opened) + ": a quoted field is not closed";
        return false;
      }
      const char c = text_[pos_];
      if (c == '"') {
        if (pos_ + 1 < n && text_[pos_ + 1] == '"') {
          out->push_back('"');
          ++pos_;
          continue;
        }
        ++pos_;
        break;
      }
      if (c == '\n') ++line_;
      out->push_back(c);
    }
    while (pos_ < n && (isSpace(text_[pos_]) || text_[pos_] == '\r')) ++pos_;
    if (pos_ < n && text_[pos_] != ',' && text_[pos_] != '\n') {
      *error = std::to_string(line_) + ": text after a closing quote";
      return false;
    }
    return true;
  }
  const size_t start = pos_;
  while (pos_ < n && text_[pos_] != ',' && text_[pos_] != '\n') {
    if (text_[pos_] == '"') {
      *error = std::to_string(line_) + ": a quote inside an unquoted field (quote the whole field, \"\" for a quote)";
      return false;
    }
    ++pos_;
  }
  size_t end = pos_;
  while (end > start && (isSpace(text_[end - 1]) || text_[end - 1] == '\r')) --end;
  out->assign(text_, start, end - start);
  return true;
}

bool CsvReader::next(CsvRecord* out, std::string* error) {
  error->clear();
  const size_t n = text_.size();
  for (;;) {  // skip blank lines (and comments)
    if (pos_ >= n) return false;
    size_t p = pos_;
    while (p < n && (isSpace(text_[p]) || text_[p] == '\r')) ++p;
    if (comments_ && p < n && text_[p] == '#') p = std::min(text_.find('\n', p), n);
    if (p < n && text_[p] != '\n') break;
    ++line_;
    pos_ = p + 1;
  }
  ++line_;
  out->line = line_;
  out->fields.clear();
  for (;;) {
    std::string f;
    if (!field(&f, error)) return false;
    out->fields.push_back(std::move(f));
    if (pos_ >= n) return true;
    if (text_[pos_++] == '\n') return true;  // else a comma: the next field
  }
}

}  // namespace morph::io_detail
