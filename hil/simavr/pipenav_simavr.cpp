// hil/simavr/pipenav_simavr.cpp — runs an AVR image in simavr for a bounded simulated time, with
// UART0 captured (or on a pseudo-terminal) and RAM read back by ELF symbol.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Its own program because libsimavr is GPLv3; nothing else in pipenav links it.
// Usage: pipenav-simavr IMAGE.elf [--seconds S] [--uart-out FILE] [--timestamps] [--pty|--link-pty]
//                       [--uart-in TEXT] [--uart-in-file FILE] [--adc CHANNEL=MILLIVOLTS]...
//                       [--uart-in-at S] [--read SYMBOL]... [--mpu6050] [--mpu6050-clock-ppm P]
//                       [--encoders EDGES_PER_S] [--encoders-from S]
//                       [--profile-from S] [--time FUNCTION]... [--hot N] [--stack]
//   --timestamps    prefix each UART0 line with the simulated time in seconds
//   --uart-in       bytes for UART0's receiver, sent 10 ms after reset (simavr paces them)
//   --uart-in-file  the bytes of FILE for UART0's receiver, after --uart-in's, the same way
//   --uart-in-at    when the UART input starts, in simulated seconds (default 0.01)
//   --adc         a constant voltage on an ADC input (0..15), in mV
//   --mpu6050     an MPU-6050 at rest at TWI address 0x68, data-ready INT on PB4 (robot board)
//   --mpu6050-clock-ppm  its sample clock's error against the nominal rate, in ppm (default 0:
//                 the samples keep the phase against the AVR's ticks that boot gave them)
//   --encoders    quadrature edges on the robot board's three encoders, per wheel per second
//   --encoders-from  when the edges start, in simulated seconds (default 0.01)
//   --profile-from  from S seconds on, count the cycles asleep, in each ISR and in the rest
//   --time        time every run of FUNCTION (an ELF function symbol, mangled or C++ name, e.g.
//                 __vector_21): cycles from its first instruction until it returns, interrupts
//                 that land in it included; prints count, min, median, max (scripts/analyze)
//   --hot N       at the end, the N functions that took the most cycles awake, by the PC each
//                 instruction ran at (interrupt handlers' cycles where they ran), with shares
//   --stack       at the end, the stack's depth: the painted high-water mark (the lowest byte
//                 between _end and RAMEND that no longer holds boot.S's paint) and the lowest SP
//                 seen after any instruction
// SIGTERM ends the run where it is, with the same report (state=terminated, exit status 0): a
// lock-step rig stops the runner that way and still gets --read, --profile-from and --time.
// Exit status: 0 the time limit was reached (or SIGTERM); 1 the firmware stopped (sleep with
// interrupts off) or crashed; 2 bad arguments or an unreadable image.
#include <cxxabi.h>
#include <fcntl.h>
#include <gelf.h>
#include <libelf.h>
#include <sys/stat.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>
#include <vector>

extern "C" {
#include <simavr/avr_adc.h>
#include <simavr/avr_uart.h>
#include <simavr/parts/uart_pty.h>
#include <simavr/sim_avr.h>
#include <simavr/sim_elf.h>
#include <simavr/sim_io.h>
}

#include "hil/simavr/mpu6050_model.hpp"
#include "link/frames.hpp"

