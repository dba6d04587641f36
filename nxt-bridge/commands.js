'use strict';
// The layout of every direct (§2) and system (§3) command of the stock firmware: the fields of the
// request after `type opcode`, and of the reply after `02 opcode status`. One table serves the
// client codec and the emulator, so both sides agree byte for byte.
//
// Field kinds: u8 s8 u16 s16 u32 s32 bool (u8) | str:N (ASCIIZ, NUL-padded to N bytes) | name:N (the
// same, but a full-length name needs no NUL: the brick name) |
// bytes:N (fixed) | rest (all remaining bytes) | message (size byte incl. NUL, then text + NUL) |
// lsTx (txlen, rxlen, txdata; rxlen from the `rxLength` field) | padded:N:countField (N bytes on
// the wire, the first <countField> meaningful) | propValue (u8, or u32 for the sleep timeout) |
// uintRest (a reply's remaining bytes as one little-endian integer).
const { DirectOp: D, SystemOp: S } = require('./constants');

const OUTPUT_STATE = [
  ['port', 'u8'], ['power', 's8'], ['mode', 'u8'], ['regulationMode', 'u8'], ['turnRatio', 's8'],
  ['runState', 'u8'], ['tachoLimit', 'u32'],
];
const FILE_FOUND = [['handle', 'u8'], ['fileName', 'str:20'], ['fileSize', 'u32']];
const MODULE_FOUND = [
  ['handle', 'u8'], ['moduleName', 'str:20'], ['moduleId', 'u32'], ['moduleSize', 'u32'], ['ioMapSize', 'u16'],
];
const HANDLE = [['handle', 'u8']];
const FILE_NAME = [['fileName', 'str:20']];
const NAME_AND_SIZE = [['fileName', 'str:20'], ['fileSize', 'u32']];

