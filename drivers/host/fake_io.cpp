// drivers/host/fake_io.cpp — the current I/O bank of the host fakes (see fake_io.hpp).
// SPDX-License-Identifier: Apache-2.0
#include "drivers/host/fake_io.hpp"

namespace host {
namespace {

IoBank processBank;
IoBank* currentBank = &processBank;

}  // namespace

IoBank& ioBank() { return *currentBank; }

void setIoBank(IoBank* bank) { currentBank = bank != nullptr ? bank : &processBank; }

}  // namespace host
