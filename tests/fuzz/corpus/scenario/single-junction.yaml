# hil/scenarios/single-junction.yaml — the seed paper's experiment (V-C): a 14-in PVC pipe on
# the bench, empty of water, one relay node (RNA 1) at the junction at its end; the mission map
# is RNA = [1]. The pipe is dry, so the radio reaches the whole pipe (the paper's limitation).
# SPDX-License-Identifier: Apache-2.0
name: single-junction
seed: 7
robot:
  startOffsetM: 0.3
  rollDeg: 90
  # Tilted like Table III iteration 1, mapped by axis as in table3-1.yaml: the paper's
  # phi0 = +14 deg (about y) is the world's psiDeg, its psi0 = -15 deg (about z) the phiDeg.
  psiDeg: 14
  phiDeg: -15
  rangefinder: true
network:
  fittings:
    - {id: launch, type: end}
    - id: junction
      type: tee
      branchDirection: right
      relay: {rna: 1, burialDepthM: 0.0}
    - {id: runCap, type: end}
    - {id: branchCap, type: end}
  segments:
    - {id: pipe, from: launch, to: junction.a, lengthM: 3.0, diameterIn: 14, filled: false}
    - {id: run, from: junction.b, to: runCap, lengthM: 0.5, diameterIn: 14, filled: false}
    - {id: branch, from: junction.branch, to: branchCap, lengthM: 1.0, diameterIn: 14, filled: false}
route:
  start: launch
  segments: [pipe, branch]
