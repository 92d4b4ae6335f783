// A CSV row written to a stdio stream, its numbers formatted by std::to_chars: with a
// precision, the standard defines its text as printf's in the "C" locale ([charconv.to.chars]),
// so add() writes %.17g's bytes and add_fixed9() %.9f's, for far fewer instructions than
// glibc's printf (the state log's row: 0.2 M instructions a frame with fprintf). Buffered in
// blocks; what is left goes out when the row is destroyed. Checked against snprintf in
// tests/unit/csv_row_test.cpp.
#pragma once

#include <charconv>
#include <cstddef>
#include <cstdio>

namespace evtol {

class CsvRow {
 public:
  explicit CsvRow(std::FILE* f) : f_(f) {}
  CsvRow(const CsvRow&) = delete;
  CsvRow& operator=(const CsvRow&) = delete;
  ~CsvRow() { flush(); }

  // The row's first field.
  void first(unsigned long long v) { put(v); }
  // The next field, after a comma: %.17g, the integer as it is, %.9f.
  void add(double v) { put(v, std::chars_format::general, 17); }
  void add(int v) { put(v); }
  void add_fixed9(double v) { put(v, std::chars_format::fixed, 9); }
  void end_line() {
    make_room();
    buf_[used_++] = '\n';
    started_ = false;
  }

 private:
  // The most one field takes: %.17g 24 characters ("-2.2250738585072014e-308"), %.9f of a
  // time from a 64-bit nanosecond count 21, a 64-bit integer 20; with the comma.
  static constexpr std::size_t kRoom = 64;

  template <class... ToCharsArgs>  // the value, then to_chars' format and precision if any
  void put(ToCharsArgs... args) {
    make_room();
    if (started_) buf_[used_++] = ',';
    started_ = true;
    used_ = static_cast<std::size_t>(std::to_chars(buf_ + used_, buf_ + sizeof buf_, args...).ptr - buf_);
  }
  void make_room() {
    if (used_ + kRoom > sizeof buf_) flush();
  }
  void flush() {
    if (used_ > 0) std::fwrite(buf_, 1, used_, f_);
    used_ = 0;
  }

  std::FILE* f_;
  char buf_[4096];
  std::size_t used_ = 0;
  bool started_ = false;  // the row has a field (the next one takes a comma)
};

}  // namespace evtol
