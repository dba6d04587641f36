"""One of several emulated bricks in one arena, driven by nxt-python (the independent client).

Run by tests/nxt/shared-arena-pty.test.js with the path of one brick's pty from
`evobot nxt emulate --bricks 2`. Reads commands on stdin, one a line, and answers each with one
JSON line: `read` -> {"distance": cm, "touch": bool}; `push S` -> both wheels (B, C) forward for
S seconds, then braked: {"tacho": [B, C]}; `info` -> GET DEVICE INFO's {"name", "address"};
`stall` -> both wheels forward in sync until GETOUTPUTSTATE's tacho counts stop changing while the motors
still run (at most 10 s), then braked: {"tacho": [B, C], "running": bool, "still": bool}.
Ends at the end of stdin.
"""
import json
import sys
import time

import nxt.backend.devfile
import nxt.motor
import nxt.sensor
import nxt.sensor.generic

brick = nxt.backend.devfile.DevFileSock(sys.argv[1]).connect()
touch = brick.get_sensor(nxt.sensor.Port.S1, nxt.sensor.generic.Touch)
sonar = brick.get_sensor(nxt.sensor.Port.S4, nxt.sensor.generic.Ultrasonic)
wheels = [brick.get_motor(nxt.motor.Port.B), brick.get_motor(nxt.motor.Port.C)]


def answer(value):
    print(json.dumps(value), flush=True)


def stall():
    for wheel in wheels:
        wheel.reset_position(False)
    # In sync (the firmware's regulation keeps the pair straight): two separate runs start one
    # telegram apart, which turns the body enough to meet the corridor's side wall first.
    nxt.motor.SynchronizedMotors(wheels[0], wheels[1], 0).run(75)
    read = lambda: [brick.get_output_state(port) for port in (nxt.motor.Port.B, nxt.motor.Port.C)]
    before = read()
    still = False
    for _ in range(100):
        time.sleep(0.1)
        now = read()
        # tacho_count is field 7 of the state; moved at all, then unchanged for 0.1 s
        still = all(b[7] == n[7] != 0 for b, n in zip(before, now))
        before = now
        if still:
            break
    running = all(state[5] == nxt.motor.RunState.RUNNING and state[1] == 75 for state in before)
    for wheel in wheels:
        wheel.brake()
    return {"tacho": [state[7] for state in before], "running": running, "still": still}


for line in sys.stdin:
    command = line.split()
    if command == ["read"]:
        answer({"distance": sonar.get_distance(), "touch": bool(touch.get_sample())})
    elif command[:1] == ["push"]:
        for wheel in wheels:
            wheel.reset_position(False)
            wheel.run(75)
        time.sleep(float(command[1]))
        for wheel in wheels:
            wheel.brake()
        answer({"tacho": [wheel.get_tacho().rotation_count for wheel in wheels]})
    elif command == ["info"]:
        name, address, _signals, _free = brick.get_device_info()
        answer({"name": name, "address": address})
    elif command == ["stall"]:
        answer(stall())
    else:
        answer({"error": "unknown command " + line.strip()})
