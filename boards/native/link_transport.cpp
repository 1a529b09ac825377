// boards/native/link_transport.cpp — SLCAN and SocketCAN transports of the native board and the
// lock-step pacing by TimeSync frames (see link_transport.hpp, docs/hil-rig.md).
// SPDX-License-Identifier: Apache-2.0
#include "link_transport.hpp"

#include <errno.h>
#include <fcntl.h>
#include <linux/can.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <poll.h>
#include <stdlib.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <termios.h>
#include <time.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>

#include "board.hpp"
#include "kernel/port.hpp"
#include "kernel/port/host/virtual_clock.hpp"
#include "link/slcan.hpp"

namespace board {
namespace link {
namespace {

namespace protocol = hil::protocol;
namespace slcan = hil::protocol::slcan;

int64_t wallNowUs() {
  timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<int64_t>(ts.tv_sec) * 1000000 + ts.tv_nsec / 1000;
}

// Waits for `fd` to be readable at most `timeoutMs` (poll semantics: 0 = do not wait).
int waitReadable(int fd, int timeoutMs) {
  pollfd p = {fd, POLLIN, 0};
  int r;
  do {
    r = poll(&p, 1, timeoutMs);
  } while (r < 0 && errno == EINTR);
  if (r < 0) {
    return -1;
  }
  if (r > 0 && (p.revents & (POLLERR | POLLNVAL)) != 0) {
    return -1;
  }
  return r > 0 ? 1 : 0;
}

bool writeAll(int fd, const char* data, size_t length) {
  while (length > 0) {
    const ssize_t n = write(fd, data, length);
    if (n < 0) {
      if (errno == EINTR) {
        continue;
      }
      if (errno == EAGAIN) {
        pollfd p = {fd, POLLOUT, 0};
        poll(&p, 1, 100);
        continue;
      }
      return false;
    }
    data += n;
    length -= static_cast<size_t>(n);
  }
  return true;
}

speed_t baudConstant(long baud) {
  switch (baud) {
    case 115200:
      return B115200;
    case 230400:
      return B230400;
    case 500000:
      return B500000;
    case 1000000:
      return B1000000;
    case 2000000:
      return B2000000;
    default:
      return B0;
  }
}

// SLCAN over a tty: a pty this process made (it holds the slave open too, so the rig may
// open and close it without the master seeing a hang-up) or a serial device.
class SlcanTransport : public Transport {
 public:
  SlcanTransport(int fd, int heldSlaveFd, std::string peer)
      : fd_(fd), heldSlaveFd_(heldSlaveFd), peer_(std::move(peer)) {}
  ~SlcanTransport() override {
    close(fd_);
    if (heldSlaveFd_ >= 0) {
      close(heldSlaveFd_);
    }
  }

  bool send(const protocol::Frame& frame) override {
    if (!parser_.isOpen()) {
      return true;  // a closed channel sends nothing (Lawicel); the rig opens it with O
    }
    if (out_.size() + slcan::kMaxFrameLineBytes > kOutLimit && !flush()) {
      return false;
    }
    char line[slcan::kMaxFrameLineBytes];
    out_.append(line, slcan::formatFrame(frame, line));
    return true;
  }

  bool flush() override {
    const bool ok = writeAll(fd_, out_.data(), out_.size());
    out_.clear();
    return ok;
  }

  int receive(protocol::Frame& frame, int timeoutMs) override {
    const int64_t deadlineUs = wallNowUs() + static_cast<int64_t>(timeoutMs) * 1000;
    for (;;) {
      while (inPos_ < inLength_) {
        const slcan::LineKind kind = parser_.feed(in_[inPos_++]);
        if (kind == slcan::LineKind::Frame) {
          frame = parser_.frame();
          return 1;
        }
        if (kind != slcan::LineKind::None) {
          char reply[8];
          out_.append(reply, slcan::reply(kind, reply));
          if (!flush()) {
            return -1;
          }
        }
      }
      const int64_t leftUs = deadlineUs - wallNowUs();
      const int ready = waitReadable(fd_, leftUs > 0 ? static_cast<int>((leftUs + 999) / 1000) : 0);
      if (ready < 0) {
        return -1;
      }
      if (ready == 0) {
        return 0;
      }
      const ssize_t n = read(fd_, in_, sizeof in_);
      if (n < 0 && (errno == EINTR || errno == EAGAIN)) {
        continue;
      }
      if (n <= 0) {
        return -1;
      }
      inLength_ = static_cast<size_t>(n);
      inPos_ = 0;
    }
  }

