// drivers/encoder/quadrature.cpp — 4x quadrature decoding and speed (see quadrature.hpp).
// SPDX-License-Identifier: Apache-2.0
#include "drivers/encoder/quadrature.hpp"

namespace drivers {

void QuadratureDecoder::reset(bool channelA, bool channelB) {
  position_ = cyclePosition(channelA, channelB);
}

}  // namespace drivers
