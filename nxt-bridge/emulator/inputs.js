'use strict';
// The four NXT inputs (§2.2, §2.3, §4, §5): sensor types and modes, the valid-data windows after a
// type change, the value pipeline raw → normalized → scaled, I²C (low-speed) transactions that
// complete a few ms after LSWRITE, and the LEGO ultrasonic sensor's register map.
// What is plugged in where comes from `devices` (port → 'touch'|'colour'|'ultrasonic'|'goal-marker');
// what those sensors see comes from `source` ({touch(), colourRgb(), distanceCm(), goalMarker()}),
// the digital twin.
const { SensorType: T, SensorMode: M, Status, Ultrasonic: US, Limits } = require('../constants');
const { rgbToAdc } = require('../colour-scale');
const { floor, max, min, round } = Math; // not global lookups: they run every brick ms (docs/nxt.md, "Test speed")
const QUIET_FOREVER = Infinity;

const PORTS = 4;
const TOUCH_PRESSED_RAW = 183; // a pressed switch pulls the ADC low; released reads full scale
const RELEASED_RAW = 1023;
const BOOLEAN_THRESHOLD = 460; // scaled = 1 when normalized ≤ 460 (45 % of 1023)
const COLOUR_TYPES = new Set([T.COLOR_FULL, T.COLOR_RED, T.COLOR_GREEN, T.COLOR_BLUE, T.COLOR_NONE]);
const LS_TYPES = new Set([T.LOWSPEED, T.LOWSPEED_9V]);
const ULTRASONIC_PING_MS = 50; // continuous mode refreshes the measurement about every 50 ms

/** ms the data stays invalid after SETINPUTMODE changed the type (§2.2 INVALID_RELOAD_*). */
function invalidWindowMs(type) {
  if (COLOUR_TYPES.has(type)) return 400;
  if (type === T.SOUND_DB || type === T.SOUND_DBA) return 300;
  return 20;
}

// The identification strings (§4). A read that starts on one of these registers answers the string,
// NUL-padded: the type string's window overlaps the factory constants at 0x11–0x13, which a read
// starting there answers instead.
const US_STRINGS = new Map([
  [US.REG_VERSION, 'V1.0'], [US.REG_PRODUCT_ID, 'LEGO'], [US.REG_SENSOR_TYPE, 'Sonar'], [US.REG_UNITS, '10E-2m'],
]);

function createUltrasonicRegisters() {
  const regs = new Uint8Array(256);
  regs[US.REG_FACTORY_ZERO] = 0x00;
  regs[US.REG_FACTORY_SCALE_FACTOR] = 0x01;
  regs[US.REG_FACTORY_SCALE_DIVISOR] = 0x0e;
  regs[US.REG_COMMAND] = US.CMD_CONTINUOUS;
  regs.fill(US.NO_ECHO, US.REG_MEASUREMENT_0, US.REG_MEASUREMENT_0 + 8);
  return regs;
}

const DEBOUNCE_MS = 100; // DEBOUNCERELOAD: after a counted edge the next is ignored this long
const COUNTING = new Set([M.TRANSITION_COUNT, M.PERIOD_COUNTER]);
const newCounter = () => ({ boolean: false, debounce: 0, edges: 0, value: 0 });

/**
 * @param {{devices: Object<number,string>, source: {touch(): boolean, colourRgb(): {r,g,b}, distanceCm(): number},
 *   classifyColour: function({r,g,b}): number, lsDelayMs?: number, ultrasonicEchoMs?: number}} options
 *   ultrasonicEchoMs: after a single-shot ping the measurement registers keep the last value this long
 */
