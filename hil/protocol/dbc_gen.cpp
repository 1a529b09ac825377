// hil/protocol/dbc_gen.cpp — host tool: prints the HIL frame set (frames.hpp) as a Vector CANdb++
// .dbc file for cantools, SavvyCAN, canmatrix and the like.
// SPDX-License-Identifier: Apache-2.0
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "link/frames.hpp"

namespace {

namespace protocol = hil::protocol;

const char* nodeName(protocol::Node node) {
  return node == protocol::Node::Rig ? "Rig" : "Firmware";
}

const char* receiverName(protocol::Node sender) {
  return sender == protocol::Node::Rig ? "Firmware" : "Rig";
}

// A .dbc string may not hold a double quote.
std::string quoted(const char* text) {
  std::string out = "\"";
  for (const char* c = text; *c != '\0'; ++c) {
    out += *c == '"' ? '\'' : *c;
  }
  return out + "\"";
}

// Physical limit raw * factor, printed without binary noise (16383 * 0.001 -> 16.383).
std::string physical(int64_t raw, const char* factor) {
  char text[40];
  std::snprintf(text, sizeof text, "%.12g",
                static_cast<double>(raw) * std::strtod(factor, nullptr));
  return text;
}

std::string elementName(const protocol::SignalInfo& signal, uint8_t element) {
  return signal.count == 1 ? std::string(signal.name) : signal.name + std::to_string(element);
}

std::string makeDbc() {
  std::ostringstream out;
  out << "VERSION \"pipenav-hil-protocol-" << unsigned{protocol::kProtocolVersion} << "\"\n\n\n";
  out << "NS_ :\n\tNS_DESC_\n\tCM_\n\tBA_DEF_\n\tBA_\n\tVAL_\n\tBA_DEF_DEF_\n\n";
  out << "BS_:\n\n";
  out << "BU_: Rig Firmware\n\n\n";
  for (const protocol::MessageInfo& message : protocol::kMessageInfo) {
    out << "BO_ " << message.id << ' ' << message.name << ": " << unsigned{message.maxDlc} << ' '
        << nodeName(message.sender) << '\n';
    for (int16_t row = 0; row < message.signalCount; ++row) {
      const protocol::SignalInfo& signal = protocol::kSignalInfo[message.firstSignal + row];
      for (uint8_t element = 0; element < signal.count; ++element) {
        out << " SG_ " << elementName(signal, element) << " : "
            << signal.startBit + element * signal.bitLength << '|' << unsigned{signal.bitLength}
            << "@1" << (signal.isSigned ? '-' : '+') << " (" << signal.factor << ",0) ["
            << physical(signal.rawMin, signal.factor) << '|'
            << physical(signal.rawMax, signal.factor) << "] " << quoted(signal.unit) << ' '
            << receiverName(message.sender) << '\n';
      }
    }
    out << '\n';
  }
  out << '\n';
  out << "CM_ "
      << quoted("pipenav HIL frame set, generated from drivers/link/include/link/frames.hpp")
      << ";\n";
  out << "CM_ BU_ Rig \"The Linux HIL rig: plant, world and radio-channel model\";\n";
  out << "CM_ BU_ Firmware \"The robot firmware (board, simavr or native)\";\n";
  for (const protocol::MessageInfo& message : protocol::kMessageInfo) {
    out << "CM_ BO_ " << message.id << ' ' << quoted(message.comment) << ";\n";
    for (int16_t row = 0; row < message.signalCount; ++row) {
      const protocol::SignalInfo& signal = protocol::kSignalInfo[message.firstSignal + row];
      for (uint8_t element = 0; element < signal.count; ++element) {
        out << "CM_ SG_ " << message.id << ' ' << elementName(signal, element) << ' '
            << quoted(signal.comment) << ";\n";
      }
    }
  }
  out << "BA_DEF_  \"BusType\" STRING ;\n";
  out << "BA_DEF_  \"ProtocolVersion\" INT 0 255;\n";
  out << "BA_DEF_DEF_  \"BusType\" \"CAN\";\n";
  out << "BA_DEF_DEF_  \"ProtocolVersion\" 0;\n";
  out << "BA_ \"BusType\" \"CAN\";\n";
  out << "BA_ \"ProtocolVersion\" " << unsigned{protocol::kProtocolVersion} << ";\n";
  return out.str();
}

}  // namespace

/// pipenav-dbc-gen [OUTPUT]: writes the .dbc to OUTPUT, or to standard output without one.
int main(int argc, char** argv) {
  if (argc > 2) {
    std::cerr << "usage: " << argv[0] << " [OUTPUT.dbc]\n";
    return 2;
  }
  const std::string dbc = makeDbc();
  if (argc == 1) {
    std::cout << dbc;
    return std::cout.good() ? 0 : 1;
  }
  std::ofstream file(argv[1], std::ios::binary);
  file << dbc;
  file.close();
  if (!file) {
    std::cerr << argv[0] << ": cannot write " << argv[1] << '\n';
    return 1;
  }
  return 0;
}
