# tests/unit/hil/sim/data/control-turn-angle.yaml — broken on purpose: a 200-degree turn.
# SPDX-License-Identifier: Apache-2.0
name: control-turn-angle
network:
  fittings:
    - {id: launch, type: end}
    - {id: cap, type: end}
  segments:
    - {id: main, from: launch, to: cap, lengthM: 5.0, diameterIn: 14}
route:
  start: launch
  segments: [main]
control:
  commands:
    - {atS: 0.0, phase: trackSpeed, speedMps: 0.2}
    - {atS: 3.0, phase: turn, turnAngleDeg: 200, turnAzimuthDeg: 90, pipeDiameterIn: 14,
       turnRadiusDiameters: 1.5}
