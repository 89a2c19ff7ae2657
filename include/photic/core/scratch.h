// Buffers a stage reuses from call to call, of a type that only the stage's
// own .cpp defines, so that callers can hold them without seeing inside (the
// pimpl idiom, with no special members to write per holder). Made on first
// use; moves, never copies: two callers must not share scratch.
#pragma once
#include <memory>

namespace photic {

template <class T>
class Scratch {
 public:
  Scratch() = default;
  Scratch(Scratch&&) noexcept = default;
  Scratch& operator=(Scratch&&) noexcept = default;
  Scratch(const Scratch&) = delete;
  Scratch& operator=(const Scratch&) = delete;

  // Call only where T is complete (the owning .cpp).
  T& get() {
    if (!p_) p_ = {new T(), [](T* t) { delete t; }};
    return *p_;
  }

 private:
  // The deleter is chosen in get(), where T is complete, so that destroying
  // a Scratch never needs T's definition.
  std::unique_ptr<T, void (*)(T*)> p_{nullptr, [](T*) {}};
};

}  // namespace photic
