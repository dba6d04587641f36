'use strict';
// Protocol constants of the stock NXT firmware (1.28–1.31), as frozen enums.
// Each block names the section of /work/shared/spec/nxt-protocol.md it comes from.

/** §1.3 telegram type byte. Bit 7 set = "no reply wanted". */
const CommandType = Object.freeze({
  DIRECT: 0x00,
  SYSTEM: 0x01,
  REPLY: 0x02,
  DIRECT_NO_REPLY: 0x80,
  SYSTEM_NO_REPLY: 0x81,
});
const NO_REPLY_BIT = 0x80;

/** §2 direct-command opcodes. */
const DirectOp = Object.freeze({
  START_PROGRAM: 0x00,
  STOP_PROGRAM: 0x01,
  PLAY_SOUND_FILE: 0x02,
  PLAY_TONE: 0x03,
  SET_OUTPUT_STATE: 0x04,
  SET_INPUT_MODE: 0x05,
  GET_OUTPUT_STATE: 0x06,
  GET_INPUT_VALUES: 0x07,
  RESET_INPUT_SCALED_VALUE: 0x08,
  MESSAGE_WRITE: 0x09,
  RESET_MOTOR_POSITION: 0x0a,
  GET_BATTERY_LEVEL: 0x0b,
  STOP_SOUND_PLAYBACK: 0x0c,
  KEEP_ALIVE: 0x0d,
  LS_GET_STATUS: 0x0e,
  LS_WRITE: 0x0f,
  LS_READ: 0x10,
  GET_CURRENT_PROGRAM_NAME: 0x11,
  GET_BUTTON_STATE: 0x12, // not implemented by the stock firmware: answers 0xBE
  MESSAGE_READ: 0x13,
  DATALOG_READ: 0x19,
  DATALOG_SET_TIMES: 0x1a,
  BT_GET_CONTACT_COUNT: 0x1b,
  BT_GET_CONTACT_NAME: 0x1c,
  BT_GET_CONN_COUNT: 0x1d,
  BT_GET_CONN_NAME: 0x1e,
  SET_PROPERTY: 0x1f,
  GET_PROPERTY: 0x20,
  UPDATE_RESET_COUNT: 0x21,
});

/** §3 system-command opcodes. */
const SystemOp = Object.freeze({
  OPEN_READ: 0x80,
  OPEN_WRITE: 0x81,
  READ: 0x82,
  WRITE: 0x83,
  CLOSE: 0x84,
  DELETE: 0x85,
  FIND_FIRST: 0x86,
  FIND_NEXT: 0x87,
  GET_FIRMWARE_VERSION: 0x88,
  OPEN_WRITE_LINEAR: 0x89,
  OPEN_WRITE_DATA: 0x8b,
  OPEN_APPEND_DATA: 0x8c,
  FIND_FIRST_MODULE: 0x90,
  FIND_NEXT_MODULE: 0x91,
  CLOSE_MODULE_HANDLE: 0x92,
  IO_MAP_READ: 0x94,
  IO_MAP_WRITE: 0x95,
  BOOT: 0x97,
  SET_BRICK_NAME: 0x98,
  BT_GET_ADDRESS: 0x9a,
  GET_DEVICE_INFO: 0x9b,
  DELETE_USER_FLASH: 0xa0,
  POLL_COMMAND_LENGTH: 0xa1,
  POLL_COMMAND: 0xa2,
  BT_FACTORY_RESET: 0xa4,
});

