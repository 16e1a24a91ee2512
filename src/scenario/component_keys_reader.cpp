#include "scenario/component_keys_reader.hpp"

#include <algorithm>
#include <stdexcept>

namespace wheelsoil {

namespace {

bool is_quantity(const std::string& text) {
  try {
    parse_quantity(text);
    return true;
  } catch (const std::invalid_argument&) {
    return false;
  }
}

// A string that is neither a quantity nor a word of the key: name the words, with a hint.
[[noreturn]] void fail_word(const TableReader& reader, const ParameterKey& key,
                            const std::string& found) {
  std::string words, hint;
  for (const std::string& w : key.words) {
    words += (words.empty() ? "\"" : ", \"") + w + "\"";
    if (edit_distance(w, found) <= 2) hint = " (did you mean \"" + w + "\"?)";
  }
  reader.fail(key.name,
              dimension_name(key.dimension) + " (a number, or a string with a unit) or " + words,
              "\"" + found + "\"" + hint);
}

// One key: a word of the key's list (taken as written), or a quantity.
void read_key(TableReader& reader, const ParameterKey& key, ParameterValues& out) {
  if (key.words_only) {
    out.set_word(key.name, reader.word(key.name, key.default_word, key.words));
    return;
  }
  if (!key.words.empty() && reader.has(key.name)) {
    const std::string word = reader.optional_string_if(key.name);
    if (std::find(key.words.begin(), key.words.end(), word) != key.words.end()) {
      reader.mark_known(key.name);
      reader.echo_value(key.name, word);
      out.set_word(key.name, word);
      return;
    }
    if (!word.empty() && !is_quantity(word)) fail_word(reader, key, word);
  }
  if (!key.default_word.empty() && !reader.has(key.name)) {
    reader.echo_value(key.name, key.default_word);
    out.set_word(key.name, key.default_word);
    return;
  }
  out.set_number(key.name, reader.quantity(key.name, key.dimension, key.fallback, key.range,
                                           key.plain_unit, key.plain_factor));
}

// `key = "x" or "y"` for the components of `all` that read `key`.
std::string components_reading(const std::string& selector, const std::string& key,
                               const std::vector<const ComponentInfo*>& all) {
  std::string list;
  for (const ComponentInfo* c : all)
    if (c->find_key(key)) list += (list.empty() ? "" : " or ") + ("\"" + c->name + "\"");
  return selector + " = " + list;
}

}  // namespace

ParameterValues read_component_keys(TableReader& reader, const std::string& selector,
                                    const ComponentInfo& chosen,
                                    const std::vector<const ComponentInfo*>& all) {
  ParameterValues values;
  for (const ParameterKey& key : chosen.keys) read_key(reader, key, values);
  for (const ComponentInfo* other : all)
    for (const ParameterKey& key : other->keys)
      if (!chosen.find_key(key.name) && reader.has(key.name))
        reader.fail(key.name,
                    key.name + " only with " + components_reading(selector, key.name, all),
                    selector + " = \"" + chosen.name + "\"");
  return values;
}

}  // namespace wheelsoil
