// tests/target/host/control_trace_replay.cpp — replays a recorded control trace
// (control_trace_recorder) through the motion controller and prints each step's duties: built
// twice, against the product sources (Real float, Duty fixed point) and against the same sources
// compiled in double (PIPENAV_CONTROL_DOUBLE_REFERENCE), for the double-precision reference in
// tests/target/test_control_trace.py (docs/control.md, "AVR cost").
// SPDX-License-Identifier: Apache-2.0
//
// Usage: control_trace_replay TRACE   Output: one line per step, "k duty0 duty1 duty2 arm phase"
// with the duties as %.9g (float) or %.17g (double reference) decimal.
#include <cstdio>
#include <vector>

#include "apps/robot/control/motion_controller.hpp"
#include "tests/target/avr/control_trace_frame.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: control_trace_replay TRACE\n");
    return 2;
  }
  FILE* file = std::fopen(argv[1], "rb");
  if (file == nullptr) {
    std::fprintf(stderr, "control_trace_replay: cannot read %s\n", argv[1]);
    return 1;
  }
  std::vector<uint8_t> data;
  uint8_t buffer[4096];
  size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, file)) > 0) {
    data.insert(data.end(), buffer, buffer + n);
  }
  std::fclose(file);
  // Header: "PNCTRACE", uint16 version, uint16 steps, uint8 frame bytes, uint8 record bytes.
  if (data.size() < 14 || data[12] != robot::trace::kInputFrameBytes) {
    std::fprintf(stderr, "control_trace_replay: %s is not a control trace\n", argv[1]);
    return 1;
  }
  const unsigned steps = data[10] | (data[11] << 8);
  const size_t stride = data[12] + data[13];
  if (data.size() < 14 + steps * stride) {
    std::fprintf(stderr, "control_trace_replay: %s is truncated\n", argv[1]);
    return 1;
  }
  robot::MotionController controller;
  robot::ControlInputs in;
  for (unsigned k = 0; k < steps; ++k) {
    const uint8_t* frame = data.data() + 14 + k * stride;
    robot::trace::decodeInputs(frame, in);
    const robot::ControlOutputs out = controller.step(in, 0.005f);
    std::printf("%u %.9g %.9g %.9g %d %d\n", k, static_cast<double>(out.duty[0]),
                static_cast<double>(out.duty[1]), static_cast<double>(out.duty[2]),
                out.armBridges ? 1 : 0, static_cast<int>(out.phase));
  }
  return 0;
}
