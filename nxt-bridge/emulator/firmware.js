'use strict';
// An NXT brick with the stock firmware, at the telegram level (§9 checklist). Clock-injected and
// deterministic: nothing happens between calls to tick(); each tick is one firmware millisecond in
// which the outputs and inputs update and at most one queued telegram is executed (§1.1).
// Pure code: the pty host (pty-host-node.js) feeds it bytes on the wall clock, tests on their own.
const { encodeReply, encodeStatusReply, decodeRequest, CodecError } = require('../codec');
const { CommandType, DirectOp, Status: S, ColourNumber, Limits, ModuleId, Property, OutputPort } = require('../constants');
const { createOutput, PORTS: OUTPUTS, IOMAP_BYTES: OUTPUT_MAP_BYTES, Flag } = require('./output');
const { createInputs, PORTS: INPUTS } = require('./inputs');
const { createFileStore } = require('./files');
const { createVm } = require('./vm/vm');
const { ceil, max, min } = Math; // not global lookups: they run every brick ms (docs/nxt.md, "Test speed")

const DEFAULT_ADDRESS = [0x00, 0x16, 0x53, 0x0a, 0x0b, 0x0c]; // LEGO's OUI 00:16:53
const BT_DEVICE_TABLE = 30; // SIZE_OF_BT_DEVICE_TABLE
const BT_CONNECT_TABLE = 4; // SIZE_OF_BT_CONNECT_TABLE (0: the incoming connection)
const MAX_BT_IOMAP_READ = 119; // SIZE_OF_BTBUF − 9
const MAX_BT_READ = 60000 - 6; // MAX_BT_MSG_SIZE less the reply's own bytes
const MAX_REPLY_BYTES = 0xffff; // what a frame's 2-byte length can say
// Direct commands that only read: with the no-reply bit the firmware does not run them (§12).
const GETTERS = new Set(['getOutputState', 'getInputValues', 'getBatteryLevel', 'lsGetStatus', 'lsRead',
  'getCurrentProgramName', 'messageRead', 'datalogRead', 'btGetContactCount', 'btGetContactName', 'btGetConnCount',
  'btGetConnName', 'getProperty']);
const FIRMWARE_1_29 = { protocolMinor: 0x7c, protocolMajor: 1, firmwareMinor: 0x1d, firmwareMajor: 1 };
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
 * @param {boolean} [options.idealMotors] motors that turn exactly as commanded (motor-model.js)
 * @param {object} [options.motor] realistic motor-model parameters
 * @param {number} [options.ultrasonicEchoMs] a single-shot ping's value is ready this long after the command
 * @param {number} [options.sleepTimeoutMs] 0 = never sleep
 * @param {number} [options.timeScale] brick ms per wall ms when a host runs the brick faster than real
 *   time: the sleep timer then counts wall time, so a client's keep-alive rhythm still works
 * @param {function(Uint8Array)} [options.onReply] called with each reply telegram (unframed)
 * @param {number} [options.instructionsPerMs] the VM's instruction budget per ms (vm/vm.js)
 * @param {function(string, Uint8Array): Uint8Array} [options.tamper] a misbehaving brick for tests: gets each
 *   reply with its command name and returns the reply to send instead
 */
