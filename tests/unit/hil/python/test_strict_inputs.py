# tests/unit/hil/python/test_strict_inputs.py — bad input through pipenav_hil raises the documented
# exception types (hil/python/README.md, "Errors"), never a crash or a poisoned world; faults
# added through the module.
# SPDX-License-Identifier: Apache-2.0
"""Strict inputs of the pipenav_hil world bindings."""
import math
from pathlib import Path
from types import ModuleType
from typing import Any

import pytest


@pytest.fixture
def straight(hil: ModuleType, scenarios_dir: Path) -> Any:
    return hil.load_scenario(str(scenarios_dir / "straight.yaml"))


@pytest.mark.parametrize("seed", [-1, 2**63, 2**64, -(2**70)])
def test_a_seed_out_of_range_raises_value_error(hil: ModuleType, straight: Any, seed: int) -> None:
    with pytest.raises(ValueError, match=r"seed must be in 0\.\.2\*\*63-1"):
        hil.World(straight, seed)


@pytest.mark.parametrize("seed", [1.5, "3", True, b"1"])
def test_a_seed_that_is_not_an_int_raises_type_error(hil: ModuleType, straight: Any, seed: Any) -> None:
    with pytest.raises(TypeError, match="seed must be an int or None"):
        hil.World(straight, seed)


def test_the_largest_seed_is_accepted(hil: ModuleType, straight: Any) -> None:
    hil.World(straight, 2**63 - 1).step()


@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf])
def test_non_finite_duties_raise_and_leave_the_world_usable(
    hil: ModuleType, straight: Any, bad: float
) -> None:
    world = hil.World(straight, 1)
    with pytest.raises(ValueError, match=r"duties\[1\] must be a finite number"):
        world.set_motor_duties([0.5, bad, 0.5])
    with pytest.raises(ValueError, match="duty must be a finite number"):
        world.set_motor_duty(2, bad)
    world.set_motor_duties([0.5, 0.5, 0.5])
    world.run(500)
    truth = world.ground_truth()
    assert math.isfinite(truth.speed_mps) and truth.speed_mps > 0.0
    assert all(math.isfinite(w) for w in truth.wheel_speed_radps)


def test_a_negative_step_count_raises_type_error(hil: ModuleType, straight: Any) -> None:
    with pytest.raises(TypeError):
        hil.World(straight, 1).run(-1)


def test_strict_scenario_rules_raise_scenario_error(hil: ModuleType, scenarios_dir: Path) -> None:
    text = (scenarios_dir / "straight.yaml").read_text()
    base = str(scenarios_dir)
    cases = {
        "unknown field; did you mean 'route'?": text.replace("route:", "rout:"),
        "duplicate key": text + "name: again\n",
        "NUL byte": text.replace("name:", "name:\0", 1),
    }
    for problem, broken in cases.items():
        with pytest.raises(hil.ScenarioError) as caught:
            hil.load_scenario_text(broken, "inline.yaml", base)
        assert problem in caught.value.problem, str(caught.value)
        assert isinstance(caught.value, ValueError)
        assert caught.value.line > 0 and caught.value.column > 0


def test_invalid_utf8_and_directories_raise_scenario_error(
    hil: ModuleType, scenarios_dir: Path, tmp_path: Path
) -> None:
    bad = tmp_path / "latin1.yaml"
    bad.write_bytes((scenarios_dir / "straight.yaml").read_bytes().replace(b"name:", b"name: \xe9", 1))
    with pytest.raises(hil.ScenarioError, match=r"invalid UTF-8 \(byte 0xE9\)"):
        hil.load_scenario(str(bad))
    with pytest.raises(hil.ScenarioError, match="is a directory") as caught:
        hil.load_scenario(str(scenarios_dir))
    assert caught.value.field == "(file)" and caught.value.line == 0


