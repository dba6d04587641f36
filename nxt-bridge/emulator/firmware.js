'use strict';
// An NXT brick with the stock firmware, at the telegram level (§9 checklist). Clock-injected and
// deterministic: nothing happens between calls to tick(); each tick is one firmware millisecond in
// which the outputs and inputs update and at most one queued telegram is executed (§1.1).
// Pure code: the pty host (pty-host-node.js) feeds it bytes on the wall clock, tests on their own.
const { encodeReply, encodeStatusReply, decodeRequest, CodecError } = require('../codec');
const { CommandType, Status: S, ColourNumber, Limits, ModuleId, Property, OutputPort } = require('../constants');
const { createOutputs, PORTS: OUTPUTS } = require('./motors');
const { createInputs, PORTS: INPUTS } = require('./inputs');
const { createFileStore } = require('./files');
const { createVm } = require('./vm/vm');

const DEFAULT_ADDRESS = [0x00, 0x16, 0x53, 0x0a, 0x0b, 0x0c]; // LEGO's OUI 00:16:53
const FIRMWARE_1_29 = { protocolMinor: 0x7c, protocolMajor: 1, firmwareMinor: 0x1d, firmwareMajor: 1 };
const OUTPUT_MAP_BYTES = 96; // three 32-byte OUTPUT structs (§6)
const MAPPED_MODULES = [
  { moduleName: 'Output.mod', moduleId: ModuleId.OUTPUT, ioMapSize: OUTPUT_MAP_BYTES },
  { moduleName: 'Input.mod', moduleId: ModuleId.INPUT, ioMapSize: 416 },
];

// Reference RGB of the six colour numbers, for the emulator's own nearest-colour rule (§5).
const COLOUR_NUMBER_RGB = [
  [ColourNumber.BLACK, [0, 0, 0]], [ColourNumber.BLUE, [52, 93, 169]], [ColourNumber.GREEN, [89, 176, 60]],
  [ColourNumber.YELLOW, [237, 237, 49]], [ColourNumber.RED, [215, 50, 41]], [ColourNumber.WHITE, [255, 255, 255]],
];
function nearestColourNumber({ r, g, b }) {
  let best = ColourNumber.BLACK;
  let bestDistance = Infinity;
  for (const [n, [R, G, B]] of COLOUR_NUMBER_RGB) {
    const d = (r - R) ** 2 + (g - G) ** 2 + (b - B) ** 2;
    if (d < bestDistance) { best = n; bestDistance = d; }
  }
  return best;
}

const NOTHING_ATTACHED = Object.freeze({
  touch: () => false, colourRgb: () => ({ r: 0, g: 0, b: 0 }), distanceCm: () => 255, goalMarker: () => false,
});

/**
 * @param {object} [options]
 * @param {string} [options.name] brick name (GET DEVICE INFO), at most 15 characters
 * @param {number[]} [options.address] 6-byte Bluetooth address
 * @param {number} [options.batteryMv]
 * @param {{source?: object, afterTick?: function}} [options.twin] sensor source and motion hook (twin.js)
 * @param {Object<number,string>} [options.devices] input port → 'touch'|'colour'|'ultrasonic'
 * @param {number} [options.overshootDeg] coasting past a tacho goal at power 100
 * @param {number} [options.sleepTimeoutMs] 0 = never sleep
 * @param {number} [options.timeScale] brick ms per wall ms when a host runs the brick faster than real
 *   time: the sleep timer then counts wall time, so a client's keep-alive rhythm still works
 * @param {function(Uint8Array)} [options.onReply] called with each reply telegram (unframed)
 * @param {number} [options.instructionsPerMs] the VM's instruction budget per ms (vm/vm.js)
 */
