#pragma once
// Registries of the interchangeable parts of a run, by name: constitutive models, friction laws,
// boundary types. A part registers itself from its own .cpp with a static registrar object, e.g.
//   const ConstitutiveModelRegistrar registrar{{.info = {...}, .make = ...}};
// so that a new part is one new file. The registry is a function-local static: it exists before
// the first registrar uses it, whatever the order of static initialisation across files. The
// core library is an object library (CMakeLists.txt), so the linker keeps every registrar even
// though nothing names it; tests/scenario/test_component_registry.cpp fails when a registrar of
// src/ is missing from the program.
#include <functional>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "parameters/component_info.hpp"

namespace wheelsoil {

// The registration of a part that is built from its key values: a model or a law.
template <class Product>
struct FactoryRegistration {
  ComponentInfo info;
  std::function<std::unique_ptr<Product>(const ParameterValues&)> make;
};

// The registered entries of one kind (`Entry` has a member `ComponentInfo info`), by name.
template <class Entry>
class Registry {
 public:
  static Registry& instance() {
    static Registry registry;
    return registry;
  }

  // Throws std::logic_error for a second entry of the same name (at static initialisation this
  // ends the program with the message: two parts may not share a name).
  void add(Entry entry) {
    const std::string name = entry.info.name;
    if (!entries_.emplace(name, std::move(entry)).second)
      throw std::logic_error("two registrations of the name \"" + name + "\"");
  }
  const Entry* find(std::string_view name) const {
    const auto it = entries_.find(name);
    return it == entries_.end() ? nullptr : &it->second;
  }
  // The entry `name`; throws std::invalid_argument naming the registered ones. `what` says what
  // the entry is ("soil model").
  const Entry& at(std::string_view name, const std::string& what) const {
    if (const Entry* e = find(name)) return *e;
    std::string list;
    for (const std::string& n : names()) list += (list.empty() ? "" : ", ") + n;
    throw std::invalid_argument("expected a " + what + " of " + list + "; found \"" +
                                std::string(name) + "\"");
  }
  // The names, in alphabetical order.
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const auto& [name, entry] : entries_) out.push_back(name);
    return out;
  }
  // The descriptions, in alphabetical order of the names.
  std::vector<const ComponentInfo*> infos() const {
    std::vector<const ComponentInfo*> out;
    for (const auto& [name, entry] : entries_) out.push_back(&entry.info);
    return out;
  }
  const std::map<std::string, Entry, std::less<>>& entries() const { return entries_; }

 private:
  Registry() = default;
  std::map<std::string, Entry, std::less<>> entries_;
};

// A static object of this type in a part's .cpp registers the part when the program starts.
template <class Entry>
struct Registrar {
  explicit Registrar(Entry entry) { Registry<Entry>::instance().add(std::move(entry)); }
};

}  // namespace wheelsoil
