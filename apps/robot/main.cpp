// apps/robot/main.cpp — the robot image: its board and one robot::App (apps/robot/app.hpp).
// SPDX-License-Identifier: Apache-2.0
#include "apps/robot/app.hpp"
#include "board.hpp"

robot::App robot::image;  // static: the whole firmware's RAM is known at link time

int main(int argc, char** argv) {
  board::initialize(argc, argv);
  robot::image.run();
  return 0;
}