function createFirmware(options = {}) {
  const {
    address = DEFAULT_ADDRESS, batteryMv = 7800, twin = {}, overshootDeg = 0, lsDelayMs = 3,
    devices = { 0: 'touch', 2: 'colour', 3: 'ultrasonic' }, onReply = () => {}, timeScale = 1,
  } = options;
  let name = (options.name || 'NXT').slice(0, Limits.BRICK_NAME_FIELD);
  let sleepTimeoutMs = options.sleepTimeoutMs === undefined ? 600000 : options.sleepTimeoutMs;
  let now = 0;
  let lastKeepAlive = 0;
  let asleep = false;
  let program = null;
  let vm = null; // the running executable's VM, while `program` runs
  let lastRun = null; // how the last program ended: {fileName, status: 'done'|'stopped'|'error'|'aborted', message}
  let soundLevel = 3;
  const queue = [];
  const sounds = [];
  const mailboxes = Array.from({ length: Limits.MAILBOXES }, () => []);
  const moduleSearches = new Map();

  const outputs = createOutputs({ overshootDeg });
  const inputs = createInputs({
    devices, source: twin.source || NOTHING_ATTACHED, classifyColour: twin.classifyColour || nearestColourNumber, lsDelayMs,
  });
  const files = createFileStore();

  const ok = (values = {}) => ({ status: S.SUCCESS, values });
  const fail = (status, values = {}) => ({ status, values });
  const badOutput = (port) => !(port >= 0 && port < OUTPUTS);
  const badInput = (port) => !(port >= 0 && port < INPUTS);

  function resetDevices() {
    outputs.resetAll();
    inputs.resetAll();
  }

  function outputMap() {
    const map = new Uint8Array(OUTPUT_MAP_BYTES);
    const view = new DataView(map.buffer);
    for (let port = 0; port < OUTPUTS; port++) {
      const s = outputs.state(port);
      const at = 32 * port;
      view.setInt32(at, s.tachoCount, true);
      view.setInt32(at + 4, s.blockTachoCount, true);
      view.setInt32(at + 8, s.rotationCount, true);
      view.setUint32(at + 12, s.tachoLimit, true);
      map[at + 19] = s.mode;
      view.setInt8(at + 20, s.power);
      view.setInt8(at + 21, Math.round(outputs.speedOf(port) * 100));
      map[at + 25] = s.runState;
      map[at + 26] = s.regulationMode;
      view.setInt8(at + 28, s.turnRatio);
    }
    return map;
  }

  function moduleFound(handle, search) {
    const m = search.modules[search.next++];
    if (!m) {
      moduleSearches.delete(handle);
      return fail(S.MODULE_NOT_FOUND);
    }
    return ok({ handle, moduleName: m.moduleName, moduleId: m.moduleId, moduleSize: 0, ioMapSize: m.ioMapSize });
  }

  function fromFiles(result) {
    const { status, ...values } = result;
    return { status, values };
  }

  const handlers = {
    startProgram({ fileName }) {
      if (!files.has(fileName)) return fail(S.ILLEGAL_VALUE);
      resetDevices();
      program = fileName;
      mailboxes.forEach((box) => { box.length = 0; });
      activate(fileName);
      return ok();
    },
    stopProgram() {
      if (!program) return fail(S.NO_ACTIVE_PROGRAM);
      endProgram('aborted', 'stopped by STOPPROGRAM');
      return ok();
    },
    playSoundFile({ fileName, loop }) {
      if (!files.has(fileName)) return fail(S.ILLEGAL_VALUE);
      sounds.push({ at: now, fileName, loop });
      return ok();
    },
    playTone({ frequencyHz, durationMs }) {
      sounds.push({ at: now, frequencyHz, durationMs });
      return ok();
    },
    stopSoundPlayback: () => ok(),
    setOutputState(v) {
      if (v.port === OutputPort.ALL) {
        for (let p = 0; p < OUTPUTS; p++) outputs.set(p, v);
        return ok();
      }
      if (badOutput(v.port)) return fail(S.ILLEGAL_VALUE);
      outputs.set(v.port, v);
      return ok();
    },
    setInputMode({ port, sensorType, sensorMode }) {
      if (badInput(port)) return fail(S.ILLEGAL_VALUE);
      inputs.setMode(port, sensorType, sensorMode);
      return ok();
    },
    getOutputState: ({ port }) => (badOutput(port) ? fail(S.ILLEGAL_VALUE) : ok(outputs.state(port))),
    getInputValues: ({ port }) => (badInput(port) ? fail(S.ILLEGAL_VALUE) : ok(inputs.values(port))),
    resetInputScaledValue({ port }) {
      if (badInput(port)) return fail(S.ILLEGAL_VALUE);
      inputs.resetScaled(port);
      return ok();
    },
    messageWrite({ inbox, message }) {
      if (!program) return fail(S.NO_ACTIVE_PROGRAM);
      if (inbox >= Limits.MAILBOXES) return fail(S.ILLEGAL_MAILBOX);
      if (message.length < 1 || message.length > Limits.MAX_MESSAGE_SIZE || message[message.length - 1] !== 0) {
        return fail(S.ILLEGAL_VALUE);
      }
      const box = mailboxes[inbox];
      if (box.length === Limits.MAILBOX_DEPTH) box.shift(); // full: the oldest message is dropped
      box.push(message);
      return ok();
    },
    messageRead({ remoteInbox, localInbox, remove }) {
      if (!program) return fail(S.NO_ACTIVE_PROGRAM);
      if (remoteInbox >= Limits.MAILBOXES) return fail(S.ILLEGAL_MAILBOX);
      const box = mailboxes[remoteInbox];
      if (box.length === 0) return fail(S.MAILBOX_EMPTY, { localInbox });
      const message = remove ? box.shift() : box[0];
      return ok({ localInbox, size: message.length, data: message });
    },
    resetMotorPosition({ port, relative }) {
      if (badOutput(port)) return fail(S.ILLEGAL_VALUE);
      outputs.resetPosition(port, relative);
      return ok();
    },
    getBatteryLevel: () => ok({ millivolts: batteryMv }),
    keepAlive() {
      lastKeepAlive = now;
      return ok({ sleepTimeoutMs });
    },
    lsGetStatus({ port }) {
      if (badInput(port)) return fail(S.ILLEGAL_VALUE);
      const { status, bytesReady } = inputs.lsGetStatus(port);
      return { status, values: { bytesReady } };
    },
    lsWrite({ port, txData, rxLength }) {
      if (badInput(port)) return fail(S.ILLEGAL_VALUE);
      return fail(inputs.lsWrite(port, txData, rxLength));
    },
    lsRead({ port }) {
      if (badInput(port)) return fail(S.ILLEGAL_VALUE);
      const { status, bytes } = inputs.lsRead(port);
      return { status, values: { bytesRead: bytes.length, data: bytes } };
    },
    getCurrentProgramName: () => (program ? ok({ fileName: program }) : fail(S.NO_ACTIVE_PROGRAM)),
    getButtonState: () => fail(S.UNKNOWN_COMMAND), // not implemented by the stock firmware
    datalogRead: () => ok({ size: 0 }),
    datalogSetTimes: () => ok(),
    btGetContactCount: () => ok({ count: 0 }),
    btGetContactName: () => fail(S.ILLEGAL_VALUE),
    btGetConnCount: () => ok({ count: 1 }), // the PC talking to us
    btGetConnName: ({ index }) => (index === 0 ? ok({ deviceType: 0, name: 'PC' }) : fail(S.ILLEGAL_VALUE)),
    setProperty({ property, value }) {
      if (property === Property.SLEEP_TIMEOUT) sleepTimeoutMs = value;
      else if (property === Property.SOUND_LEVEL) soundLevel = Math.min(4, value);
      else if (property !== Property.BT_ON_OFF) return fail(S.UNKNOWN_COMMAND);
      return ok();
    },
    getProperty({ property }) {
      if (property === Property.SLEEP_TIMEOUT) return ok({ property, value: sleepTimeoutMs });
      if (property === Property.SOUND_LEVEL) return ok({ property, value: soundLevel });
      if (property === Property.BT_ON_OFF) return ok({ property, value: 1 });
      return fail(S.UNKNOWN_COMMAND);
    },
    updateResetCount({ port }) {
      if (badOutput(port)) return fail(S.ILLEGAL_VALUE);
      outputs.resetCount(port);
      return ok();
    },
    // System commands.
    openRead: ({ fileName }) => fromFiles(files.openRead(fileName)),
    openWrite: ({ fileName, fileSize }) => fromFiles(files.openWrite(fileName, fileSize)),
    openWriteLinear: ({ fileName, fileSize }) => fromFiles(files.openWrite(fileName, fileSize)),
    openWriteData: ({ fileName, fileSize }) => fromFiles(files.openWrite(fileName, fileSize)),
    openAppendData: () => fail(S.APPEND_NOT_POSSIBLE), // data logging files are not emulated
    read: ({ handle, count }) => fromFiles(files.read(handle, count)),
    write: ({ handle, data }) => fromFiles(files.write(handle, data)),
    close: ({ handle }) => fromFiles(files.close(handle)),
    delete: ({ fileName }) => fromFiles(files.remove(fileName)),
    findFirst: ({ pattern }) => fromFiles(files.findFirst(pattern)),
    findNext: ({ handle }) => fromFiles(files.findNext(handle)),
    getFirmwareVersion: () => ok(FIRMWARE_1_29),
    findFirstModule({ pattern }) {
      const wanted = pattern.toLowerCase();
      const modules = MAPPED_MODULES.filter((m) => wanted === '*.*' || wanted === '*.mod' || wanted === m.moduleName.toLowerCase());
      const handle = [...Array(Limits.MAX_FILE_HANDLES).keys()].find((h) => !moduleSearches.has(h));
      if (handle === undefined) return fail(S.NO_MORE_HANDLES);
      const search = { modules, next: 0 };
      moduleSearches.set(handle, search);
      return moduleFound(handle, search);
    },
    findNextModule({ handle }) {
      const search = moduleSearches.get(handle);
      return search ? moduleFound(handle, search) : fail(S.ILLEGAL_HANDLE);
    },
    closeModuleHandle({ handle }) {
      moduleSearches.delete(handle);
      return ok({ handle });
    },
    ioMapRead({ moduleId, offset, count }) {
      const map = moduleId === ModuleId.INPUT ? inputs.ioMap() : moduleId === ModuleId.OUTPUT ? outputMap() : null;
      if (!map) return fail(S.MODULE_NOT_FOUND, { moduleId });
      if (offset + count > map.length) return fail(S.OUT_OF_BOUNDARY, { moduleId });
      return ok({ moduleId, count, data: map.slice(offset, offset + count) });
    },
    ioMapWrite: ({ moduleId }) => fail(S.UNDEFINED_ERROR, { moduleId }), // writing firmware state is not emulated
    boot: () => fail(S.UNDEFINED_ERROR), // USB only (§1.2)
    btFactoryReset: () => fail(S.UNDEFINED_ERROR), // USB only
    setBrickName({ name: newName }) {
      name = newName;
      return ok();
    },
    btGetAddress: () => ok({ address: [...address, 0] }),
    getDeviceInfo: () => ok({ name, address: [...address, 0], linkQuality: [0, 0, 0, 0], freeFlash: files.freeBytes() }),
    deleteUserFlash() {
      files.deleteAll();
      return ok();
    },
    pollCommandLength: ({ buffer }) => ok({ buffer, length: 0 }),
    pollCommand: ({ buffer }) => ok({ buffer, count: 0 }),
  };

  function readWholeFile(fileName) {
    const open = files.openRead(fileName);
    const { data } = files.read(open.handle, open.fileSize);
    files.close(open.handle);
    return data;
  }

  // The VM loads the executable as the firmware activates it; a file it cannot run ends the
  // program at once (a real brick shows "File error!"), which lastRun reports.
  function activate(fileName) {
    try {
      vm = createVm(readWholeFile(fileName), {
        outputs, inputs, files, sounds, now: () => now, instructionsPerMs: options.instructionsPerMs, seed: options.seed,
      });
    } catch (err) {
      if (!err.userFacing) throw err;
      endProgram('error', err.message);
    }
  }

  function endProgram(status, message) {
    lastRun = { fileName: program, status, message };
    program = null;
    vm = null;
    resetDevices();
  }

  /** Executes one telegram now; returns the reply telegram, or null when none is due (§1.3, §9.2–9.3). */
  function execute(telegram) {
    let request;
    try {
      request = decodeRequest(telegram);
    } catch (err) {
      if (!(err instanceof CodecError) || telegram.length < 2) return null;
      // A truncated request: the firmware would read stale buffer bytes. We answer deterministically.
      const replyWanted = (telegram[0] & 0x80) === 0 && (telegram[0] === CommandType.DIRECT || telegram[0] === CommandType.SYSTEM);
      const status = telegram[0] === CommandType.SYSTEM ? S.UNDEFINED_ERROR : S.INSANE_PACKET;
      return replyWanted ? encodeStatusReply(telegram[1], status) : null;
    }
    const kind = request.type & 0x7f;
    if (kind !== CommandType.DIRECT && kind !== CommandType.SYSTEM) return null; // replies and unknown types: ignored
    if (!request.command) {
      if (!request.replyWanted) return null;
      return encodeStatusReply(request.op, request.system ? S.UNDEFINED_ERROR : S.UNKNOWN_COMMAND);
    }
    const { status, values } = handlers[request.command.name](request.values);
    if (!request.replyWanted) return null;
    return encodeReply(request.command.name, status, values);
  }

  function tick() {
    now += 1;
    if (!asleep && sleepTimeoutMs > 0 && (now - lastKeepAlive) / timeScale >= sleepTimeoutMs) {
      asleep = true; // powered off: no motors, no answers
      resetDevices();
    }
    outputs.tick();
    if (twin.afterTick) twin.afterTick(outputs, now);
    inputs.tick();
    if (vm && !asleep) {
      vm.tick();
      if (vm.ended) endProgram(vm.ended.status, vm.ended.message);
    }
    const telegram = queue.shift();
    if (telegram && !asleep) {
      const reply = execute(telegram);
      if (reply) onReply(reply);
    }
  }

  return {
    /** Queues a telegram (unframed); it runs on a later tick, one per ms. */
    receive(telegram) {
      queue.push(Uint8Array.from(telegram));
    },
    tick,
    advance(ms) {
      for (let i = 0; i < ms; i++) tick();
    },
    execute,
    get now() { return now; },
    get name() { return name; },
    get queued() { return queue.length; },
    get asleep() { return asleep; },
    get program() { return program; },
    /** How the last program ended (null before the first ends): {fileName, status, message}. */
    get lastRun() { return lastRun; },
    sounds,
    outputs,
    /** Places a file in flash directly (as if uploaded), e.g. a program for STARTPROGRAM. */
    storeFile(fileName, data) {
      const open = files.openWrite(fileName, data.length);
      if (open.status !== S.SUCCESS) throw new Error(`cannot store ${fileName}: status 0x${open.status.toString(16)}`);
      files.write(open.handle, Uint8Array.from(data));
      files.close(open.handle);
    },
  };
}

module.exports = { createFirmware, nearestColourNumber };
