"""nxt-python's Brick API against an NXT on a device file (issue 9's conformance suite).

Run by tests/nxt/nxt-python.test.js with the path of `evobot nxt emulate`'s pty. Each check prints
one line `ok <name>` or `FAIL <name>: <why>`; the exit status is the number of failures.
"""
import os
import struct
import sys
import time
import traceback

import nxt.backend.devfile
import nxt.error
import nxt.motor
import nxt.sensor
import nxt.sensor.generic

PROGRAM = open(os.path.join(os.path.dirname(__file__), "..", "fixtures", "idle.rxe"), "rb").read()  # runs until stopped
OUTPUT_MODULE = 0x00020001
failures = 0


def check(name):
    def wrap(fn):
        global failures
        try:
            fn()
            print("ok", name, flush=True)
        except Exception as err:  # every failure is reported, the next check still runs
            failures += 1
            print("FAIL", name + ":", repr(err), flush=True)
            traceback.print_exc(file=sys.stderr)
        return fn
    return wrap


sock = nxt.backend.devfile.DevFileSock(sys.argv[1])
brick = sock.connect()


def raw(telegram):
    """Sends raw telegram bytes; returns the reply telegram (or None for reply-less ones)."""
    sock.send(bytes(telegram))
    if telegram[0] & 0x80 or telegram[0] == 0x02:
        return None
    return sock.recv()


@check("firmware version and device info")
def _():
    assert brick.get_firmware_version() == ((1, 124), (1, 29))
    name, address, signals, free = brick.get_device_info()
    assert name == "CONFORM", name
    assert address.startswith("00:16:53"), address
    assert free == 122112, free


@check("brick name: 15 characters, then device info (points 5, 15.7)")
def _():
    brick.set_brick_name("ABCDEFGHIJKLMN")
    assert brick.get_device_info()[0] == "ABCDEFGHIJKLMN"
    reply = raw(b"\x01\x98" + b"ABCDEFGHIJKLMNO")
    assert reply[2] == 0
    assert raw(b"\x01\x9b")[3:18] == b"ABCDEFGHIJKLMNO"
    brick.set_brick_name("CONFORM")


@check("battery, keep-alive, tone, sound stop")
def _():
    assert brick.get_battery_level() > 6000
    assert brick.keep_alive() == 600000
    brick.play_tone(440, 50)
    brick.stop_sound_playback()


@check("files: write, find (case-insensitive), read, delete (points 6, 8)")
def _():
    with brick.open_file("conform.rxe", "wb", len(PROGRAM)) as f:
        f.write(PROGRAM)
    assert list(brick.find_files("*.*")) == [("conform.rxe", len(PROGRAM))]
    assert list(brick.find_files("CONFORM.RXE")) == [("conform.rxe", len(PROGRAM))]
    with brick.open_file("CONFORM.rxe", "rb") as f:
        assert f.read() == PROGRAM
    handle, name, size = brick.file_find_first("*.rxe")
    try:
        brick.file_find_next(handle)
        raise AssertionError("a second match")
    except nxt.error.FileNotFoundError:
        pass
    brick.file_close(handle)  # FIND NEXT kept it open: closing it succeeds
    brick.file_delete("Conform.RXE")
    assert list(brick.find_files("*.*")) == []


@check("modules and IO maps (point 10)")
def _():
    modules = list(brick.find_modules("*.*"))
    names = [m[0] for m in modules]
    assert "Output.mod" in names and "Input.mod" in names, names
    output = [m for m in modules if m[0] == "Output.mod"][0]
    assert output[1] == OUTPUT_MODULE and output[3] == 100, output
    mod_id, data = brick.read_io_map(OUTPUT_MODULE, 0, 100)
    assert len(data) == 100
    assert tuple(data[22:25]) == (96, 32, 32), tuple(data[22:25])
    mod_id, data = brick.read_io_map(0x00030001, 0, 119)
    assert len(data) == 119


@check("IO map write: Output fields applied by the Flags written, bounds and module checks")
def _():
    motor = brick.get_motor(nxt.motor.Port.B)
    motor.reset_position(False)
    # OUTPUT[1] (port B) from offset 32 + 12: TachoLimit 90, Flags UPDATE_MODE|SPEED|TACHO_LIMIT,
    # Mode MOTORON|REGULATED, Speed 50, RunState RUNNING, RegMode speed, as a program writes them.
    fields = bytearray(17)
    struct.pack_into("<I", fields, 0, 90)
    fields[6:9] = bytes([0x07, 0x01 | 0x04, 50])
    fields[13:15] = bytes([0x20, 0x01])
    assert brick.write_io_map(OUTPUT_MODULE, 44, bytes(fields)) == (OUTPUT_MODULE, 17)
    for _ in range(100):  # the emulator runs at --speed 20 in its own process: poll, as the motor check waits
        state = brick.get_output_state(nxt.motor.Port.B)
        if state[5] == nxt.motor.RunState.IDLE:
            break
        time.sleep(0.05)
    assert state[7] == 90, state  # tacho_count: the limited move ran to its limit
    try:
        brick.write_io_map(OUTPUT_MODULE, 95, bytes(8))
        raise AssertionError("a write past the 100-byte map was accepted")
    except nxt.error.SystemProtocolError as err:
        assert not isinstance(err, nxt.error.ModuleNotFoundError), err
    try:
        brick.write_io_map(0x000A0001, 0, b"\1")  # no module has this id
        raise AssertionError("a write to an unknown module was accepted")
    except nxt.error.ModuleNotFoundError:
        pass


