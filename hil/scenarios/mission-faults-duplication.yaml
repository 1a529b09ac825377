# hil/scenarios/mission-faults-duplication.yaml — a mission fault scenario (docs/sil.md, "Mission
# faults"): 30 % of the packets received twice, each way (robot and relay nodes receiving).
# The network of every mission-faults file: a 45-degree bend (RNA 1), a tee passed along its
# run (RNA 2), a tee turned into (RNA 3), the end cap (RNA 4); mission map RNA = [1 2 3 4].
# SPDX-License-Identifier: Apache-2.0
name: mission-faults-duplication
seed: 2
robot: {startOffsetM: 0.5, rollDeg: 90, rangefinder: true}
waterQualityV: [1.10, 2.40, 0.90, 3.00, 1.60]
network:
  fittings:
    - {id: launch, type: end}
    - id: bend45
      type: bend
      angleDeg: 45
      direction: left
      radiusDiameters: 1.5
      relay: {rna: 1, burialDepthM: 0.9}
    - {id: tee1, type: tee, branchDirection: right, relay: {rna: 2, burialDepthM: 1.0}}
    - {id: tee2, type: tee, branchDirection: left, relay: {rna: 3, burialDepthM: 1.0}}
    - {id: endCap, type: end, relay: {rna: 4, burialDepthM: 0.9}}
    - {id: tee1Cap, type: end}
    - {id: tee2Cap, type: end}
  segments:
    - {id: s1, from: launch, to: bend45, lengthM: 5.0, diameterIn: 14, flowMps: -0.3}
    - {id: s2, from: bend45, to: tee1.a, lengthM: 5.0, diameterIn: 14, flowMps: -0.3}
    - {id: s3, from: tee1.b, to: tee2.a, lengthM: 5.0, diameterIn: 14, flowMps: -0.3}
    - {id: s4, from: tee2.branch, to: endCap, lengthM: 4.0, diameterIn: 14, flowMps: -0.1}
    - {id: tee1Spur, from: tee1.branch, to: tee1Cap, lengthM: 2.0, diameterIn: 14}
    - {id: tee2Spur, from: tee2.b, to: tee2Cap, lengthM: 2.0, diameterIn: 14}
route: {start: launch, segments: [s1, s2, s3, s4]}
faults:
  - {kind: radioDuplication, atS: 0, duplicateRate: 0.3, direction: both}
