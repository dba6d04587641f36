'use strict';
// OP_SYSCALL: the firmware functions a program calls with a cluster of arguments (c_cmd.c
// cCmdWrap*). Files go through the emulator's file store (the loader module), sound is recorded,
// the low-speed and colour calls read the Input module. A syscall the emulator does not provide
// (display, buttons, Bluetooth, …) is refused by name.
const { Syscall, SYSCALL_NAMES, Status } = require('./constants');
const { nextEntry } = require('./rxe-reader');
const { Status: ProtocolStatus } = require('../../constants');

// The loader answers in the high byte of a 16-bit word (LOADER_ERR): the protocol's status byte.
const loaderStatus = (protocolStatus) => (protocolStatus << 8) & 0xffff;
const text = (bytes) => String.fromCharCode(...(bytes[bytes.length - 1] === 0 ? bytes.subarray(0, -1) : bytes));

/** The cluster's member entries: what ArgV[0..n] point at. */
function membersOf(ds, cluster) {
  const members = [];
  let id = cluster + 1;
  for (let i = 0; i < ds.toc[cluster].offset; i++) {
    members.push(id);
    id = nextEntry(ds.toc, id);
  }
  return members;
}

function createRandom(seed) {
  let state = seed >>> 0 || 1;
  return () => {
    state = (Math.imul(state, 1103515245) + 12345) >>> 0; // a C library's rand(): 15 bits
    return (state >>> 16) & 0x7fff;
  };
}

/**
 * @param {{files: object, io: object, sounds: object[], now: function(): number, startTick: number, seed?: number}} env
 */
function createSyscalls(env) {
  const random = createRandom(env.seed === undefined ? 1 : env.seed);
  const set = (ds, id, value) => ds.setInt(id, 0, value >>> 0);

  const calls = {
    [Syscall.FILE_OPEN_READ](ds, [result, handle, name, length]) {
      const r = env.files.openRead(text(ds.bytesOf(name)));
      set(ds, result, loaderStatus(r.status));
      set(ds, handle, r.status === ProtocolStatus.SUCCESS ? r.handle : 0);
      if (r.status === ProtocolStatus.SUCCESS) set(ds, length, r.fileSize);
    },
    [Syscall.FILE_OPEN_WRITE](ds, [result, handle, name, length]) {
      const r = env.files.openWrite(text(ds.bytesOf(name)), ds.getInt(length));
      set(ds, result, loaderStatus(r.status));
      set(ds, handle, r.status === ProtocolStatus.SUCCESS ? r.handle : 0);
    },
    [Syscall.FILE_READ](ds, [result, handle, buffer, length]) {
      const r = env.files.read(ds.getInt(handle), ds.getInt(length));
      const data = r.data || new Uint8Array(0);
      const got = r.status === ProtocolStatus.SUCCESS ? data.length : data.findLastIndex((b) => b !== 0) + 1;
      ds.setBytes(buffer, 0, data.subarray(0, got));
      set(ds, result, loaderStatus(r.status));
      set(ds, length, got);
    },
    [Syscall.FILE_WRITE](ds, [result, handle, buffer, length]) {
      const bytes = ds.bytesOf(buffer);
      const r = env.files.write(ds.getInt(handle), bytes.subarray(0, Math.min(bytes.length, ds.getInt(length))));
      set(ds, result, loaderStatus(r.status));
      set(ds, length, r.count || 0);
    },
    [Syscall.FILE_CLOSE](ds, [result, handle]) {
      set(ds, result, loaderStatus(env.files.close(ds.getInt(handle)).status));
    },
    [Syscall.FILE_DELETE](ds, [result, name]) {
      set(ds, result, loaderStatus(env.files.remove(text(ds.bytesOf(name))).status));
    },
    [Syscall.SOUND_PLAY_TONE](ds, [result, frequency, duration, loop, volume]) {
      env.sounds.push({ at: env.now(), frequencyHz: ds.getInt(frequency), durationMs: ds.getInt(duration), loop: ds.getInt(loop) !== 0, volume: Math.min(4, ds.getInt(volume)) });
      set(ds, result, Status.NO_ERR);
    },
    [Syscall.COMM_LS_WRITE](ds, [result, port, buffer, rxLength]) {
      set(ds, result, env.io.lsWrite(ds.getInt(port), Array.from(ds.bytesOf(buffer)), ds.getInt(rxLength)));
    },
    [Syscall.COMM_LS_CHECK_STATUS](ds, [result, port, ready]) {
      const s = env.io.lsStatus(ds.getInt(port));
      set(ds, result, s.status);
      set(ds, ready, s.ready);
    },
    [Syscall.COMM_LS_READ](ds, [result, port, buffer, length]) {
      const p = ds.getInt(port);
      const { status, ready } = env.io.lsStatus(p);
      if (status < 0 || ready === 0) {
        set(ds, result, status);
        ds.setBytes(buffer, 0, new Uint8Array(0));
        return;
      }
      const r = env.io.lsRead(p, Math.min(ds.getInt(length), ready));
      set(ds, result, r.status);
      ds.setBytes(buffer, 0, Uint8Array.from(r.bytes));
    },
    [Syscall.RANDOM_NUMBER](ds, [result]) {
      set(ds, result, random());
    },
    [Syscall.GET_START_TICK](ds, [result]) {
      set(ds, result, env.startTick);
    },
    [Syscall.KEEP_ALIVE](ds, [result]) {
      set(ds, result, 0);
    },
    [Syscall.COLOR_SENSOR_READ](ds, [result, port, value, raw, normalized, scaled, invalid]) {
      const c = env.io.colour(ds.getInt(port));
      set(ds, result, c.status);
      if (c.status !== Status.NO_ERR) return;
      set(ds, value, c.value);
      const fill = (id, values) => {
        const dv = ds.resize(id, 0, values.length);
        values.forEach((v, i) => ds.setInt(id + 1, ds.elementOffset(dv, i), v >>> 0));
      };
      fill(raw, c.raw);
      fill(normalized, c.normalized);
      fill(scaled, c.scaled);
      set(ds, invalid, c.invalid);
    },
  };

  /** Runs syscall `id` with the argument cluster `cluster`; false if the emulator lacks it. */
  function call(ds, id, cluster) {
    const fn = calls[id];
    if (!fn) return false;
    fn(ds, membersOf(ds, cluster));
    return true;
  }

  return { call, name: (id) => SYSCALL_NAMES[id] || `syscall ${id}`, implemented: () => Object.keys(calls).map(Number) };
}

module.exports = { createSyscalls };
