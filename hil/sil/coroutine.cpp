// hil/sil/coroutine.cpp — the stack switch behind Coroutine (coroutine.hpp). On x86-64 a few
// instructions save the callee-saved registers and swap the stack pointer: glibc's swapcontext
// also saves and restores the signal mask with a system call on every switch, which made it 60 %
// of a SIL run with three relay nodes (perf, network-bend-tee). Elsewhere swapcontext it is.
// SPDX-License-Identifier: Apache-2.0
#include "hil/sil/coroutine.hpp"

#include <cstdint>
#include <cstdlib>

#if !defined(__x86_64__)
#include <ucontext.h>
#endif

namespace hil::sil {

#if defined(__x86_64__)

extern "C" {
/// Saves the callee-saved registers on the current stack, stores its pointer in *from, switches
/// to the stack `to` and restores the registers saved there (System V AMD64: rbx, rbp, r12-r15;
/// the x87 and SSE control words are never changed by the code that runs here).
void pipenavSwitchStack(void** from, void* to);
/// First code of a new stack: calls Coroutine::start with the coroutine in rbx.
void pipenavStackEntry();
}

asm(R"(
  .text
  .globl pipenavSwitchStack
  .type pipenavSwitchStack, @function
pipenavSwitchStack:
  pushq %rbp
  pushq %rbx
  pushq %r12
  pushq %r13
  pushq %r14
  pushq %r15
  movq %rsp, (%rdi)
  movq %rsi, %rsp
  popq %r15
  popq %r14
  popq %r13
  popq %r12
  popq %rbx
  popq %rbp
  ret
  .size pipenavSwitchStack, .-pipenavSwitchStack

  .globl pipenavStackEntry
  .type pipenavStackEntry, @function
pipenavStackEntry:
  movq %rbx, %rdi
  movq %r12, %rax
  callq *%rax
  ud2
  .size pipenavStackEntry, .-pipenavStackEntry
)");

struct Coroutine::Switch {
  void* callerSp = nullptr;
  void* bodySp = nullptr;
};

Coroutine::Coroutine(Body body, void* context, std::size_t stackBytes)
    : body_(body), context_(context), stack_(stackBytes), switch_(new Switch) {
  // The new stack, as pipenavSwitchStack would have left it: six saved registers (r15, r14,
  // r13, r12 = the start function, rbx = this, rbp) under the return address pipenavStackEntry.
  // Its ret leaves rsp at the 16-byte aligned top, so pipenavStackEntry's call is aligned as the
  // ABI wants.
  auto top = reinterpret_cast<std::uintptr_t>(stack_.data() + stack_.size()) & ~std::uintptr_t{15};
  auto* sp = reinterpret_cast<void**>(top);
  *--sp = reinterpret_cast<void*>(&pipenavStackEntry);
  *--sp = nullptr;                                     // rbp
  *--sp = this;                                        // rbx
  *--sp = reinterpret_cast<void*>(&Coroutine::start);  // r12
  *--sp = nullptr;                                     // r13
  *--sp = nullptr;                                     // r14
  *--sp = nullptr;                                     // r15
  switch_->bodySp = sp;
}

void Coroutine::resume() {
  if (hasEnded_ || isRunning_) {
    return;
  }
  isRunning_ = true;
  pipenavSwitchStack(&switch_->callerSp, switch_->bodySp);
  isRunning_ = false;
}

void Coroutine::yield() { pipenavSwitchStack(&switch_->bodySp, switch_->callerSp); }

#else  // any other host: ucontext

struct Coroutine::Switch {
  ucontext_t caller{};
  ucontext_t body{};
};

Coroutine::Coroutine(Body body, void* context, std::size_t stackBytes)
    : body_(body), context_(context), stack_(stackBytes), switch_(new Switch) {
  getcontext(&switch_->body);
  switch_->body.uc_stack.ss_sp = stack_.data();
  switch_->body.uc_stack.ss_size = stack_.size();
  switch_->body.uc_link = &switch_->caller;
  const auto self = reinterpret_cast<std::uintptr_t>(this);
  makecontext(&switch_->body, reinterpret_cast<void (*)()>(+[](unsigned high, unsigned low) {
    start(reinterpret_cast<void*>((static_cast<std::uintptr_t>(high) << 32) | low));
  }),
              2, static_cast<unsigned>(self >> 32), static_cast<unsigned>(self & 0xFFFFFFFFU));
}

void Coroutine::resume() {
  if (hasEnded_ || isRunning_) {
    return;
  }
  isRunning_ = true;
  swapcontext(&switch_->caller, &switch_->body);
  isRunning_ = false;
}

void Coroutine::yield() { swapcontext(&switch_->body, &switch_->caller); }

#endif

Coroutine::~Coroutine() { delete switch_; }

// The body's frame: when it returns, the coroutine has ended and gives control back for good.
void Coroutine::start(void* self) {
  Coroutine* coroutine = static_cast<Coroutine*>(self);
  coroutine->body_(coroutine->context_);
  coroutine->hasEnded_ = true;
  coroutine->yield();
  std::abort();  // never resumed again (resume() checks hasEnded_)
}

}  // namespace hil::sil