/** §1.4 status byte of a reply: direct-command codes and system (loader) codes share one byte. */
const Status = Object.freeze({
  SUCCESS: 0x00,
  PENDING_COMMUNICATION: 0x20,
  MAILBOX_EMPTY: 0x40,
  NO_MORE_HANDLES: 0x81,
  NO_SPACE: 0x82,
  NO_MORE_FILES: 0x83,
  EOF_EXPECTED: 0x84,
  END_OF_FILE: 0x85,
  NOT_A_LINEAR_FILE: 0x86,
  FILE_NOT_FOUND: 0x87,
  HANDLE_ALREADY_CLOSED: 0x88,
  NO_LINEAR_SPACE: 0x89,
  UNDEFINED_ERROR: 0x8a,
  FILE_IS_BUSY: 0x8b,
  NO_WRITE_BUFFERS: 0x8c,
  APPEND_NOT_POSSIBLE: 0x8d,
  FILE_IS_FULL: 0x8e,
  FILE_EXISTS: 0x8f,
  MODULE_NOT_FOUND: 0x90,
  OUT_OF_BOUNDARY: 0x91,
  ILLEGAL_FILE_NAME: 0x92,
  ILLEGAL_HANDLE: 0x93,
  BT_BUSY: 0x94,
  REQUEST_FAILED: 0xbd,
  UNKNOWN_COMMAND: 0xbe,
  INSANE_PACKET: 0xbf,
  ILLEGAL_VALUE: 0xc0,
  BUS_ERROR: 0xdd,
  COMM_BUFFER_FULL: 0xde,
  COMM_CHANNEL_INVALID: 0xdf,
  COMM_CHANNEL_NOT_READY: 0xe0,
  NO_ACTIVE_PROGRAM: 0xec,
  ILLEGAL_SIZE: 0xed,
  ILLEGAL_MAILBOX: 0xee,
  INVALID_FIELD: 0xef,
  BAD_INPUT_OUTPUT: 0xf0,
  OUT_OF_MEMORY: 0xfb,
  BAD_ARGUMENTS: 0xff,
});

/** What each status means, for error messages a person reads. */
const STATUS_TEXT = Object.freeze({
  [Status.PENDING_COMMUNICATION]: 'I²C transaction still in progress',
  [Status.MAILBOX_EMPTY]: 'the mailbox is empty',
  [Status.NO_MORE_HANDLES]: 'no more file handles',
  [Status.NO_SPACE]: 'not enough flash space',
  [Status.NO_MORE_FILES]: 'too many files',
  [Status.EOF_EXPECTED]: 'wrote past the declared file size',
  [Status.END_OF_FILE]: 'end of file',
  [Status.NOT_A_LINEAR_FILE]: 'not a linear file',
  [Status.FILE_NOT_FOUND]: 'file not found (or no more matches)',
  [Status.HANDLE_ALREADY_CLOSED]: 'handle already closed',
  [Status.NO_LINEAR_SPACE]: 'no linear space',
  [Status.UNDEFINED_ERROR]: 'undefined error',
  [Status.FILE_IS_BUSY]: 'file is busy',
  [Status.NO_WRITE_BUFFERS]: 'no write buffers',
  [Status.APPEND_NOT_POSSIBLE]: 'append not possible',
  [Status.FILE_IS_FULL]: 'file is full',
  [Status.FILE_EXISTS]: 'file already exists',
  [Status.MODULE_NOT_FOUND]: 'module not found',
  [Status.OUT_OF_BOUNDARY]: 'offset or length outside the module map',
  [Status.ILLEGAL_FILE_NAME]: 'illegal file name (more than 19 characters?)',
  [Status.ILLEGAL_HANDLE]: 'illegal handle',
  [Status.BT_BUSY]: 'Bluetooth module busy',
  [Status.REQUEST_FAILED]: 'request failed',
  [Status.UNKNOWN_COMMAND]: 'unknown or unimplemented command',
  [Status.INSANE_PACKET]: 'malformed packet',
  [Status.ILLEGAL_VALUE]: 'illegal value (bad port or missing file?)',
  [Status.BUS_ERROR]: 'I²C bus error (is the sensor plugged in?)',
  [Status.COMM_BUFFER_FULL]: 'communication buffer full',
  [Status.COMM_CHANNEL_INVALID]: 'invalid communication channel',
  [Status.COMM_CHANNEL_NOT_READY]: 'I²C channel not ready (wrong sensor type or data not yet valid)',
  [Status.NO_ACTIVE_PROGRAM]: 'no program is running',
  [Status.ILLEGAL_SIZE]: 'illegal size',
  [Status.ILLEGAL_MAILBOX]: 'illegal mailbox number',
  [Status.INVALID_FIELD]: 'invalid structure field',
  [Status.BAD_INPUT_OUTPUT]: 'bad input or output port',
  [Status.OUT_OF_MEMORY]: 'out of memory',
  [Status.BAD_ARGUMENTS]: 'bad arguments',
});

/** §2.1 SETOUTPUTSTATE fields. */
const OutputPort = Object.freeze({ A: 0, B: 1, C: 2, ALL: 0xff });
const OutputMode = Object.freeze({ COAST: 0x00, MOTOR_ON: 0x01, BRAKE: 0x02, REGULATED: 0x04 });
const RegulationMode = Object.freeze({ IDLE: 0, MOTOR_SPEED: 1, MOTOR_SYNC: 2 });
const RunState = Object.freeze({ IDLE: 0x00, RAMP_UP: 0x10, RUNNING: 0x20, RAMP_DOWN: 0x40 });