  uint32_t transportErrors() const override { return parser_.badLines(); }
  std::string peerName() const override { return peer_; }

 private:
  static constexpr size_t kOutLimit = 4096;
  int fd_;
  int heldSlaveFd_;
  std::string peer_;
  slcan::Parser parser_;
  std::string out_;
  uint8_t in_[4096];
  size_t inLength_ = 0;
  size_t inPos_ = 0;
};

class SocketCanTransport : public Transport {
 public:
  SocketCanTransport(int fd, std::string name) : fd_(fd), name_(std::move(name)) {}
  ~SocketCanTransport() override { close(fd_); }

  bool send(const protocol::Frame& frame) override {
    can_frame out;
    std::memset(&out, 0, sizeof out);
    out.can_id = frame.id;
    out.can_dlc = frame.dlc;
    std::memcpy(out.data, frame.data, frame.dlc);
    for (;;) {
      const ssize_t n = write(fd_, &out, sizeof out);
      if (n == static_cast<ssize_t>(sizeof out)) {
        return true;
      }
      if (n < 0 && (errno == EINTR || errno == ENOBUFS || errno == EAGAIN)) {
        pollfd p = {fd_, POLLOUT, 0};
        poll(&p, 1, 10);
        continue;
      }
      return false;
    }
  }

  bool flush() override { return true; }

  int receive(protocol::Frame& frame, int timeoutMs) override {
    const int ready = waitReadable(fd_, timeoutMs);
    if (ready <= 0) {
      return ready;
    }
    can_frame in;
    const ssize_t n = read(fd_, &in, sizeof in);
    if (n != static_cast<ssize_t>(sizeof in)) {
      return -1;
    }
    if ((in.can_id & (CAN_EFF_FLAG | CAN_RTR_FLAG | CAN_ERR_FLAG)) != 0 || in.can_dlc > 8) {
      ++refused_;  // no extended, remote or error frames in this protocol
      return 0;
    }
    frame.id = static_cast<uint16_t>(in.can_id & CAN_SFF_MASK);
    frame.dlc = in.can_dlc;
    std::memset(frame.data, 0, sizeof frame.data);
    std::memcpy(frame.data, in.data, in.can_dlc);
    return 1;
  }

  uint32_t transportErrors() const override { return refused_; }
  std::string peerName() const override { return name_; }

