"""The real AVR images in simavr: boot banner, kernel status, tick rate, stack, and the flash
command line."""
# SPDX-License-Identifier: Apache-2.0
from __future__ import annotations

import re
import subprocess
from pathlib import Path

import pytest

from conftest import BUILD, ROOT

TICKS = "kernel::SchedulerCore::ticks_"


def test_robot_boots_with_banner_and_reports_kernel_status(run_simavr, robot_elf):
    run = run_simavr(robot_elf, 3.2)
    assert run.returncode == 0 and run.state == "limit", run
    lines = run.lines()
    assert re.fullmatch(
        r"pipenav robot board=robot_mega2560 fw=\d+\.\d+\.\d+ reset=[a-z+-]+ assert=0 "
        r"radio=absent\(\d+\) imu=absent\(\d+\)",
        lines[0],
    ), lines[0]
    kernel_lines = [line for line in lines if line.startswith("kernel ")]
    assert len(kernel_lines) == 3, "one kernel status line per second"
    kernel = run.last_fields("kernel ")
    # One overrun in the first seconds is known (a 1.3 ms status-report line, docs/analyze.md
    # "after the mission"); more would be a new one.
    assert kernel["tick_overruns"] <= 1
    assert kernel["wdt_withheld"] == 0
    assert 0 < kernel["stack_free"] < kernel["stack_painted"] <= 8192
    for task in ("radio", "imu", "control", "sensors", "heartbeat", "console"):
        stats = run.last_fields(f"task {task} ")
        assert stats["runs"] > 0
        assert stats["deadline_misses"] == 0, task
        assert stats["budget_overruns"] == 0, f"{task} exceeded its budget: {stats}"
    heartbeat = run.last_fields("task heartbeat ")
    # Released at ticks 0, 500, ..., 3000; the third report's task lines go out at ~3010.
    assert heartbeat["runs"] == 7, heartbeat


def test_robot_without_devices_reports_them_and_keeps_running(run_simavr, robot_elf):
    """Nothing is wired to the simulated MCU: every device must be found missing in bounded
    time, reported, and the scheduler must go on at full rate with the motors disarmed."""
    run = run_simavr(robot_elf, 2.4, reads=(TICKS,))  # the second report ends at ~2.3 s
    devices = [line for line in run.lines() if line.startswith("devices ")]
    assert len(devices) == 2, run.uart
    assert re.search(r" radio=absent\(\d+\) imu=absent\(\d+\) ", devices[-1]), devices[-1]
    assert " motors=disarmed " in devices[-1]
    assert " encoder_invalid=0,0,0 " in devices[-1]
    # The ADC inputs float at 0 V in simavr: every analog channel must say so, not report a value.
    assert devices[-1].endswith(" battery_v=sat"), devices[-1]
    water = [line for line in run.lines() if line.startswith("water ")][-1]
    assert water == "water ph=sat cl_mgl=sat turb_ntu=sat cond_uscm=sat temp_c=sat", water
    assert run.reads[TICKS] > 2150, "the scheduler ticked on after the failed bring-up"
    assert run.last_fields("kernel ")["tick_overruns"] <= 1  # the known one (see above)


def test_analog_inputs_go_through_adc_and_calibration_on_the_avr(run_simavr, robot_elf):
    """Voltages on the ADC pins of the real image: the ADC sweep, the oversampling and each
    sensor's calibration chain (raw -> voltage -> current -> value) on the AVR's float."""
    volts = {5: 3000, 0: 2500, 1: 600, 2: 4200, 3: 3000, 4: 300}
    run = run_simavr(
        robot_elf, 1.3, extra=tuple(a for ch, mv in volts.items() for a in ("--adc", f"{ch}={mv}"))
    )
    water = [line for line in run.lines() if line.startswith("water ")][-1]
    values = dict(field.split("=") for field in water.split()[1:])
    assert float(values["ph"]) == pytest.approx(7.0, abs=0.05)  # 2.5 V: the buffer's pH 7
    assert float(values["cl_mgl"]) == pytest.approx(0.2, abs=0.05)  # 10 nA at 50 nA per mg/L
    assert float(values["turb_ntu"]) == pytest.approx(0.0, abs=3.0)  # clear water, 1.6 NTU/LSB
    assert float(values["cond_uscm"]) == pytest.approx(1000.0, abs=10.0)  # 12 mA on 4..20 mA
    # 0.3 V is -20 degC: below the sensor's -5 degC floor, reported and flagged, not hidden.
    assert values["temp_c"].endswith("!") and float(values["temp_c"][:-1]) == pytest.approx(
        -20.0, abs=0.5
    )
    devices = [line for line in run.lines() if line.startswith("devices ")][-1]
    assert float(devices.split("battery_v=")[1]) == pytest.approx(12.0, abs=0.05)


def test_eeprom_writer_and_usart_receiver_on_the_avr(run_simavr, peripherals_elf):
    run = run_simavr(
        peripherals_elf,
        0.5,
        reads=("pnEepromChecks", "pnEepromBytesWritten", "pnUartBytesEchoed"),
        extra=("--uart-in", "hello, pipe"),
    )
    # Non-blocking start, read-back, no rewrite of equal bytes, one byte for one change, and
    # out-of-range update and read refused (tests/target/avr/peripherals_image.cpp).
    assert run.reads["pnEepromChecks"] == 0x3F
    assert run.reads["pnEepromBytesWritten"] == 17
    assert run.uart == "HELLO, PIPE"
    assert run.reads["pnUartBytesEchoed"] == 11


