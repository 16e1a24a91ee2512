#include "app/number_options.hpp"

#include <charconv>
#include <cmath>
#include <string>

namespace wheelsoil::app {

namespace {

// The whole of `text` read as a T; false when it is not one (trailing characters included).
template <typename T>
bool read_whole(const std::string& text, T& value) {
  const char* end = text.data() + text.size();
  const auto [stop, error] = std::from_chars(text.data(), end, value);
  return error == std::errc() && stop == end;
}

}  // namespace

CLI::Validator positive_integer() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        long long v = 0;
        if (read_whole(text, v) && v >= 1) return "";
        return "expected a positive integer (1, 2, ...); found " +
               (text.empty() ? "nothing" : text);
      },
      "POSITIVE", "positive integer");
}

CLI::Validator positive_number() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double v = 0.0;
        if (read_whole(text, v) && std::isfinite(v) && v > 0.0) return "";
        return "expected a positive number (e.g. 20); found " + (text.empty() ? "nothing" : text);
      },
      "POSITIVE", "positive number");
}

}  // namespace wheelsoil::app
