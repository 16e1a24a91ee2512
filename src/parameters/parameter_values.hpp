#pragma once
// The values of a component's keys as read from a scenario: a number in SI, or one of the words
// the key accepts instead (ParameterKey::words). A component's factory builds it from these.
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>
#include <variant>

namespace wheelsoil {

// A value that the key's own range admits but that does not fit the component's other keys
// (e.g. a dilation angle above the friction angle): thrown by a component's factory, reported by
// the scenario reader with the file, the line and the key.
struct ParameterError : std::invalid_argument {
  ParameterError(std::string key_, std::string expected_, std::string found_)
      : std::invalid_argument(key_ + ": expected " + expected_ + ", found " + found_),
        key(std::move(key_)),
        expected(std::move(expected_)),
        found(std::move(found_)) {}
  std::string key, expected, found;
};

class ParameterValues {
 public:
  void set_number(const std::string& key, double value) { values_.insert_or_assign(key, value); }
  void set_word(const std::string& key, std::string word) {
    values_.insert_or_assign(key, std::move(word));
  }
  bool contains(const std::string& key) const { return values_.count(key) != 0; }
  // The number of `key`; throws std::invalid_argument when it is absent or a word.
  double number(const std::string& key) const;
  // Whether `key` holds the word `word`.
  bool is_word(const std::string& key, std::string_view word) const;
  // Every key with its value, by key.
  const std::map<std::string, std::variant<double, std::string>>& entries() const {
    return values_;
  }

 private:
  std::map<std::string, std::variant<double, std::string>> values_;
};

}  // namespace wheelsoil