def test_tick_count_matches_simulated_time(run_simavr, robot_elf):
    short = run_simavr(robot_elf, 1.0, reads=(TICKS,))
    long = run_simavr(robot_elf, 11.0, reads=(TICKS,))
    ticks_in_10_s = long.reads[TICKS] - short.reads[TICKS]
    assert abs(ticks_in_10_s - 10000) <= 1, ticks_in_10_s
    # The tick starts after start-up: stack painting, C++ init, board init and the device
    # bring-up (the radio and IMU verdicts for the banner), bounded by the IMU's 250 ms.
    startup_ms = 1000 - short.reads[TICKS]
    assert 0 <= startup_ms <= 260, startup_ms


def test_relay_boots_with_banner(run_simavr, relay_elf):
    run = run_simavr(relay_elf, 1.2)
    assert run.returncode == 0
    lines = run.lines()
    assert re.fullmatch(
        r"pipenav relay board=relay_mega2560 fw=\S+ reset=\S+ assert=0 "
        r"aat=absent\(\d+\) det=absent\(\d+\)",
        lines[0],
    ), lines[0]
    assert run.last_fields("kernel ")["tick_overruns"] <= 1  # the known one (see above)
    device_line = [line for line in lines if line.startswith("devices ")][-1]
    assert "aat=absent" in device_line and "det=absent" in device_line


def test_runner_rejects_unknown_symbol_and_bad_image(simavr_runner, robot_elf, tmp_path):
    bad = subprocess.run(
        [str(simavr_runner), str(robot_elf), "--read", "noSuchVariable"], capture_output=True
    )
    assert bad.returncode == 2
    assert b"no variable named noSuchVariable" in bad.stderr
    junk = tmp_path / "junk.elf"
    junk.write_bytes(b"not an elf")
    bad = subprocess.run([str(simavr_runner), str(junk)], capture_output=True)
    assert bad.returncode == 2
    assert b"cannot read" in bad.stderr


def test_the_imu_models_sample_clock_can_drift_against_the_avr(simavr_runner, robot_elf):
    """--mpu6050-clock-ppm: a real MPU-6050 samples on its own oscillator, so its samples drift
    through every phase of the AVR's ticks (scripts/analyze measures with +3000 ppm); 0 keeps
    the phase boot gave them. The sample count follows the clock."""
    def samples(*extra: str) -> int:
        proc = subprocess.run([str(simavr_runner), str(robot_elf), "--seconds", "3", "--mpu6050",
                               *extra], capture_output=True, timeout=120)
        assert proc.returncode == 0, proc.stderr
        found = re.search(rb"^mpu6050 samples=(\d+) ", proc.stderr, re.M)
        assert found, proc.stderr
        return int(found[1])

    nominal, fast = samples(), samples("--mpu6050-clock-ppm", "20000")
    assert nominal > 300
    # 2 % more samples (the count runs from the driver's configuration, ~0.25 s after boot).
    assert fast - nominal == pytest.approx(0.02 * nominal, abs=3), (nominal, fast)
    for bad in ("60000", "nan", "x"):
        proc = subprocess.run([str(simavr_runner), str(robot_elf), "--mpu6050",
                               "--mpu6050-clock-ppm", bad], capture_output=True, timeout=60)
        assert proc.returncode == 2 and b"--mpu6050-clock-ppm needs" in proc.stderr, bad


def _flash_command(build_dir: Path) -> str:
    out = subprocess.run(
        ["ninja", "-C", str(build_dir), "-t", "commands", "flash"],
        capture_output=True,
        text=True,
        check=True,
    ).stdout
    return out.strip().splitlines()[-1]


def test_flash_target_runs_avrdude_for_the_mega_bootloader(robot_elf):
    command = _flash_command(BUILD / "robot")
    assert re.search(
        r"avrdude -c wiring -p m2560 -P /dev/ttyACM0 -b 115200 -D "
        r"-U flash:w:\S*/pipenav-robot\.hex:i$",
        command,
    ), command


def test_flash_port_is_a_cache_variable(tmp_path):
    build_dir = tmp_path / "robot"
    subprocess.run(
        ["cmake", "--preset", "robot", "-B", str(build_dir), "-DPIPENAV_FLASH_PORT=/dev/ttyUSB3"],
        cwd=ROOT,
        check=True,
        capture_output=True,
    )
    assert " -P /dev/ttyUSB3 " in _flash_command(build_dir)


def test_watchdog_and_assert_resets_are_reported_at_the_next_boot(run_simavr, reset_test_elf):
    run = run_simavr(reset_test_elf, 2.4)  # hang at 0.5 s, assert at 1.25 s, report at 2.27 s
    banners = [line for line in run.lines() if line.startswith("pipenav reset-test ")]
    causes = [re.search(r"reset=(\S+) assert=(\d+)", line).groups() for line in banners]
    assert causes == [("power-on", "0"), ("watchdog", "0"), ("watchdog", "900")], run.uart
    # The third boot runs normally: its scheduler reports without overruns.
    assert run.last_fields("kernel ")["tick_overruns"] <= 1  # the known one (see above)
