# hil/scenarios/turn-bend90.yaml — the turn phase, a 90-degree bend in a 14-in pipe
# (paper V.B, Fig. 21/22).
# SPDX-License-Identifier: Apache-2.0
#
# 14-in pipe, dry: 2 m straight, a 90-degree bend to the left (1.5 D centreline), 3 m straight.
# The robot tracks 0.15 m/s from 0.5 m; the turn command, with the bend's geometry, goes when
# the robot reaches the bend (route distance 2.0 m: the rig stands in for the navigator). The
# azimuth is -90 deg: left, measured from up towards the robot's right. Speed metrics: 5..10 s, in
# the straight. Asserted in tests/target/test_control_sil.py.
name: turn-bend90
seed: 1
robot:
  startOffsetM: 0.5
  rollDeg: 90
network:
  fittings:
    - {id: launch, type: end}
    - {id: bend1, type: bend, angleDeg: 90, direction: left, radiusDiameters: 1.5}
    - {id: cap, type: end}
  segments:
    - {id: s1, from: launch, to: bend1, lengthM: 2.0, diameterIn: 14}
    - {id: s2, from: bend1, to: cap, lengthM: 3.0, diameterIn: 14}
route:
  start: launch
  segments: [s1, s2]
control:
  durationS: 25
  commands:
    - {atS: 0.0, phase: trackSpeed, speedMps: 0.15}
    - {atRouteM: 2.0, phase: turn, turnAngleDeg: 90, turnAzimuthDeg: -90, pipeDiameterIn: 14,
       turnRadiusDiameters: 1.5}
  metrics: {steadyStateFromS: 5, steadyStateToS: 10}
