// hil/sil/report.hpp — the parts of a run's JSON report that the SIL runner (pipenav-sil) and the
// HIL rig (hil/pipenav-hil through the Python module's RigSession) share, so that the two give
// the same result for the same run: JSON text escaping and the verdict on the fittings passed.
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "hil/sim/world.hpp"

namespace hil::sil {

/// `text` as a JSON string, valid whatever the bytes: quotes and backslashes escaped, control
/// characters as \u00XX, a byte that is not part of valid UTF-8 as U+FFFD (a file name from the
/// command line can be anything).
std::string jsonString(const std::string& text);

/// A number, or null when there is none or it is not finite.
std::string jsonNumber(const std::optional<double>& value);

/// One failure per fitting the robot entered and did not pass: every outcome but `succeeded`,
/// and a fitting it was still inside when the run ended, e.g. "fitting tee1 (teeBranch):
/// misaligned, rotation error -3.65 deg, largest tilt 8.76 deg". A run passes only when the
/// robot got through every fitting it entered (docs/sil.md, "Report").
std::vector<std::string> fittingFailures(const sim::GroundTruth& truth);

}  // namespace hil::sil
