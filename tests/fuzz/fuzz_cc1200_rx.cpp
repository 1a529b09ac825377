// tests/fuzz/fuzz_cc1200_rx.cpp — libFuzzer target: the CC1200 driver's packet path from the RX
// FIFO to a packet (drivers/cc1200 over the register-level fake of drivers/host). The input is a
// sequence of chunks the packet engine hands to the FIFO (length byte, payload and status bytes
// as they come, including length bytes the engine should have refused) and reads between them.
// SPDX-License-Identifier: Apache-2.0
#include "drivers/cc1200/cc1200.hpp"
#include "drivers/cc1200/cc1200_regs.hpp"
#include "drivers/host/cc1200_fake.hpp"
#include "tests/fuzz/fuzz_input.hpp"

namespace {

namespace cc = drivers::cc1200;
using Radio =
    drivers::Cc1200<host::FakeCc1200Spi<0>, host::FakeCc1200Cs<0>, host::FakeCc1200Miso<0>>;
using drivers::Cc1200Error;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  fuzz::Input in(data, size);
  host::Cc1200Fake fake;
  host::attachCc1200Fake<0>(&fake);
  Radio radio;
  Radio::initializePins();
  FUZZ_CHECK(radio.reset() == Cc1200Error::None);
  FUZZ_CHECK(radio.configure() == Cc1200Error::None);
  FUZZ_CHECK(radio.startRx() == Cc1200Error::None);
  while (!in.empty()) {
    const uint8_t control = in.byte();
    std::vector<uint8_t> chunk(control & 0x7FU);
    chunk.resize(in.take(chunk.data(), chunk.size()));
    if ((control & 0x80U) != 0) {
      // A well-formed packet through the engine's own checks (length, CRC, status bytes).
      const uint8_t crcAndLqi = chunk.empty() ? 0 : chunk.back();
      fake.injectPacket(chunk, static_cast<int8_t>(-40 - (crcAndLqi & 0x3FU)), crcAndLqi & 0x7FU,
                        (crcAndLqi & 0x80U) != 0);
    } else {
      fake.injectRxBytes(chunk);
    }
    radio.poll();
    // Read until the driver says there is nothing to take; a FIFO that is full while the driver
    // waits for more is a hang (the FIFO can never receive the bytes it waits for).
    for (int reads = 0; reads < 200; ++reads) {
      drivers::Cc1200Packet packet = {};
      const Cc1200Error error = radio.readPacket(packet);
      if (error == Cc1200Error::None || error == Cc1200Error::CrcMismatch) {
        FUZZ_CHECK(packet.length <= cc::kMaxRxPayloadBytes);
        continue;
      }
      if (error == Cc1200Error::NoPacket) {
        FUZZ_CHECK(fake.rxFifoSize() < cc::kFifoBytes);
        break;
      }
      FUZZ_CHECK(error == Cc1200Error::BadLength || error == Cc1200Error::RxFifoOverflow);
    }
    FUZZ_CHECK(fake.state() == host::FakeRadioState::Rx);
  }
  host::attachCc1200Fake<0>(nullptr);
  return 0;
}
