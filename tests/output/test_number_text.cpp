// Numbers as text (output/number_text.hpp): append_number gives the characters of printf's "%.9g"
// (and "%.17g", "%d") for every double: the csv files of a run are byte for byte those that
// fprintf wrote. The standard specifies std::to_chars with a precision as printf's conversion in
// the "C" locale; this checks the library at hand does what it says, over the special values and
// 200 000 doubles of random bit patterns (every exponent, subnormals included).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "output/number_text.hpp"

namespace wheelsoil {
namespace {

std::string printf_text(double v, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, v);
  return buffer;
}

std::string number_text(double v, int digits) {
  std::string out;
  append_number(out, v, digits);
  return out;
}

TEST(NumberText, DoublesAreTheTextOfPrintf) {
  using limits = std::numeric_limits<double>;
  std::vector<double> values = {0.0,
                                -0.0,
                                1.0,
                                -1.0,
                                0.1,
                                1.0 / 3.0,
                                2.5e-7,
                                123456789.0,
                                1234567890.0,
                                1e21,
                                1e-5,
                                0.0001,
                                999999999.5,
                                0.5,
                                limits::max(),
                                limits::min(),
                                limits::denorm_min(),
                                limits::infinity(),
                                -limits::infinity(),
                                limits::quiet_NaN(),
                                -limits::quiet_NaN()};
  std::mt19937_64 bits(20261222);
  for (int k = 0; k < 200'000; ++k) {
    const std::uint64_t b = bits();
    double v;
    std::memcpy(&v, &b, sizeof v);
    values.push_back(v);
  }
  int failures = 0;
  for (double v : values)
    for (int digits : {9, 17})
      if (number_text(v, digits) != printf_text(v, digits) && ++failures <= 10)
        ADD_FAILURE() << "%." << digits << "g of " << printf_text(v, 17) << ": printf "
                      << printf_text(v, digits) << ", append_number " << number_text(v, digits);
  EXPECT_EQ(failures, 0);
}

TEST(NumberText, IntegersAreTheTextOfPrintf) {
  for (long long v :
       {0LL, 1LL, -1LL, 42LL, -2147483648LL, 2147483647LL, std::numeric_limits<long long>::min(),
        std::numeric_limits<long long>::max()}) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%lld", v);
    std::string out;
    append_number(out, v);
    EXPECT_EQ(out, buffer);
  }
}

}  // namespace
}  // namespace wheelsoil