function createFirmware(options = {}) {
  const {
    address = DEFAULT_ADDRESS, batteryMv = 7800, twin = {}, idealMotors = false, lsDelayMs = 3,
    devices = { 0: 'touch', 2: 'colour', 3: 'ultrasonic' }, onReply = () => {}, timeScale = 1, ultrasonicEchoMs = 0,
    tamper = (command, reply) => reply,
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
  let moduleSearch = null; // the loader's one module search (handle 0): {modules, next}

  const output = createOutput({ ideal: idealMotors, motor: options.motor });
  const inputs = createInputs({
    devices, source: twin.source || NOTHING_ATTACHED, classifyColour: twin.classifyColour || nearestColourNumber, lsDelayMs, ultrasonicEchoMs,
  });
  const files = createFileStore();

  const ok = (values = {}) => ({ status: S.SUCCESS, values });
  const fail = (status, values = {}) => ({ status, values });
  const badOutput = (port) => !(port >= 0 && port < OUTPUTS);
  const badInput = (port) => !(port >= 0 && port < INPUTS);

  function resetDevices() {
    output.resetDevices();
    inputs.resetAll();
  }

  // The loader has one module search; its handle byte is always 0, and it stays open on failure.
  function moduleFound() {
    const m = moduleSearch && moduleSearch.modules[moduleSearch.next];
    if (!m) return fail(S.MODULE_NOT_FOUND, { handle: 0 });
    moduleSearch.next += 1;
    return ok({ handle: 0, moduleName: m.moduleName, moduleId: m.moduleId, moduleSize: 0, ioMapSize: m.ioMapSize });
  }

  function ioMapOf(moduleId) {
    if (moduleId === ModuleId.INPUT) return inputs.ioMap();
    if (moduleId === ModuleId.OUTPUT) return output.ioMap();
    return null;
  }

  function fromFiles(result) {
    const { status, ...values } = result;
    return { status, values };
  }

  const handlers = {
    // The file must exist (else 0xC0); the UI then asks the VM to run it, which first checks the
    // executable's header (vm/rxe-reader.js): a file that is not a program is answered SUCCESS but
    // ends at once (lastRun says why).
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
        for (let p = 0; p < OUTPUTS; p++) output.setOutputState(p, v);
        return ok();
      }
      if (badOutput(v.port)) return fail(S.ILLEGAL_VALUE);
      output.setOutputState(v.port, v);
      return ok();
    },
    setInputMode({ port, sensorType, sensorMode }) {
      if (badInput(port)) return fail(S.ILLEGAL_VALUE);
      inputs.setMode(port, sensorType, sensorMode);
      return ok();
    },
    getOutputState: ({ port }) => (badOutput(port) ? fail(S.ILLEGAL_VALUE) : ok(output.state(port))),
    getInputValues: ({ port }) => (badInput(port) ? fail(S.ILLEGAL_VALUE) : ok(inputs.values(port))),
    resetInputScaledValue({ port }) {
      if (badInput(port)) return fail(S.ILLEGAL_VALUE);
      inputs.resetScaled(port);
      return ok();
    },
    // The firmware's order: the size and NUL first (0xC0), then the box (0xEE), then a program (0xEC).
    messageWrite({ inbox, message }) {
      if (message.length < 1 || message.length > Limits.MAX_MESSAGE_SIZE || message[message.length - 1] !== 0) {
        return fail(S.ILLEGAL_VALUE);
      }
      return { status: deliver(inbox, message), values: {} };
    },
    // Getting the size comes first: no program (0xEC), then the box (0xEE), then empty (0x40).
    messageRead({ remoteInbox, localInbox, remove }) {
      if (!program) return fail(S.NO_ACTIVE_PROGRAM, { localInbox });
      if (remoteInbox >= Limits.MAILBOXES) return fail(S.ILLEGAL_MAILBOX, { localInbox });
      const box = mailboxes[remoteInbox];
      if (box.length === 0) return fail(S.MAILBOX_EMPTY, { localInbox });
      const message = remove ? box.shift() : box[0];
      return ok({ localInbox, size: message.length, data: message });
    },
    resetMotorPosition({ port, relative }) {
      if (badOutput(port)) return fail(S.ILLEGAL_VALUE);
      output.outputs[port].Flags |= relative ? Flag.UPDATE_RESET_BLOCK_COUNT : Flag.UPDATE_RESET_ROTATION_COUNT;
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
    // No program writes a data log here: with a program the log is empty (0x40), without one 0xEC.
    datalogRead: () => fail(program ? S.MAILBOX_EMPTY : S.NO_ACTIVE_PROGRAM),
    datalogSetTimes: () => ok(),
    // The tables' sizes, as the firmware answers (not how many entries are in use); an unknown or
    // empty entry is zeros, with SUCCESS.
    btGetContactCount: () => ok({ count: BT_DEVICE_TABLE }),
    btGetContactName: () => ok({ deviceType: 0, name: '' }), // the emulated brick knows no devices
    btGetConnCount: () => ok({ count: BT_CONNECT_TABLE }),
    btGetConnName: ({ index }) => ok(index === 0 ? { deviceType: 0, name: 'PC' } : { deviceType: 0, name: '' }), // 0: the PC talking to us
    setProperty({ property, value }) {
      if (property === Property.SLEEP_TIMEOUT) sleepTimeoutMs = value;
      else if (property === Property.SOUND_LEVEL) soundLevel = min(4, value);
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
      output.outputs[port].Flags |= Flag.UPDATE_RESET_COUNT;
      return ok();
    },
    // System commands.
    openRead: ({ fileName }) => fromFiles(files.openRead(fileName)),
    openWrite: ({ fileName, fileSize }) => fromFiles(files.openWrite(fileName, fileSize)),
    openWriteLinear: ({ fileName, fileSize }) => fromFiles(files.openWrite(fileName, fileSize)),
    openWriteData: ({ fileName, fileSize }) => fromFiles(files.openWrite(fileName, fileSize)),
    openAppendData: () => fail(S.APPEND_NOT_POSSIBLE), // data logging files are not emulated
    // Over Bluetooth a READ longer than one 128-byte buffer goes out as an extended message of at most
    // MAX_BT_MSG_SIZE bytes; a longer one cannot be answered.
    read: ({ handle, count }) => (count > MAX_BT_READ ? fail(S.UNDEFINED_ERROR, { handle, count: 0 }) : fromFiles(files.read(handle, count))),
    write: ({ handle, data }) => fromFiles(files.write(handle, data)),
    close: ({ handle }) => fromFiles(files.close(handle)),
    delete: ({ fileName }) => fromFiles(files.remove(fileName)),
    findFirst: ({ pattern }) => fromFiles(files.findFirst(pattern)),
    findNext: ({ handle }) => fromFiles(files.findNext(handle)),
    getFirmwareVersion: () => ok(FIRMWARE_1_29),
    findFirstModule({ pattern }) {
      const wanted = pattern.toLowerCase();
      moduleSearch = { modules: MAPPED_MODULES.filter((m) => wanted === '*.*' || wanted === '*.mod' || wanted === m.moduleName.toLowerCase()), next: 0 };
      return moduleFound();
    },
    findNextModule: () => moduleFound(),
    closeModuleHandle() {
      moduleSearch = null;
      return ok({ handle: 0 });
    },
    // Over Bluetooth at most 119 bytes (a 128-byte buffer less the wrapping): a longer count is cut to
    // that. The data is always that long, zero-padded past what was read; `count` says what was.
    ioMapRead({ moduleId, offset, count }) {
      const length = min(count, MAX_BT_IOMAP_READ);
      const data = new Uint8Array(length);
      const map = ioMapOf(moduleId);
      if (!map) return fail(S.MODULE_NOT_FOUND, { moduleId, count: 0, data });
      if (offset + length > map.length) return fail(S.OUT_OF_BOUNDARY, { moduleId, count: 0, data });
      data.set(map.subarray(offset, offset + length));
      return ok({ moduleId, count: length, data });
    },
    // The bytes land in the module's IOMap (c_loader's IOMAPWRITE: the module by id, then the
    // offset and count within its map, else OUTOFBOUNDERY; the count written is echoed). The Output
    // module then acts on them as on a program's writes: on its next ms, by the Flags written.
    // Writing the Input module's map is not emulated (an UNDEFINED_ERROR, where the brick accepts it).
    ioMapWrite({ moduleId, offset, count, data }) {
      const map = ioMapOf(moduleId);
      if (!map) return fail(S.MODULE_NOT_FOUND, { moduleId, count: 0 });
      if (offset + count > map.length) return fail(S.OUT_OF_BOUNDARY, { moduleId, count: 0 });
      if (moduleId !== ModuleId.OUTPUT) return fail(S.UNDEFINED_ERROR, { moduleId, count: 0 });
      output.writeIoMap(offset, data.subarray(0, count));
      return ok({ moduleId, count });
    },
    boot: () => fail(S.UNDEFINED_ERROR), // USB only (§1.2)
    btFactoryReset: () => fail(S.UNDEFINED_ERROR), // USB only
    setBrickName({ name: newName }) {
      name = newName.slice(0, Limits.BRICK_NAME_FIELD); // the Bluetooth name keeps 15 characters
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
        outputs: output, inputs, files, sounds, now: () => now, instructionsPerMs: options.instructionsPerMs, seed: options.seed,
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


  // A message into a box, as cCmdMessageWrite: 0xEE for a box ≥ 20, 0xEC with no program; a full
  // box drops its oldest message.
  function deliver(inbox, message) {
    if (inbox >= Limits.MAILBOXES) return S.ILLEGAL_MAILBOX;
    if (!program) return S.NO_ACTIVE_PROGRAM;
    const box = mailboxes[inbox];
    if (box.length === Limits.MAILBOX_DEPTH) box.shift();
    box.push(message);
    return S.SUCCESS;
  }

  // A reply telegram from the PC: only a MESSAGEREAD reply does something (its message goes to the
  // local box it names); nothing is ever answered.
  function incomingReply(telegram) {
    if (telegram[1] !== DirectOp.MESSAGE_READ || telegram.length < 5 || telegram[2] !== S.SUCCESS) return;
    const [box, size] = [telegram[3], telegram[4]];
    const message = telegram.subarray(5, 5 + size);
    if (size > 0 && size <= Limits.MAX_MESSAGE_SIZE && message.length === size && message[size - 1] === 0) deliver(box, Uint8Array.from(message));
  }

  /**
   * Handles one request telegram (unframed) now, as the firmware's Comm and Cmd modules do; returns
   * the reply telegram, or null when none is due (§1.3, §9.2–9.3, §12). Pure with respect to its
   * input: any byte sequence gets an answer that fits a frame, or none; nothing throws.
   */
  function execute(telegram) {
    if (telegram.length >= 2 && telegram[0] === CommandType.REPLY) {
      incomingReply(telegram);
      return null;
    }
    let request;
    try {
      request = decodeRequest(telegram);
    } catch (err) {
      if (!(err instanceof CodecError) || telegram.length < 2) return null;
      // A truncated request: the firmware would read stale buffer bytes. We answer deterministically.
      const replyWanted = telegram[0] === CommandType.DIRECT || telegram[0] === CommandType.SYSTEM;
      const status = telegram[0] === CommandType.SYSTEM ? S.UNDEFINED_ERROR : S.INSANE_PACKET;
      return replyWanted ? encodeStatusReply(telegram[1], status) : null;
    }
    const kind = request.type & 0x7f;
    if (kind !== CommandType.DIRECT && kind !== CommandType.SYSTEM) return null; // unknown types: ignored
    if (!request.command) {
      if (!request.replyWanted) return null;
      return encodeStatusReply(request.op, request.system ? S.UNDEFINED_ERROR : S.UNKNOWN_COMMAND);
    }
    const { name: command } = request.command;
    // Without a reply buffer the direct-command handler skips its getters (§12): nothing is read or removed.
    if (!request.replyWanted && GETTERS.has(command)) return null;
    try {
      const { status, values } = handlers[command](request.values);
      if (!request.replyWanted) return null;
      const reply = encodeReply(command, status, values);
      if (reply.length <= MAX_REPLY_BYTES) return tamper(command, reply);
    } catch (err) {
      if (!(err instanceof CodecError)) throw err; // a bug of ours, not of the telegram
    }
    // What cannot be answered in a frame (or encoded at all) is an error status.
    return request.replyWanted ? encodeStatusReply(request.op, request.system ? S.UNDEFINED_ERROR : S.ILLEGAL_VALUE) : null;
  }

  function tick() {
    now += 1;
    if (!asleep && sleepTimeoutMs > 0 && (now - lastKeepAlive) / timeScale >= sleepTimeoutMs) {
      asleep = true; // powered off: no motors, no answers
      resetDevices();
    }
    // The firmware's module order each ms: Comm (one telegram), Input, LowSpeed, Output, Cmd, Ui.
    const telegram = queue.shift();
    if (telegram && !asleep) {
      const reply = execute(telegram);
      if (reply) onReply(reply);
    }
    inputs.tick();
    output.tick();
    if (twin.afterTick) twin.afterTick(output, now);
    if (vm && !asleep) {
      vm.tick();
      if (vm.ended) endProgram(vm.ended.status, vm.ended.message);
    }
  }

  // The ms from which the sleep timer has run out (the tick reaching it powers the brick off).
  function sleepsAt() {
    let at = ceil(lastKeepAlive + sleepTimeoutMs * timeScale);
    while ((at - 1 - lastKeepAlive) / timeScale >= sleepTimeoutMs) at -= 1;
    return at;
  }

  /**
   * How many coming ms would change nothing but the time: no telegram waiting, no program, the
   * inputs and outputs quiet, the twin at rest, the sleep timer not running out. A virtual clock
   * skips them (skip) instead of ticking each.
   */
  /** Brings what the twin works out lazily (its body's pose) up to date, before anyone looks. */
  function flush() {
    if (twin.flush) twin.flush();
  }

  function quietFor() {
    if (queue.length || vm) return 0;
    if (twin.afterTick && !(twin.resting && twin.resting())) return 0;
    let quiet = min(inputs.quietFor(), output.quietFor());
    if (!asleep && sleepTimeoutMs > 0) quiet = min(quiet, max(0, sleepsAt() - now - 1));
    return quiet;
  }

  return {
    /** Queues a telegram (unframed); it runs on a later tick, one per ms. */
    receive(telegram) {
      queue.push(Uint8Array.from(telegram));
    },
    tick,
    quietFor,
    /** `ms` quiet ms (quietFor) at once: the same state as ticking them. */
    skip(ms) {
      now += ms;
      inputs.skip(ms);
      output.skip(ms);
    },
    advance(ms) {
      for (let i = 0; i < ms; i++) tick();
      flush();
    },
    flush,
    execute,
    get now() { return now; },
    get name() { return name; },
    get queued() { return queue.length; },
    get asleep() { return asleep; },
    get program() { return program; },
    /** How the last program ended (null before the first ends): {fileName, status, message}. */
    get lastRun() { return lastRun; },
    sounds,
    output,
    /** Places a file in flash directly (as if uploaded), e.g. a program for STARTPROGRAM. */
    storeFile(fileName, data) {
      const open = files.openWrite(fileName, data.length);
      if (open.status !== S.SUCCESS) throw new Error(`cannot store ${fileName}: status 0x${open.status.toString(16)}`);
      files.write(open.handle, Uint8Array.from(data));
      files.close(open.handle);
    },
  };
}

/** The Bluetooth address of the `n`th brick (0, 1, …) of one emulator: each its own, as two real bricks. */
function brickAddress(n) {
  return [...DEFAULT_ADDRESS.slice(0, 5), (DEFAULT_ADDRESS[5] + n) & 0xff];
}

module.exports = { createFirmware, brickAddress };
