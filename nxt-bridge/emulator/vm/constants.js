'use strict';
// The numbers of the NXT virtual machine as the stock firmware 1.29 defines them (c_cmd.h,
// c_cmd_bytecodes.h, c_cmd.iom): type codes, opcodes, comparison codes, VM statuses, syscall ids
// and the IO-map field ids of OP_SETIN/GETIN/SETOUT/GETOUT.

const Type = Object.freeze({
  VOID: 0, UBYTE: 1, SBYTE: 2, UWORD: 3, SWORD: 4, ULONG: 5, SLONG: 6, ARRAY: 7, CLUSTER: 8, MUTEX: 9, FLOAT: 10,
});
const LAST_INT_SCALAR = Type.SLONG;
/** Bytes of each type in the dataspace (an array's slot holds its 16-bit dope-vector index). */
const TYPE_SIZE = [0, 1, 1, 2, 2, 4, 4, 2, 0, 4, 4];

const Op = Object.freeze({
  ADD: 0x00, SUB: 0x01, NEG: 0x02, MUL: 0x03, DIV: 0x04, MOD: 0x05, AND: 0x06, OR: 0x07, XOR: 0x08, NOT: 0x09,
  CMNT: 0x0a, LSL: 0x0b, LSR: 0x0c, ASL: 0x0d, ASR: 0x0e, ROTL: 0x0f, ROTR: 0x10,
  CMP: 0x11, TST: 0x12, CMPSET: 0x13, TSTSET: 0x14,
  INDEX: 0x15, REPLACE: 0x16, ARRSIZE: 0x17, ARRBUILD: 0x18, ARRSUBSET: 0x19, ARRINIT: 0x1a,
  MOV: 0x1b, SET: 0x1c, FLATTEN: 0x1d, UNFLATTEN: 0x1e, NUMTOSTRING: 0x1f, STRINGTONUM: 0x20, STRCAT: 0x21,
  STRSUBSET: 0x22, STRTOBYTEARR: 0x23, BYTEARRTOSTR: 0x24,
  JMP: 0x25, BRCMP: 0x26, BRTST: 0x27, SYSCALL: 0x28, STOP: 0x29, FINCLUMP: 0x2a, FINCLUMPIMMED: 0x2b,
  ACQUIRE: 0x2c, RELEASE: 0x2d, SUBCALL: 0x2e, SUBRET: 0x2f,
  SETIN: 0x30, SETOUT: 0x31, GETIN: 0x32, GETOUT: 0x33, WAIT: 0x34, GETTICK: 0x35, SQRT: 0x36, ABS: 0x37,
});
const OP_NAMES = Object.fromEntries(Object.entries(Op).map(([name, code]) => [code, `OP_${name}`]));
/** The short (one- or two-word) encodings: bits 8–10 of an instruction word with bit 11 set. */
const SHORT_OPS = [Op.MOV, Op.ACQUIRE, Op.RELEASE, Op.SUBCALL];
const VAR_INSTR_SIZE = 0xe; // the size is in the second word (ARRBUILD, STRCAT, SETOUT)

const Compare = Object.freeze({ LT: 0, GT: 1, LTEQ: 2, GTEQ: 3, EQ: 4, NEQ: 5 });

// Interpreter statuses (c_cmd.iom): positive ones steer the scheduler, negative ones end the program.
const Status = Object.freeze({
  NO_ERR: 0, CLUMP_DONE: 1, CLUMP_SUSPEND: 2, BREAKOUT_REQ: 3, STOP_REQ: 4, ROTATE_QUEUE: 5, TIMES_UP: 6,
  STAT_COMM_PENDING: 32,
  ERR_ARG: -1, ERR_INSTR: -2, ERR_FILE: -3, ERR_VER: -4, ERR_MEM: -5, ERR_BAD_PTR: -6,
  ERR_INVALID_PORT: -16, ERR_INVALID_SIZE: -19,
  ERR_COMM_CHAN_NOT_READY: -32, ERR_COMM_CHAN_INVALID: -33, ERR_COMM_BUS_ERR: -35,
});

const NOT_A_DS_ID = 0xffff;
const NOT_A_CLUMP = 0xff;

