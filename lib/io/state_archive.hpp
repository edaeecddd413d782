#pragma once
// A run's state as a sequence of named records, the body of a checkpoint (checkpoint_file.hpp).
// Each record is (key, element size, count, bytes) and is read back in the order it was written,
// under the same key: a reader that expects another key or element size names both, so a state
// layout that changed between builds is refused instead of read into the wrong fields. Elements are
// copied as bytes (plain numbers, enums, Eigen's fixed-size vectors and quaternions): a checkpoint
// is exact, and read only by the build that wrote it.
#include <cstdint>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

namespace kolsky {

// A state record that is not what the reader expects (another build's layout, a damaged file).
struct StateMismatch : std::runtime_error {
  using std::runtime_error::runtime_error;
};

template <class T>
concept ByteCopyable = std::is_trivially_copyable_v<T> ||
                       requires { T::SizeAtCompileTime; } ||            // Eigen fixed-size matrices
                       requires { typename T::Coefficients; };          // Eigen quaternions

class StateWriter {
 public:
  // Keys written inside a scope are prefixed "scope/" (one scope per component).
  class Scope {
   public:
    Scope(StateWriter& w, std::string_view name) : w_(w), size_(w.prefix_.size()) { w_.prefix_ += std::string(name) + "/"; }
    ~Scope() { w_.prefix_.resize(size_); }
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;

   private:
    StateWriter& w_;
    std::size_t size_;
  };

  template <ByteCopyable T>
  void put(std::string_view key, const std::vector<T>& v) {
    record(key, sizeof(T), v.size(), v.data());
  }
  template <ByteCopyable T>
  void put(std::string_view key, const T& value) {
    record(key, sizeof(T), 1, &value);
  }
  void put(std::string_view key, const std::string& s) { record(key, 1, s.size(), s.data()); }
  void put(std::string_view key, const std::vector<std::string>& v) {
    put(std::string(key) + ".count", static_cast<std::uint64_t>(v.size()));
    for (const auto& s : v) put(key, s);
  }
  template <class T>
  void put(std::string_view key, const std::optional<T>& v) {
    put(std::string(key) + ".present", static_cast<std::uint8_t>(v.has_value()));
    if (v) put(key, *v);
  }

  // The one-definition form: a component lists its state once, in `template <class Archive> void
  // transfer(Archive&)`, and the same list writes it (here) and reads it (StateReader::field).
  template <class T>
  void field(std::string_view key, const T& value) {
    put(key, value);
  }
  // As field(); the reader also checks the length (the rebuilt run's).
  template <class T>
  void field(std::string_view key, const std::vector<T>& v, std::size_t expected_size) {
    (void)expected_size;
    put(key, v);
  }
  static constexpr bool reading = false;

  const std::string& bytes() const { return bytes_; }

 private:
  template <class N>
  void append(const N& n) {
    bytes_.append(reinterpret_cast<const char*>(&n), sizeof n);
  }
  void record(std::string_view key, std::size_t element_size, std::size_t count, const void* data) {
    const std::string full = prefix_ + std::string(key);
    append(static_cast<std::uint32_t>(full.size()));
    bytes_ += full;
    append(static_cast<std::uint32_t>(element_size));
    append(static_cast<std::uint64_t>(count));
    if (count) bytes_.append(static_cast<const char*>(data), element_size * count);
  }

  std::string bytes_;
  std::string prefix_;
};

class StateReader {
 public:
  class Scope {
   public:
    Scope(StateReader& r, std::string_view name) : r_(r), size_(r.prefix_.size()) { r_.prefix_ += std::string(name) + "/"; }
    ~Scope() { r_.prefix_.resize(size_); }
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;

   private:
    StateReader& r_;
    std::size_t size_;
  };

  explicit StateReader(std::string_view bytes) : bytes_(bytes) {}

  template <ByteCopyable T>
  void get(std::string_view key, std::vector<T>& v) {
    const auto [count, data] = record(key, sizeof(T));
    v.resize(count);
    if (count) std::memcpy(static_cast<void*>(v.data()), data, sizeof(T) * count);
  }
  template <ByteCopyable T>
  void get(std::string_view key, T& value) {
    const auto [count, data] = record(key, sizeof(T));
    if (count != 1) throw StateMismatch("state record " + prefix_ + std::string(key) + ": one value expected, found " + std::to_string(count));
    std::memcpy(static_cast<void*>(&value), data, sizeof(T));
  }
  void get(std::string_view key, std::string& s) {
    const auto [count, data] = record(key, 1);
    s.assign(data, count);
  }
  void get(std::string_view key, std::vector<std::string>& v) {
    std::uint64_t n = 0;
    get(std::string(key) + ".count", n);
    if (n > remaining()) throw StateMismatch("state record " + prefix_ + std::string(key) + ": " + std::to_string(n) + " strings in a shorter file");
    v.resize(n);
    for (auto& s : v) get(key, s);
  }
  template <class T>
  void get(std::string_view key, std::optional<T>& v) {
    std::uint8_t present = 0;
    get(std::string(key) + ".present", present);
    if (!present) {
      v.reset();
      return;
    }
    T value{};
    get(key, value);
    v = std::move(value);
  }
  template <class T>
  T value(std::string_view key) {
    T v{};
    get(key, v);
    return v;
  }
  template <class T>
  void field(std::string_view key, T& value) {
    get(key, value);
  }
  // A vector that must have the length the rebuilt run gives it: another length means another
  // specimen (the checkpoint's scene check should have refused it).
  template <class T>
  void field(std::string_view key, std::vector<T>& v, std::size_t expected_size) {
    get(key, v);
    if (v.size() != expected_size)
      throw StateMismatch("state record '" + prefix_ + std::string(key) + "' holds " + std::to_string(v.size()) +
                          " values where the run has " + std::to_string(expected_size));
  }
  static constexpr bool reading = true;

  // Whether every record was read.
  bool at_end() const { return offset_ == bytes_.size(); }

 private:
  std::size_t remaining() const { return bytes_.size() - offset_; }
  template <class N>
  N take() {
    N n{};
    if (remaining() < sizeof n) throw StateMismatch("state ends inside a record after " + last_);
    std::memcpy(&n, bytes_.data() + offset_, sizeof n);
    offset_ += sizeof n;
    return n;
  }
  std::pair<std::size_t, const char*> record(std::string_view key, std::size_t element_size) {
    const std::string want = prefix_ + std::string(key);
    const auto key_size = take<std::uint32_t>();
    if (remaining() < key_size) throw StateMismatch("state ends inside a record after " + last_);
    const std::string_view found(bytes_.data() + offset_, key_size);
    offset_ += key_size;
    if (found != want)
      throw StateMismatch("state record '" + want + "' expected, '" + std::string(found) + "' found");
    const auto size = take<std::uint32_t>();
    if (size != element_size)
      throw StateMismatch("state record '" + want + "': elements of " + std::to_string(element_size) + " bytes expected, " +
                          std::to_string(size) + " found");
    const auto count = take<std::uint64_t>();
    if (count > remaining() / std::max<std::size_t>(size, 1))
      throw StateMismatch("state record '" + want + "': " + std::to_string(count) + " elements in a shorter file");
    const char* data = bytes_.data() + offset_;
    offset_ += count * size;
    last_ = want;
    return {static_cast<std::size_t>(count), data};
  }

  std::string_view bytes_;
  std::size_t offset_ = 0;
  std::string prefix_;
  std::string last_ = "the start";
};

}  // namespace kolsky