@check("motors: run, tacho, brake, idle, reset")
def _():
    motor = brick.get_motor(nxt.motor.Port.A)
    motor.reset_position(False)
    motor.run(60)
    time.sleep(0.3)
    tacho = motor.get_tacho()
    assert tacho.rotation_count > 0, tacho
    motor.brake()
    motor.idle()
    state = brick.get_output_state(nxt.motor.Port.A)
    assert state[0] == nxt.motor.Port.A
    brick.reset_motor_position(nxt.motor.Port.A, True)


@check("sensors: touch, light (colour sensor as a lamp), ultrasonic")
def _():
    touch = brick.get_sensor(nxt.sensor.Port.S1, nxt.sensor.generic.Touch)
    assert touch.get_sample() in (True, False)
    sonar = brick.get_sensor(nxt.sensor.Port.S4, nxt.sensor.generic.Ultrasonic)
    distance = sonar.get_distance()
    assert 0 <= distance <= 255, distance
    brick.set_input_mode(nxt.sensor.Port.S3, nxt.sensor.Type.COLOR_RED, nxt.sensor.Mode.RAW)
    time.sleep(0.5)
    values = brick.get_input_values(nxt.sensor.Port.S3)
    assert values[1] is True or values[1] == 1, values
    brick.reset_input_scaled_value(nxt.sensor.Port.S3)


@check("programs and mailboxes (points 7, 9, 11)")
def _():
    with brick.open_file("junk.rxe", "wb", 4) as f:
        f.write(b"\1\2\3\4")
    brick.start_program("junk.rxe")  # exists, but not an executable: never runs
    try:
        brick.get_current_program_name()
        raise AssertionError("junk.rxe runs")
    except nxt.error.NoActiveProgramError:
        pass
    with brick.open_file("run.rxe", "wb", len(PROGRAM)) as f:
        f.write(PROGRAM)
    brick.start_program("run.rxe")
    assert brick.get_current_program_name() == "run.rxe"
    brick.message_write(10, b"hello")
    raw(b"\x80\x13\x0a\x00\x01")  # reply-less MESSAGEREAD with remove: a getter, it does nothing
    assert brick.message_read(10, 0, True) == (0, b"hello\0")  # the size counts the NUL
    try:
        brick.message_read(10, 0, True)
        raise AssertionError("a message left")
    except nxt.error.EmptyMailboxError:
        pass
    brick.stop_program()
    try:
        brick.message_write(0, b"x")
        raise AssertionError("accepted without a program")
    except nxt.error.NoActiveProgramError:
        pass
    brick.file_delete("junk.rxe")
    brick.file_delete("run.rxe")


@check("a program's arithmetic, arrays and strings: fixtures/arith.rxe writes what it computed")
def _():
    arith = open(os.path.join(os.path.dirname(__file__), "..", "fixtures", "arith.rxe"), "rb").read()
    with brick.open_file("arith.rxe", "wb", len(arith)) as f:
        f.write(arith)
    brick.start_program("arith.rxe")
    for _ in range(100):  # it ends by itself within a few brick ms; the emulator runs in its own process
        try:
            brick.get_current_program_name()
            time.sleep(0.05)
        except nxt.error.NoActiveProgramError:
            break
    with brick.open_file("vmtest.txt", "rb") as f:
        text = f.read().decode()
    # The values tests/nxt/vm.test.js explains, as the firmware's C computes them.
    assert text.split(" ") == ["-3", "-1", "7", "-5", "0", "1", "7", "-2", "7.5", "4", "0.31",
                               "193", "293", "ell", "-17", "2"], text
    brick.file_delete("vmtest.txt")
    brick.file_delete("arith.rxe")


@check("raw telegrams the emulator used to die on (15.7)")
def _():
    reply = raw(b"\x01\x85" + bytes([0xC4, 0xE9, 0xFF]) + bytes(17))
    assert reply[2] == 0x87 and reply[3:6] == bytes([0xC4, 0xE9, 0xFF]), reply.hex()
    with brick.open_file("f.txt", "wb", 3) as f:
        f.write(b"abc")
    handle, size = brick.file_open_read("f.txt")
    reply = raw(bytes([0x01, 0x82, handle, 0xFF, 0xFF]))
    assert reply[2] != 0 and len(reply) < 0x10000, reply.hex()
    brick.file_close(handle)
    brick.file_delete("f.txt")
    assert brick.get_battery_level() > 0  # still answering


@check("bluetooth tables and poll commands (point 11)")
def _():
    assert raw(b"\x00\x1b")[3] == 30
    assert raw(b"\x00\x1d")[3] == 4
    assert len(raw(b"\x00\x1c\x05")) == 21
    assert brick.poll_command_length(0) == (0, 0)


sock.close()
sys.exit(failures)
