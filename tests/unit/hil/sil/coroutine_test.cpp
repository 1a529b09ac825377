// tests/unit/hil/sil/coroutine_test.cpp — the SIL's coroutines: bodies run in turns on their own
// stacks, keep their locals across yields, end once, and survive deep calls and doubles.
// SPDX-License-Identifier: Apache-2.0
#include "hil/sil/coroutine.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace {

using hil::sil::Coroutine;

struct Counter {
  Coroutine* self = nullptr;
  std::string* trace = nullptr;
  char name = '?';
  int rounds = 0;
};

void countRounds(void* context) {
  Counter& c = *static_cast<Counter*>(context);
  for (int i = 0; i < c.rounds; ++i) {
    *c.trace += c.name;
    *c.trace += static_cast<char>('0' + i);  // a local kept across the yield
    c.self->yield();
  }
}

TEST(CoroutineTest, BodiesTakeTurnsAndKeepTheirState) {
  std::string trace;
  Counter a{nullptr, &trace, 'a', 3};
  Counter b{nullptr, &trace, 'b', 2};
  Coroutine first(&countRounds, &a, 64 * 1024);
  Coroutine second(&countRounds, &b, 64 * 1024);
  a.self = &first;
  b.self = &second;
  EXPECT_TRUE(trace.empty()) << "nothing runs before the first resume";
  for (int i = 0; i < 4; ++i) {
    first.resume();
    second.resume();
  }
  EXPECT_EQ(trace, "a0b0a1b1a2");
  EXPECT_TRUE(first.hasEnded());
  EXPECT_TRUE(second.hasEnded());
  first.resume();  // an ended body is not run again
  EXPECT_EQ(trace, "a0b0a1b1a2");
}

// Deep frames and floating point across switches (the firmware's control step is both).
double recurse(Coroutine& self, int depth) {
  volatile double local = std::sqrt(static_cast<double>(depth) + 0.25);
  if (depth == 0) {
    self.yield();
    return local;
  }
  return local + recurse(self, depth - 1);
}

struct Deep {
  Coroutine* self = nullptr;
  double result = 0.0;
};

void deepBody(void* context) {
  Deep& d = *static_cast<Deep*>(context);
  d.result = recurse(*d.self, 2000);
}

TEST(CoroutineTest, DeepCallsAndDoublesSurviveASwitch) {
  Deep deep;
  Coroutine coroutine(&deepBody, &deep, 512 * 1024);
  deep.self = &coroutine;
  coroutine.resume();  // down to depth 0, then back here
  EXPECT_FALSE(coroutine.hasEnded());
  volatile double mine = std::sqrt(2.0);  // the caller's registers and stack are its own
  coroutine.resume();
  EXPECT_TRUE(coroutine.hasEnded());
  double expected = 0.0;
  for (int depth = 0; depth <= 2000; ++depth) {
    expected += std::sqrt(depth + 0.25);
  }
  EXPECT_DOUBLE_EQ(deep.result, expected);
  EXPECT_DOUBLE_EQ(mine, std::sqrt(2.0));
}

}  // namespace