namespace {

struct Symbol {
  std::string name;       // as in the ELF (mangled)
  std::string demangled;  // C++ name, or the same as name
  uint32_t address = 0;
  uint32_t size = 0;
};

constexpr uint32_t kDataSpaceOffset = 0x800000;  // avr-gcc places SRAM at 0x800000 in the ELF

[[noreturn]] void usage(const char* problem) {
  std::fprintf(stderr,
               "pipenav-simavr: %s\n"
               "usage: pipenav-simavr IMAGE.elf [--seconds S] [--uart-out FILE] [--timestamps]"
               " [--pty] [--uart-in TEXT] [--uart-in-file FILE] [--uart-in-at S]"
               " [--adc CHANNEL=MILLIVOLTS]..."
               " [--read SYMBOL]... [--mpu6050] [--mpu6050-clock-ppm P]"
               " [--encoders EDGES_PER_S] [--encoders-from S]"
               " [--profile-from S]"
               " [--time FUNCTION]... [--hot N] [--stack]\n",
               problem);
  std::exit(2);
}

/// Longest run and latest time an option may name: a simulated day.
constexpr double kMaxSeconds = 86400.0;

// `text` as a whole finite decimal number in [min, max] into `value`; false for "nan", "inf",
// "1e999", "2x", " 3", "0x10", an empty text or a value outside the range.
bool parseNumber(const char* text, double min, double max, double& value) {
  if (*text == '\0' || std::strspn(text, "0123456789+-.eE") != std::strlen(text)) {
    return false;
  }
  char* end = nullptr;
  errno = 0;
  const double parsed = std::strtod(text, &end);
  if (end == text || *end != '\0' || errno == ERANGE || !std::isfinite(parsed) || parsed < min ||
      parsed > max) {
    return false;
  }
  value = parsed;
  return true;
}

// `text` as a whole decimal integer in [min, max] (no sign other than '-', no spaces).
bool parseInteger(const std::string& text, long min, long max, long& value) {
  if (text.empty() || text.find_first_not_of("-0123456789") != std::string::npos) {
    return false;
  }
  char* end = nullptr;
  errno = 0;
  const long parsed = std::strtol(text.c_str(), &end, 10);
  if (*end != '\0' || errno == ERANGE || parsed < min || parsed > max) {
    return false;
  }
  value = parsed;
  return true;
}

enum class SymbolKind { Data, Function, Any };

// Symbols of the image from its symbol table: variables in data space, functions in flash, or
// any symbol (for _end).
std::vector<Symbol> readSymbols(const char* path, SymbolKind kind) {
  std::vector<Symbol> symbols;
  if (elf_version(EV_CURRENT) == EV_NONE) {
    return symbols;
  }
  const int fd = open(path, O_RDONLY);
  if (fd < 0) {
    return symbols;
  }
  Elf* elf = elf_begin(fd, ELF_C_READ, nullptr);
  for (Elf_Scn* scn = nullptr; elf != nullptr && (scn = elf_nextscn(elf, scn)) != nullptr;) {
    GElf_Shdr header;
    if (gelf_getshdr(scn, &header) == nullptr || header.sh_type != SHT_SYMTAB) {
      continue;
    }
    Elf_Data* data = elf_getdata(scn, nullptr);
    const size_t count = header.sh_entsize == 0 ? 0 : header.sh_size / header.sh_entsize;
    for (size_t i = 0; data != nullptr && i < count; ++i) {
      GElf_Sym sym;
      if (gelf_getsym(data, static_cast<int>(i), &sym) == nullptr) {
        continue;
      }
      const bool isData =
          GELF_ST_TYPE(sym.st_info) == STT_OBJECT && sym.st_value >= kDataSpaceOffset;
      const bool isFunction =
          GELF_ST_TYPE(sym.st_info) == STT_FUNC && sym.st_value < kDataSpaceOffset;
      if ((kind == SymbolKind::Data && !isData) || (kind == SymbolKind::Function && !isFunction)) {
        continue;
      }
      Symbol s;
      s.name = elf_strptr(elf, header.sh_link, sym.st_name);
      int status = 0;
      char* demangled = abi::__cxa_demangle(s.name.c_str(), nullptr, nullptr, &status);
      s.demangled = status == 0 && demangled != nullptr ? demangled : s.name;
      std::free(demangled);
      s.address = static_cast<uint32_t>(isData || sym.st_value >= kDataSpaceOffset
                                            ? sym.st_value - kDataSpaceOffset
                                            : sym.st_value);
      s.size = static_cast<uint32_t>(sym.st_size);
      symbols.push_back(s);
    }
  }
  if (elf != nullptr) {
    elf_end(elf);
  }
  close(fd);
  return symbols;
}

FILE* uartOut = nullptr;
avr_t* simulated = nullptr;
bool stampLines = false;
bool isLineStart = true;

// --link-pty: UART0 bridged to a pseudo-terminal by this thread alone (uart_pty's thread hands
// bytes over only on the UART's XON events, which a firmware waiting for the rig with its
// timers stopped never causes). Output is queued here and written, input read and fed into the
// UART's FIFO as it has room, every kLinkPollCycles of simulated time.
int linkPtyFd = -1;
std::string linkPtyOut;
// Turns: from a TickAck line the firmware sent (its step is over) until the next byte from the
// pty, and before the first one, the firmware waits for the rig: that sleep is paced to the
// wall clock from the turn's start (a slow rig is silence to the firmware's link watchdog, as
// on a bench). In the firmware's own turn (bytes crossing the UART, its tick, the lock-step
// gate's wait) sleep may run up to kFirmwareTurnLeadS ahead of the wall clock, so a step goes
// as fast as the host allows, but a firmware that never answers does not race through
// simulated days.
constexpr double kFirmwareTurnLeadS = 0.05;
bool isRigsTurn = true;
bool hasTurnBegun = true;   // the pacing's origin is to be taken
std::string linkLineStart;  // the first characters of the output line being sent

void onUartByte(avr_irq_t*, uint32_t value, void*) {
  const int byte = static_cast<int>(value & 0xFF);
  if (linkPtyFd >= 0) {
    linkPtyOut.push_back(static_cast<char>(byte));
    if (byte == '\r') {
      char tickAck[8];
      std::snprintf(tickAck, sizeof tickAck, "t%03X", hil::protocol::kTickAckId);
      if (linkLineStart == tickAck) {
        isRigsTurn = true;
        hasTurnBegun = true;
      }
      linkLineStart.clear();
    } else if (linkLineStart.size() < 4) {
      linkLineStart.push_back(static_cast<char>(byte));
    }
    return;
  }
  if (stampLines && isLineStart && byte != '\n') {
    std::fprintf(uartOut, "[%10.6f] ", static_cast<double>(simulated->cycle) / 16e6);
    isLineStart = false;
  }
  std::fputc(byte, uartOut);
  if (byte == '\n') {
    isLineStart = true;
  }
}

void ignoreSigint(int) {}

volatile std::sig_atomic_t isTerminated = 0;
void onSigterm(int) { isTerminated = 1; }

// UART0's model, for the fill of its receive FIFO: simavr sets DOR and drops a byte raised on
// UART_IRQ_INPUT while the FIFO (uart_fifo, 64 entries, one kept free) is full, so the runner
// hands bytes over only while there is room, and the FIFO drains at the baud rate as the
// firmware reads UDR0.
avr_uart_t* findUart0(avr_t* avr) {
  for (avr_io_t* io = avr->io_port; io != nullptr; io = io->next) {
    if (io->kind != nullptr && std::strcmp(io->kind, "uart") == 0 &&
        reinterpret_cast<avr_uart_t*>(io)->name == '0') {
      return reinterpret_cast<avr_uart_t*>(io);
    }
  }
  return nullptr;
}

bool isInputFifoFull(const avr_uart_t& uart) {
  const unsigned next = (uart.input.write + 1U) & (uart_fifo_fifo_size - 1U);
  return uart.input.read == next;
}

bool readFile(const char* path, std::string& bytes) {
  FILE* file = std::fopen(path, "rb");
  if (file == nullptr) {
    return false;
  }
  char chunk[4096];
  std::size_t got = 0;
  while ((got = std::fread(chunk, 1, sizeof chunk, file)) > 0) {
    bytes.append(chunk, got);
  }
  const bool isOk = std::ferror(file) == 0;
  std::fclose(file);
  return isOk;
}

// simavr logs to stdout, where the UART bytes go: its messages go to stderr instead, each
// distinct one once (a model gap such as an unsupported timer mode repeats on every access),
// with the repeat counts at the end of the run.
std::map<std::string, unsigned long> logCounts;

void logToStderr(avr_t*, const int level, const char* format, va_list arguments) {
  if (level > LOG_WARNING) {
    return;
  }
  char message[256];
  std::vsnprintf(message, sizeof message, format, arguments);
  if (logCounts[message]++ == 0) {
    std::fprintf(stderr, "simavr: %s", message);
  }
}

void printLogRepeats() {
  for (const auto& entry : logCounts) {
    if (entry.second > 1) {
      std::fprintf(stderr, "simavr: %lu x %s", entry.second, entry.first.c_str());
    }
  }
}

// simavr's default sleep handler waits on the wall clock to pace the simulation to real time;
// the runner wants simulated time only, as fast as the host goes.
// It also counts the cycles the core spends asleep (howLong, plus the one simavr adds).
uint64_t sleptCycles = 0;
void skipSleep(avr_t*, avr_cycle_count_t howLong) { sleptCycles += howLong + 1; }

// Where the simulated CPU's cycles went, from the model's own state: asleep, inside an interrupt
// handler (by vector, from simavr's stack of running vectors), or neither (main and tasks). Each
// avr_run() call is one instruction, possibly followed by a sleep (counted by skipSleep) and the
// entry into an interrupt; its cycles other than sleep go to the context it started in, so an
// interrupt's entry counts where it interrupted.
struct CycleProfile {
  uint64_t startCycle = 0;
  uint64_t sleeping = 0;
  uint64_t main = 0;
  std::map<int, uint64_t> isrByVector;
  std::map<int, uint64_t> entriesByVector;
};

// ATmega2560 vector numbers (datasheet table 14-1) of the vectors the images use.
const char* vectorName(int vector) {
  switch (vector) {
    case 3:
      return "INT2";
    case 4:
      return "INT3";
    case 5:
      return "INT4";
    case 6:
      return "INT5";
    case 9:
      return "PCINT0";
    case 11:
      return "PCINT2";
    case 15:
      return "TIMER2_OVF";
    case 20:
      return "TIMER1_OVF";
    case 21:
      return "TIMER0_COMPA";
    case 22:
      return "TIMER0_COMPB";
    case 25:
      return "USART0_RX";
    case 26:
      return "USART0_UDRE";
    case 29:
      return "ADC";
    case 39:
      return "TWI";
    default:
      return nullptr;
  }
}

void printProfile(const CycleProfile& profile, uint64_t endCycle) {
  const double total = static_cast<double>(endCycle - profile.startCycle);
  if (total <= 0.0) {
    return;
  }
  uint64_t isr = 0;
  for (const auto& entry : profile.isrByVector) {
    isr += entry.second;
  }
  std::fprintf(stderr,
               "profile from_s=%.3f to_s=%.3f sleep_pct=%.2f busy_pct=%.2f isr_pct=%.2f "
               "main_pct=%.2f\n",
               static_cast<double>(profile.startCycle) / 16e6, static_cast<double>(endCycle) / 16e6,
               100.0 * profile.sleeping / total, 100.0 - 100.0 * profile.sleeping / total,
               100.0 * isr / total, 100.0 * profile.main / total);
  for (const auto& [vector, cycles] : profile.isrByVector) {
    const char* name = vectorName(vector);
    const auto entries = profile.entriesByVector.find(vector);
    const uint64_t count = entries == profile.entriesByVector.end() ? 0 : entries->second;
    std::fprintf(stderr, "profile_isr vector=%d name=%s pct=%.2f per_s=%.0f mean_cyc=%.0f\n",
                 vector, name != nullptr ? name : "?", 100.0 * cycles / total, count * 16e6 / total,
                 count == 0 ? 0.0 : static_cast<double>(cycles) / count);
  }
}

// Runs of one function, from its entry (the PC at its first instruction) to its return (a `ret`
// or `reti` that leaves the SP above the one at entry). Nested runs (recursion, or an ISR that
// calls it again) are kept on a stack. Only a return closes a run: avr-gcc's epilogues write SPH
// before SPL, so between the two the SP can read up to 255 bytes too high, and a rule on the SP
// alone ended a caller's run inside every callee whose frame crossed a 256-byte page.
struct FunctionTimer {
  std::string name;
  std::vector<std::pair<uint16_t, uint64_t>> open;  // (SP at entry, cycle at entry)
  std::vector<uint64_t> runs;                       // cycles of each completed run
};

// The instruction at flash word `word` is `ret` (0x9508) or `reti` (0x9518).
bool isReturn(const avr_t& avr, uint32_t word) {
  const uint32_t byte = word * 2U;
  if (byte + 1U > avr.flashend) {
    return false;
  }
  const uint16_t opcode = static_cast<uint16_t>(avr.flash[byte] | (avr.flash[byte + 1U] << 8));
  return opcode == 0x9508U || opcode == 0x9518U;
}

void printTimers(const std::vector<FunctionTimer>& timers) {
  for (const FunctionTimer& t : timers) {
    std::vector<uint64_t> sorted = t.runs;
    std::sort(sorted.begin(), sorted.end());
    const unsigned long long count = sorted.size();
    unsigned long long total = 0;
    for (uint64_t c : sorted) {
      total += c;
    }
    std::fprintf(stderr,
                 "time function=%s count=%llu min_cyc=%llu median_cyc=%llu max_cyc=%llu "
                 "total_cyc=%llu\n",
                 t.name.c_str(), count,
                 count == 0 ? 0ULL : static_cast<unsigned long long>(sorted.front()),
                 count == 0 ? 0ULL : static_cast<unsigned long long>(sorted[(count - 1) / 2]),
                 count == 0 ? 0ULL : static_cast<unsigned long long>(sorted.back()), total);
  }
}

// Cycles by function: each PC's cycles go to the function symbol that contains it.
void printHot(std::vector<Symbol> functions, const std::vector<uint64_t>& cyclesAtPc,
              uint64_t totalCycles, std::size_t count) {
  std::sort(functions.begin(), functions.end(),
            [](const Symbol& a, const Symbol& b) { return a.address < b.address; });
  std::vector<std::pair<uint64_t, const Symbol*>> byFunction;

  for (std::size_t i = 0; i < functions.size(); ++i) {
    const Symbol& f = functions[i];
    const uint32_t end =
        f.size != 0 ? f.address + f.size
                    : (i + 1 < functions.size() ? functions[i + 1].address : f.address + 2);
    uint64_t sum = 0;
    for (uint32_t word = f.address / 2; word < end / 2 && word < cyclesAtPc.size(); ++word) {
      sum += cyclesAtPc[word];
    }
    if (sum != 0) {
      byFunction.emplace_back(sum, &f);
    }
  }

  if (std::getenv("PIPENAV_SIMAVR_HOT_PCS") != nullptr) {  // instruction level, for tuning
    std::vector<std::pair<uint64_t, uint32_t>> pcs;
    for (uint32_t word = 0; word < cyclesAtPc.size(); ++word) {
      if (cyclesAtPc[word] != 0) {
        pcs.emplace_back(cyclesAtPc[word], word * 2);
      }
    }
    std::sort(pcs.begin(), pcs.end(),
              [](const auto& a, const auto& b) { return a.first > b.first; });
    for (std::size_t i = 0; i < pcs.size() && i < count; ++i) {
      std::fprintf(stderr, "hot pc=0x%x cycles=%llu\n", pcs[i].second,
                   static_cast<unsigned long long>(pcs[i].first));
    }
  }
  std::sort(byFunction.begin(), byFunction.end(),
            [](const auto& a, const auto& b) { return a.first > b.first; });
  for (std::size_t i = 0; i < byFunction.size() && i < count; ++i) {
    std::fprintf(
        stderr, "hot function=%s cycles=%llu pct=%.2f\n", byFunction[i].second->demangled.c_str(),
        static_cast<unsigned long long>(byFunction[i].first),
        100.0 * static_cast<double>(byFunction[i].first) / static_cast<double>(totalCycles));
  }
}

uint16_t stackPointer(const avr_t* avr) {
  return static_cast<uint16_t>(avr->data[0x5D] | (avr->data[0x5E] << 8));  // SPL, SPH
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    usage("no image given");
  }
  const char* image = argv[1];
  double seconds = 1.0;
  const char* uartPath = nullptr;
  bool usePty = false;
  bool useLinkPty = false;
  std::vector<std::string> reads;
  std::string uartInput;
  const char* uartInputPath = nullptr;
  std::vector<std::pair<int, uint32_t>> adcInputs;  // (channel, millivolts)
  double uartInputAtS = 0.01;
  bool withMpu6050 = false;
  double mpu6050ClockPpm = 0.0;
  double encoderEdgesPerSecond = 0.0;
  double encodersFromS = 0.0;
  double profileFromS = -1.0;
  std::vector<std::string> timed;
  bool reportStack = false;
  long hotCount = 0;
  for (int i = 2; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--seconds" && i + 1 < argc) {
      if (!parseNumber(argv[++i], 1e-6, kMaxSeconds, seconds)) {
        usage("--seconds needs a number of seconds in [1e-6, 86400]");
      }
    } else if (arg == "--uart-out" && i + 1 < argc) {
      uartPath = argv[++i];
    } else if (arg == "--timestamps") {
      stampLines = true;
    } else if (arg == "--link-pty") {
      useLinkPty = true;
    } else if (arg == "--pty") {
      usePty = true;
    } else if (arg == "--uart-in" && i + 1 < argc) {
      uartInput = argv[++i];
    } else if (arg == "--uart-in-file" && i + 1 < argc) {
      uartInputPath = argv[++i];
    } else if (arg == "--adc" && i + 1 < argc) {
      const std::string spec = argv[++i];
      const std::size_t equals = spec.find('=');
      long channel = -1;
      long millivolts = -1;
      if (equals == std::string::npos || !parseInteger(spec.substr(0, equals), 0, 15, channel) ||
          !parseInteger(spec.substr(equals + 1), 0, 5000, millivolts)) {
        usage("--adc needs CHANNEL=MILLIVOLTS with CHANNEL 0..15 and 0..5000 mV");
      }
      adcInputs.emplace_back(static_cast<int>(channel), static_cast<uint32_t>(millivolts));
    } else if (arg == "--uart-in-at" && i + 1 < argc) {
      if (!parseNumber(argv[++i], 0.01, kMaxSeconds, uartInputAtS)) {
        usage("--uart-in-at needs a time in seconds in [0.01, 86400]");
      }
    } else if (arg == "--mpu6050") {
      withMpu6050 = true;
    } else if (arg == "--mpu6050-clock-ppm" && i + 1 < argc) {
      if (!parseNumber(argv[++i], -50000.0, 50000.0, mpu6050ClockPpm)) {
        usage("--mpu6050-clock-ppm needs a clock error in ppm, -50000..50000");
      }
    } else if (arg == "--encoders" && i + 1 < argc) {
      if (!parseNumber(argv[++i], -100000.0, 100000.0, encoderEdgesPerSecond)) {
        usage("--encoders needs edges per second per wheel, -100000..100000 (0 = none)");
      }
    } else if (arg == "--encoders-from" && i + 1 < argc) {
      if (!parseNumber(argv[++i], 0.0, kMaxSeconds, encodersFromS)) {
        usage("--encoders-from needs a time in seconds in [0, 86400]");
      }
    } else if (arg == "--profile-from" && i + 1 < argc) {
      if (!parseNumber(argv[++i], 0.0, kMaxSeconds, profileFromS)) {
        usage("--profile-from needs a time in seconds in [0, 86400]");
      }
    } else if (arg == "--time" && i + 1 < argc) {
      timed.emplace_back(argv[++i]);
    } else if (arg == "--hot" && i + 1 < argc) {
      char* end = nullptr;
      hotCount = std::strtol(argv[++i], &end, 10);
      if (*end != '\0' || hotCount < 1 || hotCount > 1000) {
        usage("--hot needs a count 1..1000");
      }
    } else if (arg == "--stack") {
      reportStack = true;
    } else if (arg == "--read" && i + 1 < argc) {
      reads.emplace_back(argv[++i]);
    } else {
      usage(("unknown argument " + arg).c_str());
    }
  }

  if (uartInputPath != nullptr && !readFile(uartInputPath, uartInput)) {
    std::fprintf(stderr, "pipenav-simavr: cannot read %s\n", uartInputPath);
    return 2;
  }

  avr_global_logger_set(&logToStderr);
  elf_firmware_t firmware;
  std::memset(&firmware, 0, sizeof firmware);
  struct stat imageInfo = {};
  // simavr "reads" a directory as an empty image and then runs erased flash until it crashes.
  if (stat(image, &imageInfo) != 0 || !S_ISREG(imageInfo.st_mode)) {
    std::fprintf(stderr, "pipenav-simavr: cannot read %s: not a regular file\n", image);
    return 2;
  }
  if (elf_read_firmware(image, &firmware) != 0) {
    std::fprintf(stderr, "pipenav-simavr: cannot read %s as an AVR ELF image\n", image);
    return 2;
  }
  const std::vector<Symbol> symbols = readSymbols(image, SymbolKind::Data);
  std::vector<const Symbol*> wanted;
  for (const std::string& name : reads) {
    const Symbol* found = nullptr;
    for (const Symbol& s : symbols) {
      if (s.name == name || s.demangled == name) {
        found = &s;
      }
    }
    if (found == nullptr) {
      std::fprintf(stderr, "pipenav-simavr: no variable named %s in %s\n", name.c_str(), image);
      return 2;
    }
    wanted.push_back(found);
  }
  // Flash word address -> index + 1 of the timer of the function starting there (0: none).
  std::vector<FunctionTimer> timers;
  std::vector<uint16_t> timerAt;
  if (!timed.empty()) {
    const std::vector<Symbol> functions = readSymbols(image, SymbolKind::Function);
    timerAt.assign(0x20000, 0);
    for (const std::string& name : timed) {
      const Symbol* found = nullptr;
      for (const Symbol& s : functions) {
        if (s.name == name || s.demangled == name) {
          found = &s;
        }
      }
      if (found == nullptr || found->address / 2 >= timerAt.size()) {
        std::fprintf(stderr, "pipenav-simavr: no function named %s in %s\n", name.c_str(), image);
        return 2;
      }
      if (timerAt[found->address / 2] == 0) {
        timers.push_back({name, {}, {}});
        timerAt[found->address / 2] = static_cast<uint16_t>(timers.size());
      }
    }
  }
  uint32_t stackEnd = 0;  // _end: the first byte the paint covers
  if (reportStack) {
    for (const Symbol& s : readSymbols(image, SymbolKind::Any)) {
      if (s.name == "_end") {
        stackEnd = s.address;
      }
    }
    if (stackEnd == 0) {
      std::fprintf(stderr, "pipenav-simavr: no _end symbol in %s for --stack\n", image);
      return 2;
    }
  }

  avr_t* avr = avr_make_mcu_by_name("atmega2560");
  if (avr == nullptr) {
    std::fprintf(stderr, "pipenav-simavr: this libsimavr has no atmega2560 core\n");
    return 2;
  }
  avr_init(avr);
  simulated = avr;
  avr->frequency = 16000000;
  avr->sleep = &skipSleep;
  // The Mega's AVCC and AREF are the 5 V rail; the ADC model needs them to convert.
  avr->vcc = 5000;
  avr->avcc = 5000;
  avr->aref = 5000;
  avr_load_firmware(avr, &firmware);

  // simavr's own UART printing would mix with ours: turn it off.
  uint32_t flags = 0;
  avr_ioctl(avr, AVR_IOCTL_UART_GET_FLAGS('0'), &flags);
  flags &= ~static_cast<uint32_t>(AVR_UART_FLAG_STDIO | AVR_UART_FLAG_POLL_SLEEP);
  avr_ioctl(avr, AVR_IOCTL_UART_SET_FLAGS('0'), &flags);

  uartOut = uartPath == nullptr ? stdout : std::fopen(uartPath, "wb");
  if (uartOut == nullptr) {
    std::fprintf(stderr, "pipenav-simavr: cannot write %s\n", uartPath);
    return 2;
  }
  avr_irq_register_notify(avr_io_getirq(avr, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUTPUT),
                          &onUartByte, nullptr);

  for (const auto& [channel, millivolts] : adcInputs) {
    avr_raise_irq(avr_io_getirq(avr, AVR_IOCTL_ADC_GETIRQ, ADC_IRQ_ADC0 + channel), millivolts);
  }

  // Devices of the robot board (boards/robot_mega2560/board.hpp): the IMU's INT on PB4 (D10), the
  // encoders' A channels on PE4, PE5, PD3 and B channels on PK0..PK2.
  static pnsim::SimavrMpu6050 imu;
  if (withMpu6050) {
    imu.attach(avr, 0x68, 'B', 4, mpu6050ClockPpm);
  }
  static pnsim::SimavrEncoders encoders;
  if (encoderEdgesPerSecond != 0.0) {
    const pnsim::SimavrEncoders::Channel pins[3][2] = {
        {{'E', 4}, {'K', 0}}, {{'E', 5}, {'K', 1}}, {{'D', 3}, {'K', 2}}};
    encoders.attach(avr, pins, encoderEdgesPerSecond, encodersFromS);
  }

  int linkPtySlaveFd = -1;
  if (useLinkPty) {
    linkPtyFd = posix_openpt(O_RDWR | O_NOCTTY | O_NONBLOCK);
    const char* name = linkPtyFd >= 0 && grantpt(linkPtyFd) == 0 && unlockpt(linkPtyFd) == 0
                           ? ptsname(linkPtyFd)
                           : nullptr;
    linkPtySlaveFd = name != nullptr ? open(name, O_RDWR | O_NOCTTY) : -1;
    if (linkPtySlaveFd < 0) {
      std::fprintf(stderr, "pipenav-simavr: cannot make a pseudo-terminal\n");
      return 2;
    }
    termios t;
    if (tcgetattr(linkPtySlaveFd, &t) == 0) {
      cfmakeraw(&t);
      tcsetattr(linkPtySlaveFd, TCSANOW, &t);
    }
    std::fprintf(stderr, "uart0-pty %s\n", name);
  }
  static uart_pty_t pty;
  if (usePty) {
    // uart_pty_stop ends its thread with SIGINT, which would otherwise end this process.
    std::signal(SIGINT, &ignoreSigint);
    uart_pty_init(avr, &pty);
    uart_pty_connect(&pty, '0');
    std::fprintf(stderr, "uart0-pty %s\n", pty.port[0].slavename);
  }

  const uint64_t limit = static_cast<uint64_t>(seconds * 16e6);
  int state = cpu_Running;
  // UART input goes in 10 ms after reset (or at --uart-in-at), once the firmware has had time to
  // enable its receiver (simavr drops bytes that arrive before).
  // More bytes than its FIFO holds are fed as the FIFO frees up, checked after every
  // instruction.
  const auto uartInputCycle = static_cast<uint64_t>(uartInputAtS * 16e6);
  const avr_uart_t* uart0 = findUart0(avr);
  if (uart0 == nullptr && !uartInput.empty()) {
    std::fprintf(stderr, "pipenav-simavr: this libsimavr has no UART0 to feed\n");
    return 2;
  }
  avr_irq_t* uartInputIrq = avr_io_getirq(avr, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_INPUT);
  std::size_t uartInputSent = 0;
  const bool isProfiling = profileFromS >= 0.0;
  uint16_t lowestSp = 0x21FF;                                       // RAMEND: nothing pushed yet
  std::vector<uint64_t> cyclesAtPc(hotCount > 0 ? 0x20000 : 0, 0);  // by flash word
  CycleProfile profile;
  profile.startCycle = static_cast<uint64_t>(profileFromS * 16e6);
  constexpr uint64_t kLinkPollCycles = 1600;  // 100 us
  uint64_t nextLinkPoll = 0;
  std::string linkPtyIn;
  std::size_t linkPtyInSent = 0;
  auto turnWall = std::chrono::steady_clock::now();  // the turn began (wall clock, slept)
  uint64_t turnSlept = 0;
  std::signal(SIGTERM, &onSigterm);
  while (avr->cycle < limit && isTerminated == 0) {
    if (linkPtyFd >= 0 && avr->cycle >= nextLinkPoll) {
      nextLinkPoll = avr->cycle + kLinkPollCycles;
      if (!linkPtyOut.empty()) {
        const ssize_t n = write(linkPtyFd, linkPtyOut.data(), linkPtyOut.size());
        if (n > 0) {
          linkPtyOut.erase(0, static_cast<std::size_t>(n));
        }
      }
      if (linkPtyInSent == linkPtyIn.size()) {
        char buffer[512];
        const ssize_t n = read(linkPtyFd, buffer, sizeof buffer);
        linkPtyIn.assign(buffer, n > 0 ? static_cast<std::size_t>(n) : 0U);
        linkPtyInSent = 0;
        if (n > 0 && isRigsTurn) {
          isRigsTurn = false;
          hasTurnBegun = true;
        }
      }
    }
    // In the rig's turn, sleep no faster than the wall clock: a firmware waiting for the rig
    // (lock-step) sleeps from timer to timer, which simavr skips in no time, so a slow answer
    // from the rig would look like seconds of silence to the firmware's link watchdog. Its
    // running time is not paced (the simulation runs as fast as it can), and its sleep in its
    // own turn only past kFirmwareTurnLeadS.
    if (linkPtyFd >= 0 && avr->state == cpu_Sleeping) {
      const auto now = std::chrono::steady_clock::now();
      if (hasTurnBegun) {
        hasTurnBegun = false;
        turnWall = now;
        turnSlept = sleptCycles;
      }
      const double wallS = std::chrono::duration<double>(now - turnWall).count() +
                           (isRigsTurn ? 0.0 : kFirmwareTurnLeadS);
      if (static_cast<double>(sleptCycles - turnSlept) / 16e6 > wallS) {
        usleep(100);
        nextLinkPoll = 0;  // and look at the pty again right away
        continue;
      }
    }
    // Only once the firmware has enabled its receiver (UCSR0B.RXEN0): simavr drops bytes that
    // arrive before, and the rig may write as soon as the pty exists.
    constexpr uint16_t kUcsr0b = 0xC1;
    constexpr uint8_t kRxen0 = 1U << 4;
    while (linkPtyInSent < linkPtyIn.size() && uart0 != nullptr && !isInputFifoFull(*uart0) &&
           (avr->data[kUcsr0b] & kRxen0) != 0) {
      avr_raise_irq(uartInputIrq, static_cast<uint8_t>(linkPtyIn[linkPtyInSent++]));
    }
    while (uartInputSent < uartInput.size() && avr->cycle >= uartInputCycle &&
           !isInputFifoFull(*uart0)) {
      avr_raise_irq(uartInputIrq, static_cast<uint8_t>(uartInput[uartInputSent++]));
    }
    const uint64_t before = avr->cycle;
    const uint64_t sleptBefore = sleptCycles;
    const bool wasSleeping = avr->state == cpu_Sleeping;
    const uint8_t depth = avr->interrupts.running_ptr;
    const int vector = depth == 0 ? -1 : avr->interrupts.running[depth - 1]->vector;
    const uint32_t pcBefore = avr->pc / 2;
    state = avr_run(avr);
    if (hotCount > 0 && !wasSleeping && pcBefore < cyclesAtPc.size()) {
      cyclesAtPc[pcBefore] += avr->cycle - before - (sleptCycles - sleptBefore);
    }
    if (!timers.empty()) {
      const uint16_t sp = stackPointer(avr);
      const bool returned = isReturn(*avr, pcBefore);
      for (FunctionTimer& t : timers) {
        while (returned && !t.open.empty() && sp > t.open.back().first) {
          t.runs.push_back(avr->cycle - t.open.back().second);
          t.open.pop_back();
        }
      }
      const uint32_t word = avr->pc / 2;
      if (word < timerAt.size() && timerAt[word] != 0) {
        FunctionTimer& t = timers[timerAt[word] - 1U];
        if (t.open.empty() || t.open.back().first != sp) {  // not a loop back to the entry
          t.open.emplace_back(sp, avr->cycle);
        }
      }
    }
    if (reportStack) {
      const uint16_t sp = stackPointer(avr);
      if (sp < lowestSp && sp >= 0x200) {
        lowestSp = sp;
      }
    }
    if (isProfiling && before >= profile.startCycle) {
      const uint64_t slept = sleptCycles - sleptBefore;
      const uint64_t spent = avr->cycle - before - slept;
      profile.sleeping += slept;
      if (wasSleeping) {
        profile.sleeping += spent;
      } else if (vector >= 0) {
        profile.isrByVector[vector] += spent;
      } else {
        profile.main += spent;
      }
      const uint8_t depthAfter = avr->interrupts.running_ptr;
      if (depthAfter > depth) {
        ++profile.entriesByVector[avr->interrupts.running[depthAfter - 1]->vector];
      }
    }
    if (state == cpu_Done || state == cpu_Crashed) {
      break;
    }
  }
  std::fflush(uartOut);
  if (usePty) {
    uart_pty_stop(&pty);
  }

  for (const Symbol* s : wanted) {
    uint64_t value = 0;
    for (uint32_t b = 0; b < s->size && b < 8; ++b) {
      value |= static_cast<uint64_t>(avr->data[s->address + b]) << (8 * b);
    }
    std::fprintf(stderr, "read %s=%llu\n", s->demangled.c_str(),
                 static_cast<unsigned long long>(value));
  }
  if (withMpu6050) {
    std::fprintf(stderr, "mpu6050 samples=%u transactions=%u\n", imu.samples(), imu.transactions());
  }
  if (encoderEdgesPerSecond != 0.0) {
    std::fprintf(stderr, "encoders edges=%llu\n",
                 static_cast<unsigned long long>(encoders.edges()));
  }
  if (isProfiling) {
    printProfile(profile, avr->cycle);
  }
  printTimers(timers);
  if (hotCount > 0) {
    printHot(readSymbols(image, SymbolKind::Function), cyclesAtPc, avr->cycle,
             static_cast<std::size_t>(hotCount));
  }
  if (reportStack) {
    constexpr uint32_t kRamEnd = 0x21FF;
    constexpr uint8_t kStackPaint = 0xC5;  // kernel::port::boot::kStackPaint
    uint32_t lowestUsed = kRamEnd + 1;
    for (uint32_t a = stackEnd; a <= kRamEnd; ++a) {
      if (avr->data[a] != kStackPaint) {
        lowestUsed = a;
        break;
      }
    }
    std::fprintf(stderr, "stack painted_bytes=%u used_bytes=%u sp_min_used_bytes=%u\n",
                 kRamEnd + 1 - stackEnd, kRamEnd + 1 - lowestUsed, kRamEnd - lowestSp);
  }
  printLogRepeats();
  const char* stateName = state == cpu_Crashed ? "crashed"
                          : state == cpu_Done  ? "stopped"
                          : isTerminated != 0  ? "terminated"
                                               : "limit";
  std::fprintf(stderr, "simavr cycles=%llu state=%s\n", static_cast<unsigned long long>(avr->cycle),
               stateName);
  if (uartOut != stdout) {
    std::fclose(uartOut);
  }
  return avr->cycle >= limit || (isTerminated != 0 && state != cpu_Done && state != cpu_Crashed)
             ? 0
             : 1;
}
