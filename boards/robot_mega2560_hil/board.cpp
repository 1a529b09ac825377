// boards/robot_mega2560_hil/board.cpp — the SLCAN link on UART0, the link-fed sources and the
// lock-step gate of the robot's HIL board (see board.hpp, docs/hil-rig.md).
// SPDX-License-Identifier: Apache-2.0
#include "board.hpp"

#include <avr/interrupt.h>
#include <avr/io.h>
#include <avr/wdt.h>

#include "kernel/assert.hpp"
#include "kernel/port.hpp"
#include "kernel/spsc_ring.hpp"
#include "link/codec.hpp"
#include "link/slcan.hpp"

/// The link's counters, by name for the simavr runner's --read (extern "C": unmangled).
extern "C" {
volatile uint8_t pnHilLastLineError = 0;
volatile uint16_t pnHilBadLines = 0;
volatile uint16_t pnHilUartErrors = 0;
volatile uint32_t pnHilSteps = 0;
volatile uint16_t pnHilLateGates = 0;  // gate openings put off by a compare B that came late
}

namespace board {
namespace {

namespace protocol = hil::protocol;
namespace slcan = hil::protocol::slcan;

constexpr float kGravityMps2 = 9.80665f;
constexpr float kRadPerCentidegree = 3.14159265f / 18000.0f;
constexpr float kBatteryDividerRatio = 0.25f;  // 30 k / 10 k, apps/robot/sensor_fit
constexpr uint16_t kStatusPeriodTicks = 100;
constexpr uint8_t kPendingFrames = 16;  // frames of one step, applied at its TimeSync
constexpr uint8_t kTickCompare = 249;   // the kernel's Timer0 TOP (1 ms at clk/64)
/// Timer0's compare B, the lock-step gate: 8 counts (512 cycles) before the tick compare, time
/// enough for the gate's ISR to clear the tick's stale flag before the tick's own match comes.
constexpr uint8_t kGateCompare = kTickCompare - 8;
/// The link watchdog: Timer2 (clk/1024, an overflow every 16.384 ms of the MCU's own time)
/// feeds the hardware watchdog while a TimeSync came within this many overflows (~1 s); after
/// that the kernel's watchdog (250 ms) resets the MCU, and a reset leaves the motors off.
constexpr uint8_t kLinkLossOverflows = 61;

avr::InterruptHook radioHook = {&avr::InterruptHook::ignore, nullptr};
avr::InterruptHook imuHook = {&avr::InterruptHook::ignore, nullptr};

/// Where the lock-step gate is: waiting for the rig's TimeSync, armed by one (the kernel's tick
/// runs from the next compare B on), or running the step's ticks.
enum class StepState : uint8_t { Waiting, Armed, Running };

// Everything the link touches runs in the UART and Timer0 ISRs, with interrupts off.
struct Link {
  slcan::Parser parser;
  protocol::Receiver receiver{protocol::Node::Firmware};
  protocol::Frame pending[kPendingFrames];
  uint8_t pendingCount = 0;
  uint16_t pendingDropped = 0;
  // Sources.
  drivers::mpu6050::ImuSample imuIn = {{0.0f, 0.0f, 9.81f}, {0.0f, 0.0f, 0.0f}, 25.0f};
  drivers::mpu6050::ImuSample imu = imuIn;  // the "chip's" latest sample, taken from imuIn
  bool hasImu = false;
  uint8_t ticksSinceImuSample = 0;
  bool isImuUntaken = false;  // a sample was taken since the app last read one
  int16_t encoderLast[3] = {0, 0, 0};
  int32_t encoderCount[3] = {0, 0, 0};
  bool hasEncoders = false;
  uint16_t adc[7] = {0, 0, 0, 0, 0, 0, 0};
  bool isRangefinderFitted = false;  // a Rangefinder frame came
  kernel::SpscRing<protocol::ControlCommand, 4> commands;
  uint16_t commandsDropped = 0;
  // Lock-step.
  bool hasStarted = false;  // a TimeSync came: from now on only TimeSyncs feed the watchdog
  StepState step = StepState::Waiting;
  uint32_t stepStartMs = 0;
  uint16_t ticksLeft = 0;  // ticks still to run in this step (or to run once the gate opens)
  uint16_t stepTicks = 0;  // the step's stepMs
  uint16_t worldMs = 0;    // milliseconds of the rig's world so far (TimeSyncs), saturating
  uint32_t cycles = 0;     // cycles() at the next gate opening: 16,000 per tick run
  uint16_t ticksSinceStatus = 0;
  uint8_t framesThisStep = 0;
  uint16_t consoleDropped = 0;
  volatile uint8_t overflowsSinceSync = 0;
};
Link link;

// A byte ring between an ISR and one other context, inlined where it is used: an out-of-line
// push or pop makes an ISR save every call-clobbered register (~70 cycles a byte at 1 Mbaud).
template <uint8_t Capacity>
struct ByteRing {
  static_assert(Capacity >= 2 && Capacity <= 128 && (Capacity & (Capacity - 1)) == 0,
                "capacity must be a power of two, 2..128");
  uint8_t slots[Capacity];
  volatile uint8_t head = 0;  // written by the producer only
  volatile uint8_t tail = 0;  // written by the consumer only

