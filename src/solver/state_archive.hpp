#pragma once
// Binary archive of the simulation state for checkpoints: tagged records of raw bytes, read back
// in the same order with the tags checked, so that a restart reproduces the run bit for bit.
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace wheelsoil {

struct CheckpointError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class ArchiveWriter {
 public:
  template <class T>
  void value(const char* tag, const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    record(tag, &v, sizeof(T));
  }
  template <class T>
  void array(const char* tag, const std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    record(tag, v.data(), v.size() * sizeof(T));
  }
  void raw(const char* tag, const void* data, std::size_t bytes) { record(tag, data, bytes); }
  void text(const char* tag, const std::string& s) { record(tag, s.data(), s.size()); }
  const std::string& bytes() const { return out_; }

 private:
  void record(const char* tag, const void* data, std::size_t bytes) {
    const std::uint32_t tag_len = std::uint32_t(std::strlen(tag));
    const std::uint64_t len = bytes;
    out_.append(reinterpret_cast<const char*>(&tag_len), sizeof tag_len);
    out_.append(tag, tag_len);
    out_.append(reinterpret_cast<const char*>(&len), sizeof len);
    if (bytes) out_.append(static_cast<const char*>(data), bytes);  // an empty record may have no data
  }
  std::string out_;
};

class ArchiveReader {
 public:
  explicit ArchiveReader(std::string bytes) : in_(std::move(bytes)) {}
  template <class T>
  void value(const char* tag, T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    const std::string_view r = record(tag);
    if (r.size() != sizeof(T))
      throw CheckpointError(std::string("checkpoint record '") + tag + "' has the wrong size");
    std::memcpy(&v, r.data(), sizeof(T));
  }
  // Reads into a vector whose size must already match (the state it restores is allocated).
  template <class T>
  void array(const char* tag, std::vector<T>& v, bool resize = false) {
    static_assert(std::is_trivially_copyable_v<T>);
    const std::string_view r = record(tag);
    if (resize) v.resize(r.size() / sizeof(T));
    if (r.size() != v.size() * sizeof(T))
      throw CheckpointError(std::string("checkpoint record '") + tag +
                            "' does not match the mesh of this scenario");
    if (!v.empty()) std::memcpy(v.data(), r.data(), r.size());
  }
  void raw(const char* tag, void* data, std::size_t bytes) {
    const std::string_view r = record(tag);
    if (r.size() != bytes)
      throw CheckpointError(std::string("checkpoint record '") + tag + "' has the wrong size");
    if (bytes) std::memcpy(data, r.data(), bytes);  // a model without history has no data
  }
  std::string text(const char* tag) { return std::string(record(tag)); }

 private:
  std::string_view record(const char* tag) {
    std::uint32_t tag_len = 0;
    std::uint64_t len = 0;
    if (pos_ + sizeof tag_len > in_.size()) throw CheckpointError("checkpoint is truncated");
    std::memcpy(&tag_len, in_.data() + pos_, sizeof tag_len);
    pos_ += sizeof tag_len;
    if (pos_ + tag_len + sizeof len > in_.size()) throw CheckpointError("checkpoint is truncated");
    const std::string found(in_.data() + pos_, tag_len);
    pos_ += tag_len;
    if (found != tag)
      throw CheckpointError("checkpoint record '" + found + "' found where '" + tag +
                            "' was expected");
    std::memcpy(&len, in_.data() + pos_, sizeof len);
    pos_ += sizeof len;
    if (pos_ + len > in_.size()) throw CheckpointError("checkpoint is truncated");
    const std::string_view r(in_.data() + pos_, std::size_t(len));
    pos_ += std::size_t(len);
    return r;
  }
  std::string in_;
  std::size_t pos_ = 0;
};

// One serializer per checkpointed class: a class lists its state once, in `visit(Archive&)`, and
// the same list writes a checkpoint or reads it back (in the same order, tags checked).
class Archive {
 public:
  explicit Archive(ArchiveWriter& writer) : writer_(&writer) {}
  explicit Archive(ArchiveReader& reader) : reader_(&reader) {}
  bool loading() const { return reader_ != nullptr; }

  template <class T>
  void value(const char* tag, T& v) {
    if (reader_)
      reader_->value(tagged(tag), v);
    else
      writer_->value(tagged(tag), v);
  }
  // A vector of the state. `resizable`: its length is part of the state (a contact list); else it
  // must match the allocated state (an array of the mesh).
  template <class T>
  void array(const char* tag, std::vector<T>& v, bool resizable = false) {
    if (reader_)
      reader_->array(tagged(tag), v, resizable);
    else
      writer_->array(tagged(tag), v);
  }
  void raw(const char* tag, void* data, std::size_t bytes) {
    if (reader_)
      reader_->raw(tagged(tag), data, bytes);
    else
      writer_->raw(tagged(tag), data, bytes);
  }
  void text(const char* tag, std::string& s) {
    if (reader_)
      s = reader_->text(tagged(tag));
    else
      writer_->text(tagged(tag), s);
  }
  // The prefix of the tags from now on ("wheel2." while a named instance visits its state; ""
  // otherwise, so that a run without instances keeps its tags). ArchivePrefix sets it for a scope.
  void set_prefix(std::string prefix) { prefix_ = std::move(prefix); }
  const std::string& prefix() const { return prefix_; }

 private:
  const char* tagged(const char* tag) {
    if (prefix_.empty()) return tag;
    scratch_ = prefix_ + tag;
    return scratch_.c_str();
  }
  ArchiveWriter* writer_ = nullptr;
  ArchiveReader* reader_ = nullptr;
  std::string prefix_, scratch_;
};

// The tag prefix of an instance for the life of the object.
class ArchivePrefix {
 public:
  ArchivePrefix(Archive& archive, const std::string& prefix) : archive_(archive), saved_(archive.prefix()) {
    archive_.set_prefix(prefix);
  }
  ~ArchivePrefix() { archive_.set_prefix(saved_); }
  ArchivePrefix(const ArchivePrefix&) = delete;
  ArchivePrefix& operator=(const ArchivePrefix&) = delete;

 private:
  Archive& archive_;
  std::string saved_;
};

}  // namespace wheelsoil
