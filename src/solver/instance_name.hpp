#pragma once
// The name of an instance of the parts that belong together (a wheel of [[wheels]] with its
// contact and its landing gear): their degree-of-freedom blocks, history columns and checkpoint
// records carry it, so that several instances live in one system. The unnamed instance (the
// single [wheel] table) keeps the names of a run with one wheel.
#include <string>

namespace wheelsoil {

class InstanceName {
 public:
  InstanceName() = default;
  explicit InstanceName(std::string name) : name_(std::move(name)), prefix_(name_.empty() ? "" : name_ + ".") {}
  const std::string& name() const { return name_; }
  bool named() const { return !name_.empty(); }
  // "NAME." of a named instance, "" otherwise: the prefix of its history columns and records.
  const std::string& prefix() const { return prefix_; }
  // The name of a part of the instance: `base` of the unnamed one, "NAME.base" of a named one.
  std::string qualify(const std::string& base) const { return prefix_ + base; }

 private:
  std::string name_, prefix_;
};

}  // namespace wheelsoil