  __attribute__((always_inline)) bool push(uint8_t byte) {
    const uint8_t at = head;
    if (static_cast<uint8_t>(at - tail) == Capacity) {
      return false;
    }
    slots[at & (Capacity - 1U)] = byte;
    __asm__ __volatile__("" ::: "memory");  // the byte before the index that publishes it
    head = static_cast<uint8_t>(at + 1U);
    return true;
  }
  __attribute__((always_inline)) bool pop(uint8_t& byte) {
    const uint8_t at = tail;
    if (at == head) {
      return false;
    }
    __asm__ __volatile__("" ::: "memory");
    byte = slots[at & (Capacity - 1U)];
    tail = static_cast<uint8_t>(at + 1U);
    return true;
  }
};

// Transmit ring of UART0 (a step's frames are ~80 bytes).
ByteRing<128> txRing;

// Receive ring of UART0: the RX ISR only stores the bytes; at a line's end it handles the lines
// with interrupts enabled (handleLines), so the gate's compare B and the transmitter are never
// held up by the parsing, decoding and float conversions of a step's frames (at 1 Mbaud a byte
// comes every 160 cycles). Room for a step's batch and more.
ByteRing<128> rxRing;
volatile bool isRxLost = false;  // a byte came with the ring full: its line is spoilt
bool isHandlingLines = false;    // handleLines() runs (touched with interrupts off)

// Two producers (the line handling, the gate's ISR that preempts it): one at a time.
void sendBytes(const char* data, uint8_t length) {
  const uint8_t state = kernel::port::lockInterrupts();
  for (uint8_t i = 0; i < length && txRing.push(static_cast<uint8_t>(data[i])); ++i) {
  }  // sized for a step: a full ring drops the rest
  UCSR0B |= _BV(UDRIE0);
  kernel::port::restoreInterrupts(state);
}

void sendFrame(const protocol::Frame& frame) {
  char line[slcan::kMaxFrameLineBytes];
  sendBytes(line, slcan::formatFrame(frame, line));
  if (link.framesThisStep < 255) {
    ++link.framesThisStep;
  }
}

void applyImuAccel(const protocol::ImuAccel& m) {
  link.imuIn.accelMps2[0] = static_cast<float>(m.accelXMg) * (0.001f * kGravityMps2);
  link.imuIn.accelMps2[1] = static_cast<float>(m.accelYMg) * (0.001f * kGravityMps2);
  link.imuIn.accelMps2[2] = static_cast<float>(m.accelZMg) * (0.001f * kGravityMps2);
  link.imuIn.temperatureDegC = static_cast<float>(m.dieTemperatureDegC);
}

void applyImuGyro(const protocol::ImuGyro& m) {
  link.imuIn.gyroRadPerS[0] = static_cast<float>(m.gyroXCdps) * kRadPerCentidegree;
  link.imuIn.gyroRadPerS[1] = static_cast<float>(m.gyroYCdps) * kRadPerCentidegree;
  link.imuIn.gyroRadPerS[2] = static_cast<float>(m.gyroZCdps) * kRadPerCentidegree;
  link.hasImu = true;
}

void applyEncoders(const protocol::EncoderCounts& m) {
  const int16_t counts[3] = {m.wheel0Counts, m.wheel1Counts, m.wheel2Counts};
  for (uint8_t i = 0; i < 3; ++i) {
    if (link.hasEncoders) {  // the first frame is the reference, not a movement
      link.encoderCount[i] += static_cast<int16_t>(counts[i] - link.encoderLast[i]);
    }
    link.encoderLast[i] = counts[i];
  }
  link.hasEncoders = true;
}

void applyAdc(const protocol::AdcBattery& m) {
  const float batteryAtAdcV = static_cast<float>(m.batteryMv) * 0.001f * kBatteryDividerRatio;
  link.adc[kBatteryAdcIndex] =
      static_cast<uint16_t>(batteryAtAdcV / 5.0f * 1024.0f * Adc::kSamplesPerResult);
  for (uint8_t i = 0; i < 5; ++i) {
    link.adc[i] = static_cast<uint16_t>(m.waterRaw[i] * Adc::kSamplesPerResult);
  }
}

void applyRangefinder(const protocol::Rangefinder& m) {
  link.isRangefinderFitted = true;
  link.adc[kRangefinderAdcIndex] = drivers::AnalogRangefinder::rigOutputRaw(
      kRangefinderCurve, m.status, m.distanceMm, Adc::kSamplesPerResult);
}

void apply(const protocol::Frame& frame) {
  protocol::Message m;
  if (link.receiver.accept(frame, link.stepStartMs, m) != protocol::Error::None) {
    return;  // counted in the receiver's errors, reported in FirmwareStatus
  }
  switch (m.kind) {
    case protocol::MessageKind::ImuAccel:
      applyImuAccel(m.imuAccel);
      break;
    case protocol::MessageKind::ImuGyro:
      applyImuGyro(m.imuGyro);
      break;
    case protocol::MessageKind::EncoderCounts:
      applyEncoders(m.encoderCounts);
      break;
    case protocol::MessageKind::AdcBattery:
      applyAdc(m.adcBattery);
      break;
    case protocol::MessageKind::Rangefinder:
      applyRangefinder(m.rangefinder);
      break;
    case protocol::MessageKind::ControlCommand:
      if (!link.commands.push(m.controlCommand) && link.commandsDropped < 0xFFFFU) {
        ++link.commandsDropped;
      }
      break;
    default:
      break;  // radio packets: the HIL radio source is not built yet
  }
}

// Arms the step of a TimeSync: the frames before it are applied; the gate opens at Timer0's
// next compare B (openGate).
void armStep(const protocol::TimeSync& sync) {
  for (uint8_t i = 0; i < link.pendingCount; ++i) {
    apply(link.pending[i]);
  }
  link.pendingCount = 0;
  const uint8_t state = kernel::port::lockInterrupts();  // the gate's ISR reads what follows
  link.hasStarted = true;
  wdt_reset();
  link.overflowsSinceSync = 0;  // the rig is there: Timer2 may feed the watchdog again
  link.stepStartMs = sync.simTimeMs;
  ++pnHilSteps;
  link.ticksLeft = sync.stepMs == 0 ? 1 : sync.stepMs;
  link.framesThisStep = 0;
  link.step = StepState::Armed;
  const uint32_t worldMs = static_cast<uint32_t>(link.worldMs) + link.ticksLeft;
  link.worldMs = static_cast<uint16_t>(worldMs > 0xFFFFU ? 0xFFFFU : worldMs);
  kernel::port::restoreInterrupts(state);
}

// The MPU-6050 samples at the driver's rate (kControlLoopConfiguration: the 1-kHz gyro output
// over 1 + SMPLRT_DIV, 200 Hz), not at every frame the rig sends (1 kHz): every that many ticks
// the latest frames become a sample and its data-ready hook runs, as the native board's fake
// chip does (boards/native/board.cpp, runDevices). Called once per tick, in the gate.
constexpr uint8_t kImuSamplePeriodTicks =
    1U + drivers::mpu6050::kControlLoopConfiguration.sampleRateDivider;

void sampleImu() {
  if (!link.hasImu || ++link.ticksSinceImuSample < kImuSamplePeriodTicks) {
    return;
  }
  link.ticksSinceImuSample = 0;
  link.imu = link.imuIn;
  link.isImuUntaken = true;
  imuHook();  // the data-ready event: its task runs inside the tick, Timer1 counting
}

// Stops Timer1 where it runs free (from boot to the first gate opening), keeping its count.
void holdCycleCounter() {
  if (TCCR1B != 0) {
    link.cycles = kernel::port::cycles();
    TCCR1B = 0;
    TIFR1 = _BV(TOV1);
    kernel::port::detail::cycleCounterHigh = static_cast<uint16_t>(link.cycles >> 16);
  }
}

// The gate opens at a compare B, 8 Timer0 counts (512 cycles) before the tick compare A: the
// kernel's tick interrupt is let through (its flag, set at every compare while the gate was shut,
// cleared first), and Timer1, the kernel's cycle counter, starts from where the last step left it.
// Timer0 itself never stops: simavr 1.6 restarts a stopped timer from 0, loses a TCNT write made
// while it is stopped, and schedules the compares after a TCNT write wrongly (docs/simavr.md),
// so only Timer1's count is written, and only while it runs. Where this compare B came too
// late (another ISR held it past the tick compare) the step stays armed for the next one and
// the delay is counted: a tick of the step is never lost.
void openGate() {
  const uint8_t count = TCNT0;
  if (count < kGateCompare || count >= kTickCompare) {
    ++pnHilLateGates;
    return;
  }
  TIFR0 = _BV(OCF0A);
  TIMSK0 |= _BV(OCIE0A);
  TCCR1B = _BV(CS10);
  TCNT1 = static_cast<uint16_t>(link.cycles);
  kernel::port::detail::cycleCounterHigh = static_cast<uint16_t>(link.cycles >> 16);
  TIFR1 = _BV(TOV1);
  link.step = StepState::Running;
  sampleImu();
}

// The gate shuts at the compare B that ends the step's last tick: the kernel's tick is held
// back and Timer1 stops; cycles() has advanced exactly 16,000 a tick, whatever the rig's
// round trip.
void shutGate(uint16_t ticks) {
  TCCR1B = 0;
  TIMSK0 &= static_cast<uint8_t>(~_BV(OCIE0A));
  TIFR1 = _BV(TOV1);  // an overflow at the very end is in link.cycles already
  link.cycles += static_cast<uint32_t>(ticks) * kernel::port::kCyclesPerTick;
  kernel::port::detail::cycleCounterHigh = static_cast<uint16_t>(link.cycles >> 16);
  link.step = StepState::Waiting;
}

void onLine(slcan::LineKind kind) {
  if (kind == slcan::LineKind::Frame) {
    const protocol::Frame& frame = link.parser.frame();
    if (frame.id == protocol::kTimeSyncId) {
      protocol::Message m;
      if (link.receiver.accept(frame, link.stepStartMs, m) == protocol::Error::None &&
          m.kind == protocol::MessageKind::TimeSync && link.step == StepState::Waiting) {
        armStep(m.timeSync);
      }
      return;
    }
    if (link.pendingCount < kPendingFrames) {
      link.pending[link.pendingCount++] = frame;
    } else if (link.pendingDropped < 0xFFFFU) {
      ++link.pendingDropped;
    }
    return;
  }
  char reply[8];
  sendBytes(reply, slcan::reply(kind, reply));
}

// The lines in the receive ring, byte by byte through the SLCAN parser. Called from the RX ISR
// with interrupts off, never while it runs already; runs with them on and returns with them off
// once the ring is empty. Out of line: the ISR then saves only the call-clobbered registers.
__attribute__((noinline)) void handleLines() {
  for (;;) {
    uint8_t byte = 0;
    const bool isLost = isRxLost;
    if (isLost) {
      isRxLost = false;
    } else if (!rxRing.pop(byte)) {
      isHandlingLines = false;
      return;
    }
    sei();
    const slcan::LineKind kind = link.parser.feed(isLost ? 0x00 : byte);  // 0: spoils the line
    if (kind != slcan::LineKind::None) {
      onLine(kind);
      pnHilLastLineError = static_cast<uint8_t>(link.parser.lastError());
      pnHilBadLines = link.parser.badLines();
    }
    cli();
  }
}

int16_t dutyPermille(uint16_t counts, bool inA, bool inB) {
  if (!Motors::isArmed() || inA == inB) {
    return 0;
  }
  const int16_t magnitude = static_cast<int16_t>(static_cast<uint32_t>(counts) * 1000U / 799U);
  return inA ? magnitude : static_cast<int16_t>(-magnitude);
}

// The end of a step: the firmware's outputs as frames, TickAck last.
void endStep() {
  protocol::Frame frame;
  protocol::MotorCommand motors;
  using PwmA = avr::TimerPwmChannel<MotorTimer, avr::PwmChannel::A>;
  using PwmB = avr::TimerPwmChannel<MotorTimer, avr::PwmChannel::B>;
  using PwmC = avr::TimerPwmChannel<MotorTimer, avr::PwmChannel::C>;
  motors.motor0DutyPermille = dutyPermille(PwmA::duty(), Motor1InA::read(), Motor1InB::read());
  motors.motor1DutyPermille = dutyPermille(PwmB::duty(), Motor2InA::read(), Motor2InB::read());
  motors.motor2DutyPermille = dutyPermille(PwmC::duty(), Motor3InA::read(), Motor3InB::read());
  if (protocol::encode(motors, frame) == protocol::Error::None) {
    sendFrame(frame);
  }
  protocol::PumpCommand pump;
  const bool isPumping = PumpEnable::read() && (TCCR5B & (_BV(CS12) | _BV(CS11) | _BV(CS10))) != 0;
  pump.enabled = isPumping ? 1 : 0;
  pump.frequencyHz = isPumping ? static_cast<uint16_t>(250000UL / (ICR5 + 1UL) / 4UL) : 0;
  pump.amplitudeVpp = 0;
  if (isPumping) {
    const float millivolts = static_cast<float>(OCR3A) * 5000.0f / 1023.0f;
    const float vpp = 80.0f + (millivolts - 350.0f) * 170.0f / 950.0f;
    pump.amplitudeVpp = static_cast<uint8_t>(vpp < 0.0f ? 0.0f : (vpp > 250.0f ? 250.0f : vpp));
  }
  if (protocol::encode(pump, frame) == protocol::Error::None) {
    sendFrame(frame);
  }
  if (++link.ticksSinceStatus >= kStatusPeriodTicks) {
    link.ticksSinceStatus = 0;
    protocol::FirmwareStatus status;
    status.phase = 0;
    status.rna = 0;
    status.flags = 0;
    status.cpuLoadPercent = 0;
    status.lastAssertId = kernel::lastAssertId();
    const uint32_t errors = static_cast<uint32_t>(link.receiver.errors().total()) +
                            link.parser.badLines() + link.pendingDropped;
    status.protocolErrors = static_cast<uint16_t>(errors > 0xFFFFU ? 0xFFFFU : errors);
    if (protocol::encode(status, frame) == protocol::Error::None) {
      sendFrame(frame);
    }
  }
  protocol::TickAck ack;
  ack.simTimeMs = link.stepStartMs;
  ack.protocolVersion = protocol::kProtocolVersion;
  ack.framesSent = link.framesThisStep;
  if (protocol::encode(ack, frame) == protocol::Error::None) {
    sendFrame(frame);
  }
}

}  // namespace

// ---- Boot ------------------------------------------------------------------------------------
// The native board's boot takes world time: its host clock runs in lock-step from reset, and the
// app's boot loop waits for the MPU-6050 driver's start-up one millisecond at a time (probe,
// reset, the 100-ms reset wait, configuration and verification, the first sample: 115 ms with
// its fake chip), so its kernel ticks from the rig's 115th millisecond on. Here the kernel's
// clocks are the gate's, not the boot's; so that the firmware meets the same world at the same
// tick (the gyro calibration that the first move waits for is a test of the body's swing in a
// window of the kernel's time, docs/control.md), each call of the boot loop's Imu::update() is
// one lock-step millisecond of the world (its TimeSync answered with the outputs, still off),
// and the link-fed IMU reports Starting for the same 115 ms.
namespace {
constexpr uint16_t kImuStartupMs = 1 + 1 + 100 + 5 + 8;  // probe, reset, wait, configure, sample

bool isKernelTicking() { return (TCCR0B & (_BV(CS02) | _BV(CS01) | _BV(CS00))) != 0; }
}  // namespace

void Imu::update() {
  if (isKernelTicking()) {
    return;
  }
  for (;;) {
    cli();
    if (link.step == StepState::Armed) {
      break;
    }
    if (link.hasStarted && link.overflowsSinceSync >= kLinkLossOverflows) {
      sei();  // the rig has gone: the boot goes on by itself (the watchdog resets the MCU)
      return;
    }
    kernel::port::sleepUntilInterrupt();  // sei, sleep: the next TimeSync arms the step
  }
  link.ticksLeft = 0;
  link.step = StepState::Waiting;
  endStep();
  sei();
}

bool Imu::takeSample(drivers::mpu6050::ImuSample& sample) {
  const uint8_t state = SREG;
  cli();
  // Fresh only once per pair, as the chip's data-ready is: a rig that stops sending IMU frames
  // leaves the observer with stale samples, which it detects (docs/control.md).
  const bool isFresh = link.isImuUntaken;
  link.isImuUntaken = false;
  sample = link.imu;
  SREG = state;
  return isFresh;
}

drivers::mpu6050::Health Imu::health() const {
  return link.hasImu && link.worldMs >= kImuStartupMs ? drivers::mpu6050::Health::Ok
                                                      : drivers::mpu6050::Health::Starting;
}

template <uint8_t Wheel>
int32_t Encoder<Wheel>::count() {
  const uint8_t state = SREG;
  cli();
  const int32_t value = link.encoderCount[Wheel];
  SREG = state;
  return value;
}
template struct Encoder<0>;
template struct Encoder<1>;
template struct Encoder<2>;

uint16_t Adc::result(uint8_t index) {
  const uint8_t state = SREG;
  cli();
  const uint16_t value = index < sizeof link.adc / sizeof link.adc[0] ? link.adc[index] : 0;
  SREG = state;
  return value;
}

bool rangefinderFitted() { return link.isRangefinderFitted; }  // one byte: atomic

bool takeControlCommand(ControlCommandFrame& command) {
  const uint8_t state = SREG;
  cli();
  const bool isTaken = link.commands.pop(command);
  SREG = state;
  return isTaken;
}

void initialize(int, char**) {
  StatusLed::setOutput();
  Motors::initialize();
  PumpEnable::reset();
  PumpEnable::setOutput();
  RadioCs::set();
  RadioCs::setOutput();
  RadioReset::set();
  RadioReset::setOutput();
  MotorTimer::initialize();
  PumpAmplitudeTimer::initialize();
  PumpDac::initialize();
  RadioSpi::initialize();

  // UART0 at 1 Mbaud, 8N1, receive and transmit interrupts.
  UBRR0H = 0;
  UBRR0L = static_cast<uint8_t>(F_CPU / 8UL / kLinkBaud - 1UL);
  UCSR0A = _BV(U2X0);
  UCSR0C = _BV(UCSZ01) | _BV(UCSZ00);
  UCSR0B = _BV(RXEN0) | _BV(TXEN0) | _BV(RXCIE0);

  // The lock-step gate: Timer0's compare B, 8 counts before the kernel's tick compare, opens
  // and ends the steps; Timer2 feeds the watchdog until the rig's first TimeSync.
  OCR0B = kGateCompare;
  TIMSK0 |= _BV(OCIE0B);
  TCCR2A = 0;
  TCCR2B = _BV(CS22) | _BV(CS21) | _BV(CS20);  // clk/1024: overflow every 16.4 ms
  TIMSK2 = _BV(TOIE2);
  sei();
}

void attachRadioInterrupt(void (*isr)(void*), void* context) { radioHook = {isr, context}; }
void attachImuInterrupt(void (*isr)(void*), void* context) { imuHook = {isr, context}; }

void enableRadioInterrupt() {
  RadioIrq::setInput();
  avr::ExternalInterrupt<2>::enable(avr::Sense::FallingEdge);
}

uint8_t consoleWrite(const char*, uint8_t length) {
  link.consoleDropped = static_cast<uint16_t>(link.consoleDropped + length);
  return length;
}

}  // namespace board

