// tests/unit/apps/robot/stop_bench.cpp — pipenav-stop-bench: the stop error of the navigator's
// estimator against the naive "stop on first RNA heard" policy over seeded kinematic missions
// (mission_sim.hpp) of a scenario. Usage: pipenav-stop-bench [scenario.yaml] [--seeds A-B]
// [--no-rangefinder] [--pass-speed MPS] [--command-loss P] [--verbose]. Prints one summary line per
// policy. SPDX-License-Identifier: Apache-2.0
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "hil/sil/mission_sim.hpp"

namespace {

struct Summary {
  std::vector<double> absErrorsM;
  int runs = 0;
  int completed = 0;
  int fixes[3] = {0, 0, 0};
  double simS = 0.0;
};

void print(const char* policy, Summary& s) {
  std::vector<double>& e = s.absErrorsM;
  std::sort(e.begin(), e.end());
  double sum = 0.0;
  double squares = 0.0;
  for (double x : e) {
    sum += x;
    squares += x * x;
  }
  const std::size_t n = e.size();
  const double p95 = n == 0 ? 0.0 : e[std::min(n - 1, static_cast<std::size_t>(0.95 * n))];
  std::printf(
      "%-6s runs=%d completed=%d stops=%zu mean_abs_m=%.4f rms_m=%.4f p95_abs_m=%.4f "
      "worst_abs_m=%.4f fixes(odometry/rss_peak/rangefinder)=%d/%d/%d sim_s_mean=%.0f\n",
      policy, s.runs, s.completed, n, n ? sum / n : 0.0, n ? std::sqrt(squares / n) : 0.0, p95,
      n ? e.back() : 0.0, s.fixes[0], s.fixes[1], s.fixes[2], s.runs ? s.simS / s.runs : 0.0);
}

}  // namespace

int main(int argc, char** argv) {
  std::string file = std::string(PIPENAV_SOURCE_DIR) + "/hil/scenarios/mission-network.yaml";
  uint64_t first = 1;
  uint64_t last = 100;
  robot::test::MissionSimConfig base;
  bool verbose = false;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--seeds") == 0 && i + 1 < argc) {
      if (std::sscanf(argv[++i], "%lu-%lu", &first, &last) != 2 || last < first) {
        std::fprintf(stderr, "error: --seeds A-B\n");
        return 2;
      }
    } else if (std::strcmp(argv[i], "--verbose") == 0) {
      verbose = true;
    } else if (std::strcmp(argv[i], "--no-rangefinder") == 0) {
      base.rangefinder = false;
    } else if (std::strcmp(argv[i], "--pass-speed") == 0 && i + 1 < argc) {
      base.passSpeedMps = std::atof(argv[++i]);
      if (base.passSpeedMps < 0.01 || base.passSpeedMps > 0.3) {
        std::fprintf(stderr, "error: --pass-speed is 0.01..0.3 m/s\n");
        return 2;
      }
    } else if (std::strcmp(argv[i], "--command-loss") == 0 && i + 1 < argc) {
      base.commandLossProbability = std::atof(argv[++i]);
    } else if (argv[i][0] != '-') {
      file = argv[i];
    } else {
      std::fprintf(stderr, "error: unknown option %s\n", argv[i]);
      return 2;
    }
  }
  const auto loaded = hil::sim::loadScenario(file);
  if (!loaded) {
    std::fprintf(stderr, "error: %s\n", loaded.error().what());
    return 2;
  }
  std::printf("route_m=%.1f relay_nodes=%zu\n", loaded.value().network.routeLengthM(),
              loaded.value().network.missionMap().size());
  std::printf(
      "scenario=%s seeds=%lu-%lu rangefinder=%s rssi_noise_db=%.1f odometry_scale_sigma=%.3f\n",
      file.c_str(), static_cast<unsigned long>(first), static_cast<unsigned long>(last),
      base.rangefinder ? "yes" : "no", base.rssiNoiseDb, base.odometryScaleSigma);
  for (int naive = 0; naive < 2; ++naive) {
    Summary s;
    for (uint64_t seed = first; seed <= last; ++seed) {
      robot::test::MissionSimConfig config = base;
      config.seed = seed;
      config.naive = naive != 0;
      const robot::test::MissionSimResult r = robot::test::runMissionSim(loaded.value(), config);
      ++s.runs;
      s.completed += r.completed ? 1 : 0;
      if (!r.completed) {
        std::printf("  %s seed=%lu not completed: state=%d failure=%d after %zu stops\n",
                    naive ? "naive" : "ours", static_cast<unsigned long>(seed),
                    static_cast<int>(r.finalState), static_cast<int>(r.failure), r.stops.size());
      }
      s.simS += r.simTimeS;
      for (const robot::test::StopRecord& stop : r.stops) {
        s.absErrorsM.push_back(std::abs(stop.errorM));
        ++s.fixes[static_cast<int>(stop.fix)];
        if (verbose) {
          std::printf("  %s seed=%lu rna=%u fix=%d error_m=%+.4f\n", naive ? "naive" : "ours",
                      static_cast<unsigned long>(seed), stop.rna, static_cast<int>(stop.fix),
                      stop.errorM);
        }
      }
    }
    print(naive ? "naive" : "ours", s);
  }
  return 0;
}
