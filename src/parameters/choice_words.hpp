#pragma once
// The words of a choice key (solver.kinematics = "updated-lagrangian", wheel.motion = "towed"),
// each with the value it chooses, in one table: the reader takes the allowed words and the value
// from it, and the echo and the messages the word of a value, as models and laws are read through
// their registries.
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace wheelsoil {

template <class Value>
class ChoiceWords {
 public:
  struct Entry {
    const char* word;
    Value value;
  };
  ChoiceWords(std::initializer_list<Entry> entries) : entries_(entries) {}

  // The word of `value`; throws std::logic_error for a value the table lacks (a programming error).
  const char* word(Value value) const {
    for (const Entry& e : entries_)
      if (e.value == value) return e.word;
    throw std::logic_error("a choice without its word");
  }
  // The value of `word`; throws std::invalid_argument naming the words for one the table lacks.
  Value value(std::string_view word) const {
    for (const Entry& e : entries_)
      if (word == e.word) return e.value;
    std::string list;
    for (const Entry& e : entries_) list += (list.empty() ? "" : ", ") + std::string(e.word);
    throw std::invalid_argument("unknown word '" + std::string(word) + "' (expected one of " + list + ")");
  }
  std::vector<std::string> words() const {
    std::vector<std::string> w;
    for (const Entry& e : entries_) w.emplace_back(e.word);
    return w;
  }

 private:
  std::vector<Entry> entries_;
};

}  // namespace wheelsoil