 private:
  int fd_;
  std::string name_;
  uint32_t refused_ = 0;
};

std::unique_ptr<Transport> openPty(std::string& error) {
  const int master = posix_openpt(O_RDWR | O_NOCTTY);
  if (master < 0 || grantpt(master) != 0 || unlockpt(master) != 0) {
    error = std::string("cannot make a pseudo-terminal: ") + std::strerror(errno);
    return nullptr;
  }
  const char* name = ptsname(master);
  const std::string path = name != nullptr ? name : "";
  const int slave = open(path.c_str(), O_RDWR | O_NOCTTY);
  if (slave < 0) {
    error = "cannot open " + path + ": " + std::strerror(errno);
    close(master);
    return nullptr;
  }
  termios t;
  if (tcgetattr(slave, &t) == 0) {
    cfmakeraw(&t);  // no echo, no line discipline: the bytes as sent
    tcsetattr(slave, TCSANOW, &t);
  }
  return std::unique_ptr<Transport>(new SlcanTransport(master, slave, path));
}

std::unique_ptr<Transport> openSerial(const std::string& spec, std::string& error) {
  std::string path = spec;
  long baud = 1000000;
  const size_t at = spec.rfind('@');
  if (at != std::string::npos) {
    path = spec.substr(0, at);
    char* end = nullptr;
    baud = std::strtol(spec.c_str() + at + 1, &end, 10);
    if (*end != '\0' || baudConstant(baud) == B0) {
      error = "unsupported baud rate in '" + spec + "' (115200, 230400, 500000, 1000000, 2000000)";
      return nullptr;
    }
  }
  const int fd = open(path.c_str(), O_RDWR | O_NOCTTY);
  if (fd < 0) {
    error = "cannot open the serial device " + path + ": " + std::strerror(errno);
    return nullptr;
  }
  termios t;
  if (tcgetattr(fd, &t) == 0) {
    cfmakeraw(&t);
    cfsetispeed(&t, baudConstant(baud));
    cfsetospeed(&t, baudConstant(baud));
    tcsetattr(fd, TCSANOW, &t);
  }
  return std::unique_ptr<Transport>(new SlcanTransport(fd, -1, path));
}

std::unique_ptr<Transport> openSocketCan(const std::string& name, std::string& error) {
  const int fd = socket(PF_CAN, SOCK_RAW, CAN_RAW);
  if (fd < 0) {
    error = std::string("no SocketCAN in this kernel (socket(AF_CAN): ") + std::strerror(errno) +
            "); run under scripts/with-vcan";
    return nullptr;
  }
  ifreq ifr;
  std::memset(&ifr, 0, sizeof ifr);
  if (name.empty() || name.size() >= sizeof ifr.ifr_name) {
    error = "bad SocketCAN interface name '" + name + "'";
    close(fd);
    return nullptr;
  }
  std::strncpy(ifr.ifr_name, name.c_str(), sizeof ifr.ifr_name - 1);
  if (ioctl(fd, SIOCGIFINDEX, &ifr) < 0) {
    error = "no SocketCAN interface '" + name + "' (" + std::strerror(errno) + ")";
    close(fd);
    return nullptr;
  }
  sockaddr_can address;
  std::memset(&address, 0, sizeof address);
  address.can_family = AF_CAN;
  address.can_ifindex = ifr.ifr_ifindex;
  if (bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) < 0) {
    error = "cannot bind to '" + name + "': " + std::strerror(errno);
    close(fd);
    return nullptr;
  }
  return std::unique_ptr<Transport>(new SocketCanTransport(fd, name));
}

// ---- Lock-step pacing --------------------------------------------------------------------
struct Wire {
  std::unique_ptr<Transport> transport;
  WireCounters counters = {0, 0, 0, 0, 0};
  uint32_t stepStartMs = 0;
  uint32_t stepEndMs = 0;   // the firmware may run to here before its TickAck
  uint32_t lastSyncMs = 0;  // simulated time of the latest TimeSync taken
  bool isRealTime = false;  // mode 1, or the link was lost: paced by the wall clock
  bool isLost = false;
  int64_t realTimeOriginUs = 0;
  uint32_t realTimeOriginMs = 0;
};

Wire& wire() {
  static Wire w;  // the board's one link; goes into the board instance with the native board's
  return w;       // other state when that becomes an object
}

uint32_t nowMs() {
  return static_cast<uint32_t>(kernel::port::host::nowCycles() /
                               (kernel::port::kCyclesPerSecond / 1000U));
}

void loseLink(Wire& w, const char* why) {
  if (!w.isLost) {
    w.isLost = true;
    ++w.counters.linkLosses;
    setMotorInterlock(true);
    std::fprintf(stderr, "native: rig link lost at %u ms: %s; motors cut\n", nowMs(), why);
  }
}

void enterRealTime(Wire& w, uint32_t atMs) {
  w.isRealTime = true;
  w.realTimeOriginUs = wallNowUs();
  w.realTimeOriginMs = atMs;
}

// Takes one frame; true when it was the TimeSync that starts the step at `dueMs`.
bool take(Wire& w, const protocol::Frame& frame, uint32_t dueMs) {
  ++w.counters.framesReceived;
  deliver(frame, dueMs);
  protocol::TimeSync sync;
  if (!takeTimeSync(sync)) {
    return false;
  }
  ++w.counters.timeSyncs;
  if (sync.mode == 1) {  // real time: a sign of life, the clock is the wall's
    w.lastSyncMs = dueMs;
    if (!w.isRealTime) {
      enterRealTime(w, dueMs);
    }
    return false;
  }
  if (w.isRealTime || sync.simTimeMs != dueMs) {
    ++w.counters.outOfStepSyncs;  // stale, duplicated, or after the link was lost
    return false;
  }
  w.stepStartMs = sync.simTimeMs;
  w.stepEndMs = sync.simTimeMs + (sync.stepMs == 0 ? 1U : sync.stepMs);
  w.lastSyncMs = dueMs;
  return true;
}

// Lock-step: waits for the TimeSync of `dueMs`, delivering what comes before it.
void waitForStep(Wire& w, uint32_t dueMs, int waitMs) {
  const int64_t deadlineUs = wallNowUs() + static_cast<int64_t>(waitMs) * 1000;
  for (;;) {
    const int64_t leftUs = deadlineUs - wallNowUs();
    protocol::Frame frame;
    const int r = w.transport->receive(frame, leftUs > 0 ? static_cast<int>(leftUs / 1000) : 0);
    if (r < 0) {
      loseLink(w, "the transport closed");
      enterRealTime(w, dueMs);
      return;
    }
    if (r == 0) {
      std::fprintf(stderr,
                   "native: no TimeSync for %u ms within %d ms wall; running on in real time\n",
                   dueMs, waitMs);
      enterRealTime(w, dueMs);
      return;
    }
    if (take(w, frame, dueMs)) {
      return;
    }
  }
}

// Real time: takes what comes until the wall clock reaches `dueMs`.
void paceRealTime(Wire& w, uint32_t dueMs) {
  const int64_t dueUs =
      w.realTimeOriginUs + static_cast<int64_t>(dueMs - w.realTimeOriginMs) * 1000;
  for (;;) {
    const int64_t leftUs = dueUs - wallNowUs();
    if (leftUs <= 0) {
      return;
    }
    protocol::Frame frame;
    const int r = w.transport->receive(frame, static_cast<int>((leftUs + 999) / 1000));
    if (r < 0) {
      loseLink(w, "the transport closed");
      usleep(static_cast<useconds_t>(leftUs));
      return;
    }
    if (r > 0) {
      take(w, frame, dueMs);
    }
  }
}

void sendFrames(Wire& w, uint32_t tickMs, bool isStepEnd) {
  protocol::Frame out[64];
  const uint8_t count = collect(out, sizeof out / sizeof out[0], tickMs);
  for (uint8_t i = 0; i < count; ++i) {
    if (out[i].id == protocol::kTickAckId) {
      if (!isStepEnd) {
        continue;  // one TickAck per step, for the TimeSync that started it
      }
      // In lock-step it answers the step's TimeSync; in real time it carries the tick's time.
      protocol::TickAck ack;
      if (!w.isRealTime && protocol::decode(out[i], ack) == protocol::Error::None) {
        ack.simTimeMs = w.stepStartMs;
        protocol::encode(ack, out[i]);
      }
    }
    if (!w.transport->send(out[i])) {
      loseLink(w, "the transport closed");
      return;
    }
    ++w.counters.framesSent;
  }
  if (!w.transport->flush()) {
    loseLink(w, "the transport closed");
  }
}

// At every millisecond boundary of virtual time (the board's rig clock).
void onMillisecond(void*) {
  Wire& w = wire();
  const uint32_t now = nowMs();
  sendFrames(w, now - 1, w.isRealTime || now >= w.stepEndMs);
  if (w.isRealTime) {
    paceRealTime(w, now);
  } else if (now >= w.stepEndMs) {
    waitForStep(w, now, kSyncWaitMs);
  }
  if (now - w.lastSyncMs >= kLinkLossMs) {
    loseLink(w, "no TimeSync");
  } else if (w.isLost && !w.isRealTime) {
    w.isLost = false;  // not reached today: a lost lock-step link stays in real time
    setMotorInterlock(false);
  }
  setTransportErrors(w.transport->transportErrors());
}

}  // namespace

std::unique_ptr<Transport> openTransport(const std::string& spec, std::string& error) {
  if (spec == "slcan:pty") {
    return openPty(error);
  }
  if (spec.compare(0, 6, "slcan:") == 0 && spec.size() > 6) {
    return openSerial(spec.substr(6), error);
  }
  if (spec.compare(0, 10, "socketcan:") == 0 && spec.size() > 10) {
    return openSocketCan(spec.substr(10), error);
  }
  error = "unknown link '" + spec + "' (slcan:pty, slcan:DEVICE[@BAUD], socketcan:IFACE)";
  return nullptr;
}

void runOverTransport(std::unique_ptr<Transport> transport) {
  Wire& w = wire();
  w.transport = std::move(transport);
  std::fprintf(stderr, "native: link %s\n", w.transport->peerName().c_str());
  std::fflush(stderr);
  setRigClock(&onMillisecond, nullptr);
  waitForStep(w, 0, kFirstSyncWaitMs);
}

WireCounters wireCounters() { return wire().counters; }

}  // namespace link
}  // namespace board