/** @type {Array<{op:number, system:boolean, name:string, request:Array, reply:Array}>} */
const COMMANDS = [
  // Direct commands (§2).
  [D.START_PROGRAM, 'startProgram', FILE_NAME, []],
  [D.STOP_PROGRAM, 'stopProgram', [], []],
  [D.PLAY_SOUND_FILE, 'playSoundFile', [['loop', 'bool'], ['fileName', 'str:20']], []],
  [D.PLAY_TONE, 'playTone', [['frequencyHz', 'u16'], ['durationMs', 'u16']], []],
  [D.SET_OUTPUT_STATE, 'setOutputState', OUTPUT_STATE, []],
  [D.SET_INPUT_MODE, 'setInputMode', [['port', 'u8'], ['sensorType', 'u8'], ['sensorMode', 'u8']], []],
  [D.GET_OUTPUT_STATE, 'getOutputState', [['port', 'u8']],
    [...OUTPUT_STATE, ['tachoCount', 's32'], ['blockTachoCount', 's32'], ['rotationCount', 's32']]],
  [D.GET_INPUT_VALUES, 'getInputValues', [['port', 'u8']],
    [['port', 'u8'], ['valid', 'bool'], ['calibrated', 'bool'], ['sensorType', 'u8'], ['sensorMode', 'u8'],
      ['raw', 'u16'], ['normalized', 'u16'], ['scaled', 's16'], ['calibratedValue', 's16']]],
  [D.RESET_INPUT_SCALED_VALUE, 'resetInputScaledValue', [['port', 'u8']], []],
  [D.MESSAGE_WRITE, 'messageWrite', [['inbox', 'u8'], ['message', 'message']], []],
  [D.RESET_MOTOR_POSITION, 'resetMotorPosition', [['port', 'u8'], ['relative', 'bool']], []],
  [D.GET_BATTERY_LEVEL, 'getBatteryLevel', [], [['millivolts', 'u16']]],
  [D.STOP_SOUND_PLAYBACK, 'stopSoundPlayback', [], []],
  [D.KEEP_ALIVE, 'keepAlive', [], [['sleepTimeoutMs', 'u32']]],
  [D.LS_GET_STATUS, 'lsGetStatus', [['port', 'u8']], [['bytesReady', 'u8']]],
  [D.LS_WRITE, 'lsWrite', [['port', 'u8'], ['txData', 'lsTx']], []],
  [D.LS_READ, 'lsRead', [['port', 'u8']], [['bytesRead', 'u8'], ['data', 'padded:16:bytesRead']]],
  [D.GET_CURRENT_PROGRAM_NAME, 'getCurrentProgramName', [], FILE_NAME],
  [D.GET_BUTTON_STATE, 'getButtonState', [], []],
  [D.MESSAGE_READ, 'messageRead', [['remoteInbox', 'u8'], ['localInbox', 'u8'], ['remove', 'bool']],
    [['localInbox', 'u8'], ['size', 'u8'], ['data', 'padded:59:size']]],
  [D.DATALOG_READ, 'datalogRead', [['remove', 'bool']], [['size', 'u8'], ['data', 'padded:60:size']]],
  [D.DATALOG_SET_TIMES, 'datalogSetTimes', [['syncTime', 'u32']], []],
  [D.BT_GET_CONTACT_COUNT, 'btGetContactCount', [], [['count', 'u8']]],
  [D.BT_GET_CONTACT_NAME, 'btGetContactName', [['index', 'u8']], [['deviceType', 'u8'], ['name', 'str:17']]],
  [D.BT_GET_CONN_COUNT, 'btGetConnCount', [], [['count', 'u8']]],
  [D.BT_GET_CONN_NAME, 'btGetConnName', [['index', 'u8']], [['deviceType', 'u8'], ['name', 'str:17']]],
  [D.SET_PROPERTY, 'setProperty', [['property', 'u8'], ['value', 'propValue']], []],
  [D.GET_PROPERTY, 'getProperty', [['property', 'u8']], [['value', 'uintRest']]],
  [D.UPDATE_RESET_COUNT, 'updateResetCount', [['port', 'u8']], []],
  // System commands (§3).
  [S.OPEN_READ, 'openRead', FILE_NAME, [['handle', 'u8'], ['fileSize', 'u32']]],
  [S.OPEN_WRITE, 'openWrite', NAME_AND_SIZE, HANDLE],
  [S.READ, 'read', [['handle', 'u8'], ['count', 'u16']], [['handle', 'u8'], ['count', 'u16'], ['data', 'rest']]],
  [S.WRITE, 'write', [['handle', 'u8'], ['data', 'rest']], [['handle', 'u8'], ['count', 'u16']]],
  [S.CLOSE, 'close', HANDLE, HANDLE],
  [S.DELETE, 'delete', FILE_NAME, FILE_NAME],
  [S.FIND_FIRST, 'findFirst', [['pattern', 'str:20']], FILE_FOUND],
  [S.FIND_NEXT, 'findNext', HANDLE, FILE_FOUND],
  [S.GET_FIRMWARE_VERSION, 'getFirmwareVersion', [],
    [['protocolMinor', 'u8'], ['protocolMajor', 'u8'], ['firmwareMinor', 'u8'], ['firmwareMajor', 'u8']]],
  [S.OPEN_WRITE_LINEAR, 'openWriteLinear', NAME_AND_SIZE, HANDLE],
  [S.OPEN_WRITE_DATA, 'openWriteData', NAME_AND_SIZE, HANDLE],
  [S.OPEN_APPEND_DATA, 'openAppendData', FILE_NAME, [['handle', 'u8'], ['available', 'u32']]],
  [S.FIND_FIRST_MODULE, 'findFirstModule', [['pattern', 'str:20']], MODULE_FOUND],
  [S.FIND_NEXT_MODULE, 'findNextModule', HANDLE, MODULE_FOUND],
  [S.CLOSE_MODULE_HANDLE, 'closeModuleHandle', HANDLE, HANDLE],
  [S.IO_MAP_READ, 'ioMapRead', [['moduleId', 'u32'], ['offset', 'u16'], ['count', 'u16']],
    [['moduleId', 'u32'], ['count', 'u16'], ['data', 'rest']]],
  [S.IO_MAP_WRITE, 'ioMapWrite', [['moduleId', 'u32'], ['offset', 'u16'], ['count', 'u16'], ['data', 'rest']],
    [['moduleId', 'u32'], ['count', 'u16']]],
  [S.BOOT, 'boot', [['command', 'str:19']], [['answer', 'str:4']]],
  [S.SET_BRICK_NAME, 'setBrickName', [['name', 'name:15']], []],
  [S.BT_GET_ADDRESS, 'btGetAddress', [], [['address', 'bytes:7']]],
  [S.GET_DEVICE_INFO, 'getDeviceInfo', [],
    [['name', 'name:15'], ['address', 'bytes:7'], ['linkQuality', 'bytes:4'], ['freeFlash', 'u32']]],
  [S.DELETE_USER_FLASH, 'deleteUserFlash', [], []],
  [S.POLL_COMMAND_LENGTH, 'pollCommandLength', [['buffer', 'u8']], [['buffer', 'u8'], ['length', 'u8']]],
  [S.POLL_COMMAND, 'pollCommand', [['buffer', 'u8'], ['count', 'u8']],
    [['buffer', 'u8'], ['count', 'u8'], ['data', 'rest']]],
  [S.BT_FACTORY_RESET, 'btFactoryReset', [], []],
].map(([op, name, request, reply]) => Object.freeze({ op, name, system: op >= 0x80, request, reply }));

const BY_NAME = new Map(COMMANDS.map((c) => [c.name, c]));
const BY_KEY = new Map(COMMANDS.map((c) => [commandKey(c.system, c.op), c]));

function commandKey(system, op) {
  return (system ? 0x100 : 0) | op;
}

/** The command description for a name such as 'getOutputState', or undefined. */
function commandByName(name) {
  return BY_NAME.get(name);
}

/** The command description for an opcode of a direct (system=false) or system command. */
function commandByOpcode(system, op) {
  return BY_KEY.get(commandKey(system, op));
}

module.exports = { COMMANDS, commandByName, commandByOpcode };
