# hil/scenarios/turn-wye-pipe14-branch10.yaml — the turn phase into the branch of a wye,
# 14-in run, 10-in branch.
# SPDX-License-Identifier: Apache-2.0
#
# Water-filled pipe: 2 m of 14-in run, a wye whose branch (10 in) leaves to the right, 3 m of
# branch; the run goes on beyond the wye to a cap. The world lays the branch turn out as a
# 45-degree arc of 1.0 D (docs/world-model.md); the robot tracks 0.15 m/s and the turn command,
# with that geometry, goes when it reaches the wye (route distance 2.0 m: the rig stands in for
# the navigator). The azimuth is 90 deg: right, measured from up towards the robot's right.
# Speed metrics: 5..10 s, in the straight. Over seeds: tests/target/test_control_seeds.py.
name: turn-wye-pipe14-branch10
seed: 1
robot:
  startOffsetM: 0.5
  rollDeg: 90
network:
  fittings:
    - {id: launch, type: end}
    - {id: wye1, type: wye, branchDirection: right}
    - {id: branchCap, type: end}
    - {id: runCap, type: end}
  segments:
    - {id: s1, from: launch, to: wye1.a, lengthM: 2.0, diameterIn: 14, filled: true}
    - {id: s2, from: wye1.branch, to: branchCap, lengthM: 3.0, diameterIn: 10, filled: true}
    - {id: s3, from: wye1.b, to: runCap, lengthM: 3.0, diameterIn: 14, filled: true}
route:
  start: launch
  segments: [s1, s2]
control:
  durationS: 25
  commands:
    - {atS: 0.0, phase: trackSpeed, speedMps: 0.15}
    - {atRouteM: 2.0, phase: turn, turnAngleDeg: 45, turnAzimuthDeg: 90, pipeDiameterIn: 14,
       turnRadiusDiameters: 1.0}
  metrics: {steadyStateFromS: 5, steadyStateToS: 10}
