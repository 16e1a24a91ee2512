#pragma once
// The name of an instance of the parts that belong together (a wheel of [[wheels]] with its
// contact and its landing gear): their degree-of-freedom blocks, history columns and checkpoint
// records carry it, so that several instances live in one system. The unnamed instance (the
// single [wheel] table) keeps the names of a run with one wheel.
#include <mutex>
#include <set>
#include <string>

namespace wheelsoil {

class InstanceName {
 public:
  InstanceName() = default;
  explicit InstanceName(std::string name)
      : name_(std::move(name)), prefix_(name_.empty() ? "" : name_ + "."), column_prefix_(intern(prefix_)) {}
  const std::string& name() const { return name_; }
  bool named() const { return !name_.empty(); }
  // "NAME." of a named instance, "" otherwise: the prefix of its history columns and records.
  const std::string& prefix() const { return prefix_; }
  // The name of a part of the instance: `base` of the unnamed one, "NAME.base" of a named one.
  std::string qualify(const std::string& base) const { return prefix_ + base; }
  // How messages name the instance: `kind` of the unnamed one ("wheel"), "kind NAME" of a named
  // one ("wheel rear").
  std::string label(const std::string& kind) const { return named() ? kind + " " + name_ : kind; }
  // The prefix as a string that lives as long as the program (HistorySource::history_prefix): a
  // history record keeps it, and a record may outlive the simulation that made it.
  const char* column_prefix() const { return column_prefix_; }

 private:
  // One copy of each prefix for the program's life, made when an instance is named (never in the
  // time loop).
  static const char* intern(const std::string& prefix) {
    if (prefix.empty()) return "";
    static std::mutex guard;
    static std::set<std::string> names;
    const std::lock_guard<std::mutex> lock(guard);
    return names.insert(prefix).first->c_str();
  }
  std::string name_, prefix_;
  const char* column_prefix_ = "";
};

}  // namespace wheelsoil
