// apps/relay/main.cpp — the relay-node image: its board and one relay::App (apps/relay/app.hpp).
// SPDX-License-Identifier: Apache-2.0
#include "apps/relay/app.hpp"
#include "board.hpp"

relay::App relay::image;  // static: the whole firmware's RAM is known at link time

int main(int argc, char** argv) {
  board::initialize(argc, argv);
  relay::image.run();
  return 0;
}
