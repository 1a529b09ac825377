// hil/sil/coroutine.hpp — a function run on a stack of its own in the calling thread: resume()
// runs it until it calls yield() (or returns), the next resume() continues it there. The SIL runs
// each relay firmware on one, so all firmwares and the world advance in lock-step in one thread.
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstddef>
#include <vector>

namespace hil::sil {

class Coroutine {
 public:
  using Body = void (*)(void* context);

  /// Does not run `body` yet: the first resume() does.
  Coroutine(Body body, void* context, std::size_t stackBytes);
  ~Coroutine();
  Coroutine(const Coroutine&) = delete;
  Coroutine& operator=(const Coroutine&) = delete;

  /// Runs the body until it yields or returns. Not from inside the body; nothing once it ended.
  void resume();
  /// From inside the body: back to the resume() that ran it.
  void yield();
  bool hasEnded() const { return hasEnded_; }

  struct Switch;  // how the stacks are swapped (coroutine.cpp)

 private:
  static void start(void* self);

  Body body_;
  void* context_;
  std::vector<unsigned char> stack_;
  Switch* switch_;
  bool isRunning_ = false;
  bool hasEnded_ = false;
};

}  // namespace hil::sil
