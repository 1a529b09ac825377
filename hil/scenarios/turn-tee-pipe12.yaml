# hil/scenarios/turn-tee-pipe12.yaml — the turn phase into the branch of a T-junction,
# 12-in run, 12-in branch (paper V.B, Fig. 21/22).
# SPDX-License-Identifier: Apache-2.0
#
# Water-filled pipe: 2 m of 12-in run, a tee whose branch (12 in) leaves to the right, 3 m of
# branch; the
# run goes on beyond the tee to a cap. The world lays the branch turn out as a 90-degree arc of
# 0.75 D (docs/world-model.md); the robot tracks 0.15 m/s and the turn command, with that
# geometry, goes when it reaches the tee (route distance 2.0 m: the rig stands in for the
# navigator). The azimuth is 90 deg: right, measured from up towards the robot's right. Speed
# metrics: 5..10 s, in the straight. Asserted in tests/target/test_control_sil.py.
name: turn-tee-pipe12
seed: 1
robot:
  startOffsetM: 0.5
  rollDeg: 90
network:
  fittings:
    - {id: launch, type: end}
    - {id: tee1, type: tee, branchDirection: right}
    - {id: branchCap, type: end}
    - {id: runCap, type: end}
  segments:
    - {id: s1, from: launch, to: tee1.a, lengthM: 2.0, diameterIn: 12, filled: true}
    - {id: s2, from: tee1.branch, to: branchCap, lengthM: 3.0, diameterIn: 12, filled: true}
    - {id: s3, from: tee1.b, to: runCap, lengthM: 3.0, diameterIn: 12, filled: true}
route:
  start: launch
  segments: [s1, s2]
control:
  durationS: 25
  commands:
    - {atS: 0.0, phase: trackSpeed, speedMps: 0.15}
    - {atRouteM: 2.0, phase: turn, turnAngleDeg: 90, turnAzimuthDeg: 90, pipeDiameterIn: 12,
       turnRadiusDiameters: 0.75}
  metrics: {steadyStateFromS: 5, steadyStateToS: 10}