/** §2.2 SETINPUTMODE sensor types and modes. */
const InputPort = Object.freeze({ S1: 0, S2: 1, S3: 2, S4: 3 });
const SensorType = Object.freeze({
  NO_SENSOR: 0x00,
  SWITCH: 0x01,
  TEMPERATURE: 0x02,
  REFLECTION: 0x03,
  ANGLE: 0x04,
  LIGHT_ACTIVE: 0x05,
  LIGHT_INACTIVE: 0x06,
  SOUND_DB: 0x07,
  SOUND_DBA: 0x08,
  CUSTOM: 0x09,
  LOWSPEED: 0x0a,
  LOWSPEED_9V: 0x0b,
  HIGHSPEED: 0x0c,
  COLOR_FULL: 0x0d,
  COLOR_RED: 0x0e,
  COLOR_GREEN: 0x0f,
  COLOR_BLUE: 0x10,
  COLOR_NONE: 0x11,
  COLOR_EXIT: 0x12,
});
const SensorMode = Object.freeze({
  RAW: 0x00,
  BOOLEAN: 0x20,
  TRANSITION_COUNT: 0x40,
  PERIOD_COUNTER: 0x60,
  PCT_FULL_SCALE: 0x80,
  CELSIUS: 0xa0,
  FAHRENHEIT: 0xc0,
  ANGLE_STEPS: 0xe0,
  SLOPE_MASK: 0x1f,
});

/** §5 colour numbers that COLORFULL reports in `scaled`. */
const ColourNumber = Object.freeze({ BLACK: 1, BLUE: 2, GREEN: 3, YELLOW: 4, RED: 5, WHITE: 6 });

/** §4 ultrasonic sensor (I²C address 0x02) registers. */
const Ultrasonic = Object.freeze({
  ADDRESS: 0x02,
  REG_VERSION: 0x00,
  REG_PRODUCT_ID: 0x08,
  REG_SENSOR_TYPE: 0x10,
  REG_FACTORY_ZERO: 0x11,
  REG_FACTORY_SCALE_FACTOR: 0x12,
  REG_FACTORY_SCALE_DIVISOR: 0x13,
  REG_UNITS: 0x14,
  REG_INTERVAL: 0x40,
  REG_COMMAND: 0x41,
  REG_MEASUREMENT_0: 0x42,
  CMD_OFF: 0x00,
  CMD_SINGLE_SHOT: 0x01,
  CMD_CONTINUOUS: 0x02,
  CMD_EVENT_CAPTURE: 0x03,
  CMD_WARM_RESET: 0x04,
  NO_ECHO: 0xff,
});

/** §3 IO map module ids. */
const ModuleId = Object.freeze({
  COMMAND: 0x00010001,
  OUTPUT: 0x00020001,
  INPUT: 0x00030001,
  BUTTON: 0x00040001,
  COMM: 0x00050001,
  IO_CTRL: 0x00060001,
  SOUND: 0x00080001,
  LOADER: 0x00090001,
  DISPLAY: 0x000a0001,
  LOW_SPEED: 0x000b0001,
  UI: 0x000c0001,
});

/** §2 SETPROPERTY/GETPROPERTY property ids (1.28+). */
const Property = Object.freeze({ BT_ON_OFF: 0, SOUND_LEVEL: 1, SLEEP_TIMEOUT: 2 });

/** §1.1–1.3, §3.1 size limits. */
const Limits = Object.freeze({
  FILE_NAME_FIELD: 20, // 19 characters + NUL
  BRICK_NAME_FIELD: 15,
  MAX_DIRECT_TELEGRAM: 64,
  BT_INBUF: 128,
  MAX_BT_MESSAGE: 60000,
  MAX_FILE_HANDLES: 16,
  MAILBOXES: 20,
  MAILBOX_DEPTH: 5,
  MAX_MESSAGE_SIZE: 59,
  LS_BUFFER: 16,
  BT_FILE_BLOCK: 118,
});

module.exports = {
  CommandType, NO_REPLY_BIT, DirectOp, SystemOp, Status, STATUS_TEXT,
  OutputPort, OutputMode, RegulationMode, RunState,
  InputPort, SensorType, SensorMode, ColourNumber, Ultrasonic, ModuleId, Property, Limits,
};
