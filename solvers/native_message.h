#pragma once

// The library's own message of one solve, owned by the SolveReport that
// holds it: a short text kept inline (no heap, so an allocation-free backend
// stays allocation-free), copied in from whatever storage the library used,
// so a report stays valid after the solver that wrote it is gone or has
// solved again.

#include <algorithm>
#include <array>
#include <cstddef>
#include <ostream>
#include <string>
#include <string_view>

namespace herdbench {

class NativeMessage {
 public:
  /// Longest message kept; a longer one keeps its first kCapacity
  /// characters (the libraries' messages this project sees are far shorter;
  /// the backends map them to short tokens).
  static constexpr std::size_t kCapacity = 119;

  NativeMessage() = default;
  NativeMessage(std::string_view text) { Assign(text); }    // NOLINT: implicit
  NativeMessage(const char* text) { Assign(text); }         // NOLINT: implicit
  NativeMessage(const std::string& text) { Assign(text); }  // NOLINT: implicit
  NativeMessage& operator=(std::string_view text) {
    Assign(text);
    return *this;
  }
  NativeMessage& operator=(const char* text) {
    Assign(text);
    return *this;
  }
  NativeMessage& operator=(const std::string& text) {
    Assign(text);
    return *this;
  }

  std::string_view view() const { return {text_.data(), size_}; }
  operator std::string_view() const { return view(); }  // NOLINT: implicit
  bool empty() const { return size_ == 0; }
  std::size_t size() const { return size_; }

  friend bool operator==(const NativeMessage& a, std::string_view b) {
    return a.view() == b;
  }
  friend bool operator!=(const NativeMessage& a, std::string_view b) {
    return a.view() != b;
  }
  friend std::ostream& operator<<(std::ostream& out, const NativeMessage& m) {
    return out << m.view();
  }

 private:
  void Assign(std::string_view text) {
    size_ = static_cast<unsigned char>(std::min(text.size(), kCapacity));
    std::copy_n(text.data(), size_, text_.data());
    text_[size_] = '\0';
  }

  std::array<char, kCapacity + 1> text_{};
  unsigned char size_ = 0;
};

}  // namespace herdbench
