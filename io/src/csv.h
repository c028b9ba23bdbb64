// io/src/csv.h — splitting CSV text into records as RFC 4180 writes them
// (private to io/; the weights CSV and the name map read through it).
#pragma once

#include <string>
#include <vector>

namespace morph::io_detail {

/// `s` with ASCII letters in lower case (header names are matched ignoring case).
std::string lowerAscii(std::string s);

/// One record: its fields and the line it starts on (1-based).
struct CsvRecord {
  std::vector<std::string> fields;
  size_t line = 0;
};

/// Reads records from `text` one after the other. Fields are separated by
/// commas, records by LF or CRLF; a UTF-8 byte order mark at the start is
/// skipped; blank lines (nothing but spaces) are no records. A field is
/// either unquoted — its spaces and tabs around it removed — or quoted
/// ("…", spaces allowed around the quotes): inside, "" is one quote, and
/// commas, CR and LF are the field's own. With `comments`, a line whose first
/// non-blank character is '#' is skipped like a blank line. The text must
/// outlive the reader.
class CsvReader {
 public:
  explicit CsvReader(const std::string& text, bool comments = false);
  /// The next record into *out: true, or false at the end of the text, or
  /// false with *error set ("LINE: what is wrong": a quoted field not
  /// closed, text after a closing quote, a quote inside an unquoted field).
  bool next(CsvRecord* out, std::string* error);
  /// The line the reader has reached (the last line read, 1-based).
  size_t line() const { return line_; }

 private:
  /// One field from pos_; false with *error set on a fault.
  bool field(std::string* out, std::string* error);
  const std::string& text_;
  bool comments_;
  size_t pos_ = 0;
  size_t line_ = 0;
};

}  // namespace morph::io_detail
