'use strict';
// The VM's view of the Output and Input modules' IO maps (the fields OP_SETOUT/GETOUT and
// OP_SETIN/GETIN address), over the emulator's motors.js and inputs.js, the modules direct
// commands drive. Writes go to the IO map at once; the Output module takes them when UpdateFlags
// is set (as the firmware's output module reads its flags), and the Input module sees a new type
// or mode, or a request to revalidate, once per millisecond.
const { InField, OutField, UpdateFlag, Status, OUT_FIELD_TYPES, IN_FIELD_TYPES, Type } = require('./constants');
const { Status: ProtocolStatus, SensorType } = require('../../constants');
const { VmFault } = require('./dataspace');

const OUTPUTS = 3;
const INPUTS = 4;
const COLOURS = 4;
const COLOUR_TYPES = [SensorType.COLOR_FULL, SensorType.COLOR_RED, SensorType.COLOR_GREEN, SensorType.COLOR_BLUE, SensorType.COLOR_NONE];

/** A value as the field's C type stores it. */
function asType(type, value) {
  switch (type) {
    case Type.UBYTE: return value & 0xff;
    case Type.SBYTE: return (value << 24) >> 24;
    case Type.UWORD: return value & 0xffff;
    case Type.SWORD: return (value << 16) >> 16;
    case Type.ULONG: return value >>> 0;
    default: return value | 0;
  }
}

const signedStatus = (status) => (status << 24) >> 24; // a protocol status byte as the VM's SBYTE

/**
 * @param {{outputs: object, inputs: object, now: function(): number}} modules the emulator's modules
 */