const Syscall = Object.freeze({
  FILE_OPEN_READ: 0, FILE_OPEN_WRITE: 1, FILE_OPEN_APPEND: 2, FILE_READ: 3, FILE_WRITE: 4, FILE_CLOSE: 5,
  FILE_RESOLVE_HANDLE: 6, FILE_RENAME: 7, FILE_DELETE: 8, SOUND_PLAY_FILE: 9, SOUND_PLAY_TONE: 10,
  SOUND_GET_STATE: 11, SOUND_SET_STATE: 12, DRAW_TEXT: 13, DRAW_POINT: 14, DRAW_LINE: 15, DRAW_CIRCLE: 16,
  DRAW_RECT: 17, DRAW_PICTURE: 18, SET_SCREEN_MODE: 19, READ_BUTTON: 20, COMM_LS_WRITE: 21, COMM_LS_READ: 22,
  COMM_LS_CHECK_STATUS: 23, RANDOM_NUMBER: 24, GET_START_TICK: 25, MESSAGE_WRITE: 26, MESSAGE_READ: 27,
  COMM_BT_CHECK_STATUS: 28, COMM_BT_WRITE: 29, COMM_BT_READ: 30, KEEP_ALIVE: 31, IOMAP_READ: 32, IOMAP_WRITE: 33,
  COLOR_SENSOR_READ: 34, COMM_BT_ON_OFF: 35, COMM_BT_CONNECTION: 36, COMM_HS_WRITE: 37, COMM_HS_READ: 38,
  COMM_HS_CHECK_STATUS: 39, READ_SEM_DATA: 40, WRITE_SEM_DATA: 41, COMPUTE_CALIB_VALUE: 42,
  UPDATE_CALIB_CACHE_INFO: 43, DATALOG_WRITE: 44, DATALOG_GET_TIMES: 45, SET_SLEEP_TIMEOUT: 46, LIST_FILES: 47,
});
const SYSCALL_NAMES = Object.fromEntries(Object.entries(Syscall).map(([name, id]) => [id, name]));

// IO-map fields addressed by OP_SETIN/GETIN (6 per input port) and SETOUT/GETOUT (15 per output port).
const InField = Object.freeze({ TYPE: 0, MODE: 1, ADRAW: 2, NORMRAW: 3, SCALED_VAL: 4, INVALID_DATA: 5 });
const IN_FIELDS_PER_PORT = 6;
const OutField = Object.freeze({
  FLAGS: 0, MODE: 1, SPEED: 2, ACTUAL_SPEED: 3, TACH_COUNT: 4, TACH_LIMIT: 5, RUN_STATE: 6, TURN_RATIO: 7,
  REG_MODE: 8, OVERLOAD: 9, REG_P_VAL: 10, REG_I_VAL: 11, REG_D_VAL: 12, BLOCK_TACH_COUNT: 13, ROTATION_COUNT: 14,
});
const OUT_FIELDS_PER_PORT = 15;
const OUT_FIELD_TYPES = [
  Type.UBYTE, Type.UBYTE, Type.SBYTE, Type.SBYTE, Type.SLONG, Type.ULONG, Type.UBYTE, Type.SBYTE,
  Type.UBYTE, Type.UBYTE, Type.UBYTE, Type.UBYTE, Type.UBYTE, Type.SLONG, Type.SLONG,
];
const IN_FIELD_TYPES = [Type.UBYTE, Type.UBYTE, Type.UWORD, Type.UWORD, Type.SWORD, Type.UBYTE];
// The Output module's UpdateFlags bits (c_output.iom).
const UpdateFlag = Object.freeze({
  MODE: 0x01, SPEED: 0x02, TACHO_LIMIT: 0x04, RESET_COUNT: 0x08, PID_VALUES: 0x10,
  RESET_BLOCK_COUNT: 0x20, RESET_ROTATION_COUNT: 0x40,
});

module.exports = {
  Type, LAST_INT_SCALAR, TYPE_SIZE, Op, OP_NAMES, SHORT_OPS, VAR_INSTR_SIZE, Compare, Status, NOT_A_DS_ID, NOT_A_CLUMP,
  Syscall, SYSCALL_NAMES, InField, IN_FIELDS_PER_PORT, OutField, OUT_FIELDS_PER_PORT, OUT_FIELD_TYPES, IN_FIELD_TYPES,
  UpdateFlag,
};