def test_faults_through_the_module(hil: ModuleType, straight: Any) -> None:
    """add_fault() acts as a scenario's faults: list; bad arguments raise documented types."""
    world = hil.World(straight, 1)
    index = world.add_fault(hil.FaultKind.EncoderStuck, at_s=0.2, duration_s=0.5, wheel=1)
    assert index == 0 and world.fault_kinds == [hil.FaultKind.EncoderStuck]
    world.set_motor_duties([0.6, 0.6, 0.6])
    world.run(200)
    assert world.is_fault_active(0)
    held = world.read_encoders()
    world.run(300)
    now = world.read_encoders()
    assert now[1] == held[1] and now[0] > held[0] + 500
    world.run(250)  # the fault ran from 0.2 s to 0.7 s
    assert not world.is_fault_active(0)
    assert not world.is_fault_active(5)
    with pytest.raises(ValueError, match="at_s or at_route_m"):
        world.add_fault(hil.FaultKind.ImuStuck)
    with pytest.raises(ValueError, match="probability"):
        world.add_fault(hil.FaultKind.RadioLoss, at_s=0, value=1.5)
    with pytest.raises(ValueError, match="at_s must be in"):
        world.add_fault(hil.FaultKind.ImuStuck, at_s=math.nan)
    with pytest.raises(IndexError):
        world.add_fault(hil.FaultKind.EncoderReversed, at_s=0, wheel=3)
    with pytest.raises(TypeError):
        world.add_fault("imuStuck", at_s=0)
    with pytest.raises(ValueError, match="flow factor"):
        world.add_fault(hil.FaultKind.FlowSurge, at_s=0, value=11)
    for kind in (hil.FaultKind.RelayDown, hil.FaultKind.WrongRna, hil.FaultKind.RogueReplay,
                 hil.FaultKind.RogueForge, hil.FaultKind.RadioDelay):
        with pytest.raises(ValueError, match="declare it in the scenario"):
            world.add_fault(kind, at_s=0)
    assert world.add_fault(hil.FaultKind.FlowSurge, at_s=0, value=2.0) == 1
    with pytest.raises(ValueError, match="torque factor"):
        world.add_fault(hil.FaultKind.MotorWeak, at_s=0, wheel=1, value=1.5)
    with pytest.raises(ValueError, match="torque factor"):
        world.add_fault(hil.FaultKind.MotorWeak, at_s=0, wheel=1, value=math.nan)
    with pytest.raises(IndexError):
        world.add_fault(hil.FaultKind.MotorStalled, at_s=0, wheel=-1)
    with pytest.raises(IndexError):
        world.add_fault(hil.FaultKind.WaterSensorOpen, at_s=0, channel=5)
    with pytest.raises(ValueError, match="noise sigma"):
        world.add_fault(hil.FaultKind.ImuNoisy, at_s=0)
    with pytest.raises(ValueError, match="probability"):
        world.add_fault(hil.FaultKind.RadioDuplication, at_s=0, value=-0.5)
    with pytest.raises(ValueError, match="noise sigma"):
        world.add_fault(hil.FaultKind.ImuNoisy, at_s=0, value=math.inf)


def test_motor_faults_through_the_module(hil: ModuleType, straight: Any) -> None:
    """A stalled motor holds its wheel (its encoder stops); a weak one slows the robot."""
    plain, stalled, weak = (hil.World(straight, 1) for _ in range(3))
    assert stalled.add_fault(hil.FaultKind.MotorStalled, at_s=0.5, wheel=2) == 0
    assert weak.add_fault(hil.FaultKind.MotorWeak, at_s=0, wheel=0, value=0.1) == 0
    assert weak.fault_kinds == [hil.FaultKind.MotorWeak]
    for world in (plain, stalled, weak):
        world.set_motor_duties([0.5, 0.5, 0.5])
        world.run(500)
    held = stalled.read_encoders()
    for world in (plain, stalled, weak):
        world.run(500)
    assert stalled.read_encoders()[2] == held[2]
    assert stalled.read_encoders()[0] > held[0] + 100
    assert weak.ground_truth().speed_mps < plain.ground_truth().speed_mps - 0.005


def test_water_sensor_faults_through_the_module(hil: ModuleType, straight: Any) -> None:
    """An open channel reads 0 V at the ADC, a shorted one the reference; the others unchanged."""
    plain, faulty = hil.World(straight, 1), hil.World(straight, 1)
    assert faulty.add_fault(hil.FaultKind.WaterSensorOpen, at_s=0, channel=2) == 0
    assert faulty.add_fault(hil.FaultKind.WaterSensorShort, at_s=0, channel=4) == 1
    for world in (plain, faulty):
        world.set_pump(True)
        world.run(500)
    p, f = plain.read_water_quality_adc(), faulty.read_water_quality_adc()
    assert f[2] <= 1 and f[4] >= 1022
    assert [f[i] for i in (0, 1, 3)] == [p[i] for i in (0, 1, 3)]


def test_a_noisy_imu_through_the_module(hil: ModuleType, straight: Any) -> None:
    """ImuNoisy adds its sigma (deg/s on the gyro, m/s^2 on the accelerometer) on every axis."""
    plain, noisy = hil.World(straight, 1), hil.World(straight, 1)
    assert noisy.add_fault(hil.FaultKind.ImuNoisy, at_s=0, value=2.0) == 0
    gyro_sq = 0.0
    for _ in range(400):
        plain.run(1)
        noisy.run(1)
        a, b = plain.read_imu(), noisy.read_imu()
        gyro_sq += (b.gyro_lsb[2] - a.gyro_lsb[2]) ** 2
    assert 0.85 * 262 < math.sqrt(gyro_sq / 400) < 1.15 * 262  # 2 deg/s x 131 LSB