function createIoMap({ outputs, inputs, now }) {
  const commanded = Array.from({ length: OUTPUTS }, () => ({
    flags: 0, mode: 0, speed: 0, tachLimit: 0, runState: 0, turnRatio: 0, regMode: 0, p: 96, i: 32, d: 32,
  }));
  const updatedAt = new Array(OUTPUTS).fill(-1); // the ms the VM last handed an update to the motors
  const inputShadow = Array.from({ length: INPUTS }, () => ({ type: 0, mode: 0, dirty: false }));
  const lsSpill = Array.from({ length: INPUTS }, () => []); // bytes read from the bus, not yet taken

  const OUT_KEYS = {
    [OutField.FLAGS]: 'flags', [OutField.MODE]: 'mode', [OutField.SPEED]: 'speed', [OutField.TACH_LIMIT]: 'tachLimit',
    [OutField.RUN_STATE]: 'runState', [OutField.TURN_RATIO]: 'turnRatio', [OutField.REG_MODE]: 'regMode',
    [OutField.REG_P_VAL]: 'p', [OutField.REG_I_VAL]: 'i', [OutField.REG_D_VAL]: 'd',
  };

  function badField(kind, field) {
    throw new VmFault(Status.ERR_INSTR, `${kind} field ${field} does not exist`);
  }

  function setOutput(port, fields) {
    if (!(port >= 0 && port < OUTPUTS)) return; // no-op for ports past C
    const c = commanded[port];
    for (const [field, value] of fields) {
      const key = OUT_KEYS[field];
      if (field >= OUT_FIELD_TYPES.length) badField('output', field);
      if (key) c[key] = asType(OUT_FIELD_TYPES[field], value);
    }
    if (c.flags) applyFlags(port, c);
  }

  function applyFlags(port, c) {
    const f = c.flags;
    if (f & UpdateFlag.RESET_COUNT) outputs.resetCount(port);
    if (f & UpdateFlag.RESET_BLOCK_COUNT) outputs.resetPosition(port, true);
    if (f & UpdateFlag.RESET_ROTATION_COUNT) outputs.resetPosition(port, false);
    if (f & (UpdateFlag.MODE | UpdateFlag.SPEED | UpdateFlag.TACHO_LIMIT)) {
      outputs.set(port, {
        power: c.speed, mode: c.mode, regulationMode: c.regMode, turnRatio: c.turnRatio, runState: c.runState,
        tachoLimit: f & UpdateFlag.TACHO_LIMIT ? c.tachLimit : 0,
      });
      updatedAt[port] = now();
    }
    c.flags = 0; // the output module clears the flags it has taken
  }

  function getOutput(port, field) {
    if (!(port >= 0 && port < OUTPUTS)) throw new VmFault(Status.ERR_INVALID_PORT, `output port ${port} does not exist`);
    const c = commanded[port];
    const s = outputs.state(port);
    // Until the motors take an update (next ms) the IO map shows what the program wrote.
    const fresh = updatedAt[port] === now();
    switch (field) {
      case OutField.FLAGS: return c.flags;
      case OutField.MODE: return fresh ? c.mode : s.mode;
      case OutField.SPEED: return fresh ? c.speed : s.power;
      case OutField.ACTUAL_SPEED: return asType(Type.SBYTE, Math.round(outputs.speedOf(port) * 100));
      case OutField.TACH_COUNT: return s.tachoCount;
      case OutField.TACH_LIMIT: return fresh ? c.tachLimit : s.tachoLimit;
      case OutField.RUN_STATE: return fresh ? c.runState : s.runState;
      case OutField.TURN_RATIO: return fresh ? c.turnRatio : s.turnRatio;
      case OutField.REG_MODE: return fresh ? c.regMode : s.regulationMode;
      case OutField.OVERLOAD: return 0; // load is not modelled (docs/nxt.md)
      case OutField.REG_P_VAL: return c.p;
      case OutField.REG_I_VAL: return c.i;
      case OutField.REG_D_VAL: return c.d;
      case OutField.BLOCK_TACH_COUNT: return s.blockTachoCount;
      case OutField.ROTATION_COUNT: return s.rotationCount;
      default: return badField('output', field);
    }
  }

  function inputPort(port) {
    if (!(port >= 0 && port < INPUTS)) throw new VmFault(Status.ERR_INVALID_PORT, `input port ${port} does not exist`);
    const shadow = inputShadow[port];
    if (shadow.dirty) {
      inputs.setMode(port, shadow.type, shadow.mode); // a new type starts its invalid window
      shadow.dirty = false;
    }
    return shadow;
  }

  function setInput(port, field, value) {
    const shadow = inputPort(port);
    if (field >= IN_FIELD_TYPES.length) badField('input', field);
    const v = asType(IN_FIELD_TYPES[field], value);
    if (field === InField.TYPE) shadow.type = v;
    else if (field === InField.MODE) shadow.mode = v;
    else if (field === InField.INVALID_DATA && v) shadow.dirty = true; // revalidate
    else if (field === InField.SCALED_VAL) inputs.resetScaled(port);
    if (field === InField.TYPE || field === InField.MODE) shadow.dirty = true;
  }

  function getInput(port, field) {
    const shadow = inputPort(port);
    const v = inputs.values(port);
    switch (field) {
      case InField.TYPE: return shadow.type;
      case InField.MODE: return shadow.mode;
      case InField.ADRAW: return v.raw;
      case InField.NORMRAW: return v.normalized;
      case InField.SCALED_VAL: return v.scaled;
      case InField.INVALID_DATA: return v.valid ? 0 : 1;
      default: return badField('input', field);
    }
  }

  // ---- low-speed (I²C) channels, as cCmdLSWrite/LSCheckStatus/LSRead see them

  function lsWrite(port, bytes, rxLength) {
    if (!(port >= 0 && port < INPUTS)) return Status.ERR_COMM_CHAN_INVALID;
    inputPort(port);
    lsSpill[port] = [];
    return signedStatus(inputs.lsWrite(port, bytes, rxLength));
  }

  function lsStatus(port) {
    if (!(port >= 0 && port < INPUTS)) return { status: Status.ERR_COMM_CHAN_INVALID, ready: 0 };
    inputPort(port);
    const { status, bytesReady } = inputs.lsGetStatus(port);
    if (status === ProtocolStatus.SUCCESS && bytesReady > 0) lsSpill[port].push(...inputs.lsRead(port).bytes);
    return { status: signedStatus(status), ready: lsSpill[port].length };
  }

  function lsRead(port, count) {
    const { status, ready } = lsStatus(port);
    if (status < 0) return { status, bytes: [] };
    if (count > ready) return { status: Status.ERR_COMM_CHAN_NOT_READY, bytes: [] };
    return { status, bytes: lsSpill[port].splice(0, count) };
  }

  /** cCmdColorSensorRead: the colour number and the four channels' raw, normalized and scaled values. */
  function colour(port) {
    if (!(port >= 0 && port < INPUTS)) return { status: Status.ERR_COMM_CHAN_INVALID };
    const shadow = inputPort(port);
    if (!COLOUR_TYPES.includes(shadow.type)) return { status: Status.ERR_COMM_CHAN_NOT_READY };
    const v = inputs.values(port);
    const map = inputs.ioMap();
    const view = new DataView(map.buffer, map.byteOffset, map.byteLength);
    const at = 80 + 84 * port;
    const channel = (base, signed) => Array.from({ length: COLOURS }, (_, i) => (signed ? view.getInt16(at + base + 2 * i, true) : view.getUint16(at + base + 2 * i, true)));
    return {
      status: Status.NO_ERR, value: v.scaled, raw: channel(52, false), normalized: channel(60, false), scaled: channel(68, true),
      invalid: v.valid ? 0 : 1,
    };
  }

  /** The end of the VM's ms: type and mode changes reach the Input module (as its next pass sees them). */
  function endOfMs() {
    for (let port = 0; port < INPUTS; port++) inputPort(port);
  }

  return { setOutput, getOutput, setInput, getInput, lsWrite, lsStatus, lsRead, colour, endOfMs };
}

module.exports = { createIoMap };
