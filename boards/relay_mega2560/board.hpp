// boards/relay_mega2560/board.hpp — the relay node's board: Arduino Mega 2560 with two CC1200s,
// the Address Advertiser Transceiver (AAT) and the Data Exchange Transceiver (DET). Pin table:
// docs/boards.md.
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <stdint.h>

#include "drivers/avr/eeprom.hpp"
#include "drivers/avr/ext_interrupt.hpp"
#include "drivers/avr/gpio.hpp"
#include "drivers/avr/spi.hpp"
#include "drivers/avr/usart.hpp"
#include "drivers/cc1200/cc1200.hpp"

namespace board {

constexpr const char* kName = "relay_mega2560";
constexpr uint32_t kCpuHz = F_CPU;  // board.json f_cpu_hz, through the build's -DF_CPU
constexpr uint32_t kConsoleBaud = 115200UL;

// UART0 (D0/D1) through the 16U2: console and uplink to the base station.
using ConsoleUart = avr::Usart<0, 32, 128>;
using StatusLed = avr::Pin<avr::PortB, 7>;  // D13

// Both radios share SPI (SCK D52, MOSI D51, MISO D50) with a chip select each.
using AatCs = avr::Pin<avr::PortB, 0>;      // D53 (SS: must stay an output in master mode)
using AatIrq = avr::Pin<avr::PortE, 4>;     // D2, INT4 <- AAT GPIO0
using AatReset = avr::Pin<avr::PortL, 0>;   // D49
using DetCs = avr::Pin<avr::PortL, 1>;      // D48
using DetIrq = avr::Pin<avr::PortE, 5>;     // D3, INT5 <- DET GPIO0
using DetReset = avr::Pin<avr::PortL, 2>;   // D47
using RadioMiso = avr::Pin<avr::PortB, 3>;  // D50, shared: CHIP_RDYn of the selected radio

/// Both CC1200s at SCK = 4 MHz on the one SPI bus.
using RadioSpi = avr::SpiMaster<4>;
using AatRadio = drivers::Cc1200<RadioSpi, AatCs, RadioMiso>;
using DetRadio = drivers::Cc1200<RadioSpi, DetCs, RadioMiso>;
/// The radios' interrupts, derived from their pins; the vectors below must match.
constexpr int8_t kAatInt = avr::extIntOf<AatIrq>();
constexpr int8_t kDetInt = avr::extIntOf<DetIrq>();
static_assert(kAatInt == 4 && kDetInt == 5, "board.cpp routes INT4/INT5 to the radios' hooks");
/// The app's radio interrupt bodies, run as `isr(context)` from INT4 (AAT) and INT5 (DET).
void attachAatInterrupt(void (*isr)(void*), void* context);
void attachDetInterrupt(void (*isr)(void*), void* context);
/// Make the IRQ pin an input and enable its falling-edge interrupt (after the radio is set up).
void enableAatInterrupt();
void enableDetInterrupt();

/// The MCU's 4 KiB EEPROM (configuration kept over resets: the mission map, the relay's
/// junction command and key).
using Eeprom = avr::Eeprom;

/// Clocks, pins and the console UART; enables interrupts. Call first in main().
void initialize(int argc, char** argv);

/// Console byte sink: queues up to `length` bytes on UART0 and returns how many fit.
uint8_t consoleWrite(const char* data, uint8_t length);
/// Console byte source: takes one received byte from UART0 if there is one.
bool consoleRead(uint8_t& byte);
/// Received console bytes lost so far (receive ring full, hardware overrun).
uint16_t consoleInputLost();

}  // namespace board
