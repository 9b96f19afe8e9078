// Filling idlc's C structs for dds_write without copying: sequences and strings point
// into the C++ message (never freed by us or Cyclone: `_release` is false), and
// converted arrays live in an Arena that outlives the write.
#pragma once

#include <cstdint>
#include <deque>
#include <memory>
#include <string>
#include <vector>

namespace perspecta::dds {

class Arena {
 public:
  template <class T>
  T* array(std::size_t n) {
    auto p = std::make_shared<std::vector<T>>(n);
    keep_.push_back(p);
    return p->data();
  }
  char* string(std::string s) {
    strings_.push_back(std::move(s));
    return strings_.back().data();
  }

 private:
  std::vector<std::shared_ptr<void>> keep_;
  std::deque<std::string> strings_;   // deque: pointers stay valid as it grows
};

template <class Seq, class T>
void borrow(Seq& seq, const T* data, std::size_t n) {
  seq._maximum = seq._length = static_cast<std::uint32_t>(n);
  seq._buffer = const_cast<T*>(data);
  seq._release = false;
}

inline char* borrow(const std::string& s) { return const_cast<char*>(s.c_str()); }

}  // namespace perspecta::dds
