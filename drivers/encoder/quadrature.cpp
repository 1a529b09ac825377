// drivers/encoder/quadrature.cpp — 4x quadrature decoding and speed (see quadrature.hpp).
// SPDX-License-Identifier: Apache-2.0
#include "drivers/encoder/quadrature.hpp"

namespace drivers {

void QuadratureDecoder::reset(bool channelA, bool channelB) {
  state_ = static_cast<uint8_t>((channelA ? 2U : 0U) | (channelB ? 1U : 0U));
}

}  // namespace drivers