function createInputs({ devices, source, classifyColour, lsDelayMs = 3, ultrasonicEchoMs = 0 }) {
  let now = 0;
  const ports = Array.from({ length: PORTS }, () => ({
    type: T.NO_SENSOR, mode: M.RAW, counting: false, invalidUntil: 0, counter: newCounter(),
    ls: { state: 'idle', doneAt: 0, tx: null, rxLength: 0, buffer: [] },
  }));
  const ultrasonic = { regs: createUltrasonicRegisters(), lastPing: -Infinity, echoAt: null };

  const deviceAt = (port) => devices[port];
  // Where the ultrasonic sensor is plugged in (the wiring is fixed for the brick's life).
  const usPort = Object.keys(devices).find((p) => devices[p] === 'ultrasonic');
  const isValid = (port) => {
    const p = ports[port];
    if (now < p.invalidUntil) return false;
    // A colour type with no colour sensor never finishes calibrating (CalibrationState SENSOROFF).
    return !(COLOUR_TYPES.has(p.type) && deviceAt(port) !== 'colour');
  };

  function setMode(port, type, mode) {
    const p = ports[port];
    p.invalidUntil = now + (type !== p.type ? invalidWindowMs(type) : 1);
    p.type = type;
    p.mode = mode;
    p.counting = COUNTING.has(mode & ~M.SLOPE_MASK) && !LS_TYPES.has(type); // counts edges every ms
    p.counter = newCounter();
    p.ls = { state: 'idle', doneAt: 0, tx: null, rxLength: 0, buffer: [] };
  }

  // raw and normalized ADC values for the analogue types.
  function analogue(port) {
    const p = ports[port];
    const device = deviceAt(port);
    if (p.type === T.SWITCH) {
      const pressed = (device === 'touch' && source.touch()) || (device === 'goal-marker' && source.goalMarker());
      const raw = pressed ? TOUCH_PRESSED_RAW : RELEASED_RAW;
      return { raw, normalized: raw };
    }
    if (COLOUR_TYPES.has(p.type) && p.type !== T.COLOR_FULL && device === 'colour') {
      const rgb = source.colourRgb();
      const ambient = round((rgb.r + rgb.g + rgb.b) / 3);
      const channel = { [T.COLOR_RED]: rgb.r, [T.COLOR_GREEN]: rgb.g, [T.COLOR_BLUE]: rgb.b, [T.COLOR_NONE]: ambient }[p.type];
      const raw = rgbToAdc(channel);
      return { raw, normalized: max(0, min(1023, round(((raw - 71) * 100) / 93))) };
    }
    return { raw: 0, normalized: 0 };
  }

  function scaledOf(p, normalized) {
    switch (p.mode & ~M.SLOPE_MASK) {
      case M.BOOLEAN: return normalized <= BOOLEAN_THRESHOLD ? 1 : 0;
      case M.PCT_FULL_SCALE: return floor((normalized * 100) / 1023);
      default: return normalized;
    }
  }

  // The counting modes (cInputCalcSensorValue): every boolean edge (TRANSITIONCNT) or every full
  // press-and-release (PERIODCOUNTER) adds one to SensorValue, with a 100 ms debounce after each.
  function count(port) {
    const p = ports[port];
    const c = p.counter;
    const now = analogue(port).normalized <= BOOLEAN_THRESHOLD;
    if (c.debounce > 0) {
      c.debounce -= 1;
      return;
    }
    if (now === c.boolean) return;
    c.debounce = DEBOUNCE_MS;
    c.boolean = now;
    if ((p.mode & ~M.SLOPE_MASK) === M.TRANSITION_COUNT) c.value += 1;
    else if (++c.edges > 1 && !now) {
      c.edges = 0;
      c.value += 1;
    }
  }

  /** GETINPUTVALUES's fields. */
  function values(port) {
    const p = ports[port];
    const valid = isValid(port);
    // (Read at every poll of a moving robot: one object, no spreads.)
    const fields = (raw, normalized, scaled, calibratedValue) => ({
      port, valid, calibrated: false, sensorType: p.type, sensorMode: p.mode, raw, normalized, scaled, calibratedValue,
    });
    if (!valid || LS_TYPES.has(p.type) || p.type === T.NO_SENSOR) return fields(0, 0, 0, 0);
    // COLORFULL writes only the colour number; raw and normalized are not updated (§5).
    if (p.type === T.COLOR_FULL) return fields(0, 0, classifyColour(source.colourRgb()), 0);
    const { raw, normalized } = analogue(port);
    const scaled = COUNTING.has(p.mode & ~M.SLOPE_MASK) ? p.counter.value : scaledOf(p, normalized);
    return fields(raw, normalized, scaled, normalized);
  }

  function resetScaled(port) {
    // Only the counting modes keep a running SensorValue to zero; the others recompute it every ms.
    ports[port].counter.value = 0;
  }

  function measureUltrasonic() {
    const cm = source.distanceCm();
    const regs = ultrasonic.regs;
    regs.fill(US.NO_ECHO, US.REG_MEASUREMENT_0, US.REG_MEASUREMENT_0 + 8);
    regs[US.REG_MEASUREMENT_0] = cm >= US.NO_ECHO || !Number.isFinite(cm) ? US.NO_ECHO : max(0, round(cm));
    ultrasonic.lastPing = now;
  }

  // One I²C transfer with the device on `port`: bytes read back, or null for a NACK.
  function transfer(port, tx, rxLength) {
    const p = ports[port];
    if (deviceAt(port) !== 'ultrasonic' || p.type !== T.LOWSPEED_9V || tx[0] !== US.ADDRESS || tx.length < 2) return null;
    const regs = ultrasonic.regs;
    const reg = tx[1];
    if (rxLength === 0) {
      tx.slice(2).forEach((b, i) => { regs[reg + i] = b; });
      // A single shot: the echo is measured and in the registers only after the sound's round trip.
      if (reg === US.REG_COMMAND && tx[2] === US.CMD_SINGLE_SHOT) ultrasonic.echoAt = now + ultrasonicEchoMs;
      return [];
    }
    if (US_STRINGS.has(reg)) {
      const text = new TextEncoder().encode(US_STRINGS.get(reg));
      return Array.from({ length: rxLength }, (_, i) => (i < text.length ? text[i] : 0));
    }
    return Array.from(regs.slice(reg, reg + rxLength));
  }

  /** LSWRITE: a status byte (§2.3). */
  function lsWrite(port, txData, rxLength) {
    if (txData.length > Limits.LS_BUFFER || rxLength > Limits.LS_BUFFER) return Status.ILLEGAL_SIZE;
    const p = ports[port];
    if (!LS_TYPES.has(p.type) || !isValid(port) || p.ls.state === 'busy') return Status.COMM_CHANNEL_NOT_READY;
    Object.assign(p.ls, { state: 'busy', doneAt: now + lsDelayMs + rxLength, tx: Array.from(txData), rxLength });
    return Status.SUCCESS;
  }

  function lsStatus(port) {
    const p = ports[port];
    if (!LS_TYPES.has(p.type) || !isValid(port)) return Status.COMM_CHANNEL_NOT_READY;
    if (p.ls.state === 'busy') return Status.PENDING_COMMUNICATION;
    if (p.ls.state === 'error') return Status.BUS_ERROR;
    return Status.SUCCESS;
  }

  /** LSGETSTATUS: {status, bytesReady}. */
  function lsGetStatus(port) {
    const status = lsStatus(port);
    return { status, bytesReady: status === Status.SUCCESS ? ports[port].ls.buffer.length : 0 };
  }

  /** LSREAD: {status, bytes}; returns and consumes every ready byte. */
  function lsRead(port) {
    const status = lsStatus(port);
    if (status !== Status.SUCCESS) return { status, bytes: [] };
    const bytes = ports[port].ls.buffer;
    ports[port].ls.buffer = [];
    return { status, bytes };
  }

  function tick() {
    now += 1;
    const regs = ultrasonic.regs;
    if (ultrasonic.echoAt !== null && now >= ultrasonic.echoAt) {
      ultrasonic.echoAt = null;
      measureUltrasonic();
    }
    if (usPort !== undefined && ports[usPort].type === T.LOWSPEED_9V && regs[US.REG_COMMAND] === US.CMD_CONTINUOUS &&
      now - ultrasonic.lastPing >= ULTRASONIC_PING_MS) {
      measureUltrasonic();
    }
    for (let port = 0; port < PORTS; port++) {
      const p = ports[port];
      if (p.counting && isValid(port)) count(port);
      if (p.ls.state !== 'busy' || now < p.ls.doneAt) continue;
      const rx = transfer(port, p.ls.tx, p.ls.rxLength);
      if (rx === null) {
        p.ls.state = 'error';
        continue;
      }
      // Bytes pile up in a 16-byte buffer until an LSREAD takes them (§2.3).
      p.ls.buffer = p.ls.buffer.concat(rx).slice(-Limits.LS_BUFFER);
      p.ls.state = 'idle';
    }
  }

  /** How many coming ms would change nothing but the time (a virtual clock skips them). */
  function quietFor() {
    let at = QUIET_FOREVER; // the next ms at which something happens (the tick reaching it acts)
    if (ultrasonic.echoAt !== null) at = ultrasonic.echoAt;
    if (usPort !== undefined && ports[usPort].type === T.LOWSPEED_9V && ultrasonic.regs[US.REG_COMMAND] === US.CMD_CONTINUOUS) {
      at = min(at, ultrasonic.lastPing + ULTRASONIC_PING_MS);
    }
    for (const p of ports) {
      if (p.counting) return 0;
      if (p.ls.state === 'busy') at = min(at, p.ls.doneAt);
    }
    return max(0, at - now - 1);
  }

  /** Program start/stop (§7.5): every input back to NO_SENSOR. */
  function resetAll() {
    for (let port = 0; port < PORTS; port++) setMode(port, T.NO_SENSOR, M.RAW);
  }

  /** The Input module IOMap (416 bytes): INPUTSTRUCT ×4 then COLORSTRUCT ×4 (§5). */
  function ioMap() {
    const map = new Uint8Array(416);
    const view = new DataView(map.buffer);
    ports.forEach((p, port) => {
      const v = values(port);
      const at = 20 * port;
      view.setUint16(at + 2, v.raw, true);
      view.setUint16(at + 4, v.normalized, true);
      view.setInt16(at + 6, v.scaled, true);
      map[at + 8] = p.type;
      map[at + 9] = p.mode;
      map[at + 10] = v.scaled ? 1 : 0;
      map[at + 16] = v.valid ? 0 : 1;
      const c = 80 + 84 * port;
      if (deviceAt(port) === 'colour' && COLOUR_TYPES.has(p.type) && v.valid) {
        const rgb = source.colourRgb();
        const adc = [rgb.r, rgb.g, rgb.b].map(rgbToAdc);
        const ambient = 0; // the emulated arena is lit evenly: nothing to subtract
        [...adc, ambient].forEach((a, i) => {
          view.setUint16(c + 52 + 2 * i, a, true);
          view.setUint16(c + 60 + 2 * i, a, true);
          view.setInt16(c + 68 + 2 * i, a, true);
        });
        map[c + 80] = 0;
      } else {
        map[c + 80] = 0x02; // SENSOROFF
      }
    });
    return map;
  }

  return {
    setMode, values, resetScaled, lsWrite, lsGetStatus, lsRead, tick, resetAll, ioMap, quietFor,
    /** `ms` quiet ms (quietFor) at once. */
    skip(ms) { now += ms; },
    isPortValid: (port) => port >= 0 && port < PORTS,
  };
}

module.exports = { createInputs, PORTS, TOUCH_PRESSED_RAW, BOOLEAN_THRESHOLD };
