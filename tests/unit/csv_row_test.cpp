// CsvRow's text against glibc's printf (%.17g, %.9f, %d, %llu): byte for byte, over
// special values, boundaries and a million random bit patterns.
#include "sim_core/sim/csv_row.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace evtol {
namespace {

std::string csv_printf_text(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

// What CsvRow writes for `fields` (each through `add`), read back from a memory stream.
template <class Add>
std::string csv_row_text(std::size_t fields, Add add) {
  char* data = nullptr;
  std::size_t size = 0;
  std::FILE* f = open_memstream(&data, &size);
  {
    CsvRow row(f);
    for (std::size_t i = 0; i < fields; ++i) add(row, i);
    row.end_line();
  }
  std::fclose(f);
  std::string text(data, size);
  std::free(data);
  return text;
}

std::vector<double> csv_special_values() {
  using L = std::numeric_limits<double>;
  return {0.0,          -0.0,           1.0,          -1.0,       0.1,           1e-5,        1e-4,  123456789012345678.0,
          1e16,         1e17,           9.999999999999999e16,   L::max(),      -L::max(),   L::min(), L::denorm_min(),
          -L::denorm_min(), 2.2250738585072009e-308, L::infinity(), -L::infinity(), L::quiet_NaN(),
          -L::quiet_NaN(), L::epsilon(), 0.5,          1.0 / 3.0,  -2.0 / 3.0,    100.0,       1e21,  1e22,  4.35,
          0.020000000000000001, 481.00000000000006};
}

TEST(CsvRow, WritesPrintfsG17BytesForSpecialAndRandomValues) {
  std::vector<double> values = csv_special_values();
  std::mt19937_64 bits(20261218);
  std::uniform_real_distribution<double> moderate(-1e4, 1e4);
  for (int i = 0; i < 1000000; ++i) values.push_back(std::bit_cast<double>(bits()));
  for (int i = 0; i < 100000; ++i) values.push_back(moderate(bits));
  std::string expected;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i > 0) expected += ',';
    expected += csv_printf_text("%.17g", values[i]);
  }
  expected += "\n";
  // One row of them all: the row's blocks go out as it fills (4096-byte buffer).
  EXPECT_EQ(csv_row_text(values.size(), [&](CsvRow& r, std::size_t i) { r.add(values[i]); }), expected);
}

TEST(CsvRow, WritesPrintfsFixed9BytesForTimes) {
  std::vector<double> times = {0.0, 0.02, 0.005, 481.0, 1e-9, 0.123456789, 0.1234567895, 9.223372036854775807e9};
  for (std::int64_t ns = 0; ns < 100000000; ns += 5000000 + 7) times.push_back(static_cast<double>(ns) * 1e-9);
  std::string expected;
  expected += "7";
  for (double t : times) {
    expected += ',';
    expected += csv_printf_text("%.9f", t);
  }
  expected += "\n";
  const std::string got = csv_row_text(times.size() + 1, [&](CsvRow& r, std::size_t i) {
    if (i == 0) {
      r.first(7ull);
    } else {
      r.add_fixed9(times[i - 1]);
    }
  });
  EXPECT_EQ(got, expected);
}

TEST(CsvRow, IntegersAndSeveralRows) {
  char* data = nullptr;
  std::size_t size = 0;
  std::FILE* f = open_memstream(&data, &size);
  {
    CsvRow row(f);
    row.first(18446744073709551615ull);
    row.add(-2147483647 - 1);
    row.add(1);
    row.end_line();
    row.first(0ull);
    row.add(0.5);
    row.end_line();
  }
  std::fclose(f);
  EXPECT_EQ(std::string(data, size), "18446744073709551615,-2147483648,1\n0,0.5\n");
  std::free(data);
}

}  // namespace
}  // namespace evtol