ISR(USART0_RX_vect) {
  const uint8_t status = UCSR0A;
  const uint8_t byte = UDR0;
  if ((status & (_BV(FE0) | _BV(DOR0))) != 0) {
    ++pnHilUartErrors;
    if (!board::rxRing.push(0x00)) {  // a lost or broken byte spoils its line: counted there
      board::isRxLost = true;
    }
  }
  if (!board::rxRing.push(byte)) {
    ++pnHilUartErrors;
    board::isRxLost = true;
  }
  if (byte == '\r' && !board::isHandlingLines) {
    board::isHandlingLines = true;
    board::handleLines();
  }
}

ISR(USART0_UDRE_vect) {
  uint8_t byte;
  if (board::txRing.pop(byte)) {
    UDR0 = byte;
  } else {
    UCSR0B &= static_cast<uint8_t>(~_BV(UDRIE0));
  }
}

// 8 counts before each kernel tick compare (Timer0 runs from the kernel's startTick on, never
// stopped): the end of a tick of a running step, or the moment an armed step's gate opens. The
// last tick of a step shuts the gate until the next TimeSync and sends the step's frames.
ISR(TIMER0_COMPB_vect) {
  using board::StepState;
  switch (board::link.step) {
    case StepState::Running:
      if (board::link.ticksLeft > 1) {
        --board::link.ticksLeft;
        board::sampleImu();
        return;
      }
      board::link.ticksLeft = 0;
      board::shutGate(board::link.stepTicks);
      board::endStep();
      break;
    case StepState::Armed:
      board::holdCycleCounter();  // a TimeSync before the kernel's first tick
      board::link.stepTicks = board::link.ticksLeft;
      board::openGate();
      break;
    case StepState::Waiting:
      // The kernel enables its tick interrupt when it starts; it stays shut until a TimeSync.
      TIMSK0 &= static_cast<uint8_t>(~_BV(OCIE0A));
      board::holdCycleCounter();
      break;
  }
}

ISR(TIMER2_OVF_vect) {
  // The lock-step wait is not the firmware's fault: feed the watchdog while the rig is there
  // (or has not come yet), not once it has gone for kLinkLossOverflows.
  uint8_t overflows = board::link.overflowsSinceSync;
  if (!board::link.hasStarted || overflows < board::kLinkLossOverflows) {
    wdt_reset();
  }
  if (overflows < 255) {
    board::link.overflowsSinceSync = static_cast<uint8_t>(overflows + 1);
  }
}

ISR(INT2_vect) { board::radioHook(); }
