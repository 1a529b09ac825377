// apps/robot/main.cpp — the robot image: its board and one robot::App (apps/robot/app.hpp).
// SPDX-License-Identifier: Apache-2.0
#include "apps/robot/app.hpp"
#include "board.hpp"

namespace {

robot::App app;  // static: the whole firmware's RAM is known at link time

}  // namespace

int main(int argc, char** argv) {
  board::initialize(argc, argv);
  app.run();
  return 0;
}
