'use strict';
// Runs a compiled program one action at a time. `next()` executes instructions until the
// program performs an action and returns it; sensing (the synchronous `sense` callback) costs
// no step. The loop allocates nothing: actions with a fixed argument are prebuilt, the others
// reuse one object per instruction (read it before calling next() again).
//
// Speed: the switch uses literal opcode numbers (listed in opcodes.js; a test keeps the two in
// step) so V8 compiles it to a jump table; the registers (program counter, action count, frame pointers) live in locals.
const { errorAt } = require('./errors');
const { said, sayPhrase } = require('./error-words');
const { NETLOGO_NUMBERS, colourNameOfNumber } = require('./colours');
const { OP } = require('./opcodes');

const MAX_CALL_DEPTH = 64;
// A procedure-call tree can do a great deal of work without an action (recursion two ways,
// 60 deep); after this many calls within one step the machine yields an `idle` step instead.
const MAX_CALLS_PER_STEP = 1000;

const NO_FLOATS = new Float64Array(0);
const NO_CALLS = new Int32Array(0);

function floats(length) {
  return length > 0 ? new Float64Array(length) : NO_FLOATS;
}

function colourValue(reported) {
  if (typeof reported === 'number') return reported;
  const n = NETLOGO_NUMBERS[reported];
  return n === undefined ? NaN : n;
}

// The opcodes whose first operand names a reporter (SENSE_JUMP_FALSE .. SENSE_COLOUR).
const FIRST_SENSE_OP = OP.SENSE_JUMP_FALSE;
const LAST_SENSE_OP = OP.SENSE_COLOUR;

/** Each reporter the program reads, by its name's index in compiled.strings (other slots unused). */
function readersOf({ code, strings }, readerOf) {
  const readers = new Array(strings.length).fill(null);
  for (let i = 0; i < code.length; i += 4) {
    const op = code[i];
    if (op >= FIRST_SENSE_OP && op <= LAST_SENSE_OP && readers[code[i + 1]] === null) readers[code[i + 1]] = readerOf(strings[code[i + 1]]);
  }
  return readers;
}

/**
 * @param compiled result of compile()
 * @param {{sense:(name:string, arg?:string)=>any, reporterOf?:(name:string)=>(function(any=): any)|undefined, random?:()=>number}} io
 *   sense('colour-ahead?', colourName) gets a canonical colour name; sense('colour') answers
 *   with a colour name; other reporters answer booleans or numbers. random() in [0, 1).
 *   reporterOf(name), if given, may answer a function that senses that reporter as
 *   sense(name, arg) would (arg: colour-ahead?'s colour): it is asked once per reporter the
 *   program reads, when the machine is made, and the machine then calls it directly (no
 *   lookup by name per sensing).
 */
function createMachine(compiled, { sense, reporterOf, random } = {}) {
  if (typeof sense !== 'function') throw new TypeError('createMachine: sense(name, arg) must be a function');
  const rng = random || (() => { throw errorAt(compiled.program, "this program uses 'random' but the machine was given no random()", { source: compiled.source }); });
  const { code, numbers, strings, actions, idles, procedures, nodes } = compiled;
  const dynamic = compiled.dynamicActions.map((a) => ({ name: a.name, word: a.word, arg: 0, node: a.node }));
  const budgetIdle = idles[0]; // the whole program's idle
  // The evolver makes a machine per episode, most for programs without variables or procedures:
  // those share one empty array instead of allocating (nothing ever reads or writes it).
  const mem = floats(compiled.globalSlots + MAX_CALL_DEPTH * compiled.frameSlots);
  const marks = floats(compiled.globalMarks + MAX_CALL_DEPTH * compiled.frameMarks);
  const stack = floats(compiled.stackSize);
  const calls = procedures.length > 0 ? new Int32Array(MAX_CALL_DEPTH * 3) : NO_CALLS; // return pc, frame base, mark base
  const readers = readersOf(compiled, (name) => (reporterOf && reporterOf(name)) || ((arg) => sense(name, arg)));

  let savedPc = 0;
  let count = 0; // actions (idle included) performed so far
  let fp = 0; // frame base in mem (meaningful inside a procedure)
  let mfp = 0; // frame base in marks
  let memTop = compiled.globalSlots;
  let markTop = compiled.globalMarks;
  let csp = 0;

  function reset() {
    savedPc = 0;
    count = 0;
    fp = 0;
    mfp = 0;
    memTop = compiled.globalSlots;
    markTop = compiled.globalMarks;
    csp = 0;
    mem.fill(0);
    marks.fill(0);
  }

  function tooDeep(proc, nodeIndex) {
    const phrase = said('callTooDeep', { name: proc.name, max: MAX_CALL_DEPTH });
    return errorAt(nodes[nodeIndex], sayPhrase(phrase), { source: compiled.source, said: phrase });
  }

  // The registers live in locals while next() runs and are parked here when it returns.
  function park(pc, n, frame, markFrame, top, markTopNow, callTop) {
    savedPc = pc;
    count = n;
    fp = frame;
    mfp = markFrame;
    memTop = top;
    markTop = markTopNow;
    csp = callTop;
  }

  function next() {
    let pc = savedPc;
    const n = count;
    let frame = fp;
    let markFrame = mfp;
    let top = memTop;
    let markTopNow = markTop;
    let callTop = csp;
    let sp = 0;
    let callsLeft = MAX_CALLS_PER_STEP;
    for (;;) {
      const i = pc << 2;
      switch (code[i]) {
        case 0: // ACT
          park(pc + 1, n + 1, frame, markFrame, top, markTopNow, callTop);
          return actions[code[i + 1]];
        case 1: { // ACT_ARG
          const action = dynamic[code[i + 1]];
          action.arg = stack[--sp];
          park(pc + 1, n + 1, frame, markFrame, top, markTopNow, callTop);
          return action;
        }
        case 2: { // IDLE_IF_NONE
          const a = code[i + 1];
          pc = code[i + 2];
          if (marks[a >= 0 ? a : markFrame - 1 - a] === n) {
            park(pc, n + 1, frame, markFrame, top, markTopNow, callTop);
            return idles[code[i + 3]];
          }
          break;
        }
        case 3: { // MARK
          const a = code[i + 1];
          marks[a >= 0 ? a : markFrame - 1 - a] = n;
          pc++;
          break;
        }
        case 4: // JUMP
          pc = code[i + 1];
          break;
        case 5: // JUMP_FALSE
          pc = stack[--sp] ? pc + 1 : code[i + 1];
          break;
        case 6: // JUMP_FALSE_KEEP
          if (stack[sp - 1]) {
            sp--;
            pc++;
          } else {
            pc = code[i + 1];
          }
          break;
        case 7: // JUMP_TRUE_KEEP
          if (stack[sp - 1]) {
            pc = code[i + 1];
          } else {
            sp--;
            pc++;
          }
          break;
        case 8: // SENSE_JUMP_FALSE
          pc = readers[code[i + 1]]() ? pc + 1 : code[i + 2];
          break;
        case 9: // SENSE_ARG_JUMP_FALSE
          pc = readers[code[i + 1]](strings[code[i + 2]]) ? pc + 1 : code[i + 3];
          break;
        case 10: // SENSE
          stack[sp++] = +readers[code[i + 1]]();
          pc++;
          break;
        case 11: // SENSE_ARG
          stack[sp++] = +readers[code[i + 1]](strings[code[i + 2]]);
          pc++;
          break;
        case 12: { // SENSE_COLOUR_ARG
          const n = stack[sp - 1];
          stack[sp - 1] = +readers[code[i + 1]](Number.isFinite(n) ? colourNameOfNumber(n) : null);
          pc++;
          break;
        }
        case 13: // SENSE_COLOUR
          stack[sp++] = colourValue(readers[code[i + 1]]());
          pc++;
          break;
        case 14: // PUSH
          stack[sp++] = numbers[code[i + 1]];
          pc++;
          break;
        case 15: { // LOAD
          const a = code[i + 1];
          stack[sp++] = mem[a >= 0 ? a : frame - 1 - a];
          pc++;
          break;
        }
        case 16: { // STORE
          const a = code[i + 1];
          mem[a >= 0 ? a : frame - 1 - a] = stack[--sp];
          pc++;
          break;
        }
        case 17: sp--; stack[sp - 1] += stack[sp]; pc++; break; // ADD
        case 18: sp--; stack[sp - 1] -= stack[sp]; pc++; break; // SUB
        case 19: sp--; stack[sp - 1] *= stack[sp]; pc++; break; // MUL
        case 20: { // DIV: division by zero gives 0 rather than stopping the robot
          sp--;
          const d = stack[sp];
          stack[sp - 1] = d === 0 ? 0 : stack[sp - 1] / d;
          pc++;
          break;
        }
        case 21: sp--; stack[sp - 1] = stack[sp - 1] < stack[sp] ? 1 : 0; pc++; break; // LT
        case 22: sp--; stack[sp - 1] = stack[sp - 1] > stack[sp] ? 1 : 0; pc++; break; // GT
        case 23: sp--; stack[sp - 1] = stack[sp - 1] === stack[sp] ? 1 : 0; pc++; break; // EQ
        case 24: sp--; stack[sp - 1] = stack[sp - 1] <= stack[sp] ? 1 : 0; pc++; break; // LE
        case 25: sp--; stack[sp - 1] = stack[sp - 1] >= stack[sp] ? 1 : 0; pc++; break; // GE
        case 26: sp--; stack[sp - 1] = stack[sp - 1] !== stack[sp] ? 1 : 0; pc++; break; // NE
        case 27: stack[sp - 1] = stack[sp - 1] ? 0 : 1; pc++; break; // NOT
        case 28: stack[sp - 1] = stack[sp - 1] ? 1 : 0; pc++; break; // TRUTH
        case 29: { // RANDOM
          const n = Math.floor(stack[sp - 1]);
          stack[sp - 1] = n > 0 ? Math.floor(rng() * n) : 0;
          pc++;
          break;
        }
        case 30: { // REPEAT_INIT
          const a = code[i + 1];
          const n = Math.floor(stack[--sp]);
          mem[a >= 0 ? a : frame - 1 - a] = n > 0 ? n : 0;
          pc++;
          break;
        }
        case 31: { // REPEAT_NEXT
          const a = code[i + 1];
          const at = a >= 0 ? a : frame - 1 - a;
          if (mem[at] > 0) {
            mem[at]--;
            pc++;
          } else {
            pc = code[i + 2];
          }
          break;
        }
        case 32: { // CALL
          const proc = procedures[code[i + 1]];
          if (callTop >= calls.length) throw tooDeep(proc, code[i + 2]);
          sp -= proc.params;
          calls[callTop++] = pc + 1;
          calls[callTop++] = frame;
          calls[callTop++] = markFrame;
          frame = top;
          markFrame = markTopNow;
          top += proc.frameSlots;
          markTopNow += proc.frameMarks;
          for (let k = 0; k < proc.params; k++) mem[frame + k] = stack[sp + k];
          for (let k = frame + proc.params; k < top; k++) mem[k] = 0; // fresh repeat counters keep stateKey() exact
          pc = proc.entry;
          if (--callsLeft < 0) {
            // Resume at the procedure's first instruction, its frame in place.
            park(pc, n + 1, frame, markFrame, top, markTopNow, callTop);
            return budgetIdle;
          }
          break;
        }
        case 33: // RET
          top = frame;
          markTopNow = markFrame;
          markFrame = calls[--callTop];
          frame = calls[--callTop];
          pc = calls[--callTop];
          break;
        default:
          throw new Error(`machine: bad opcode ${code[i]} at ${pc}`);
      }
    }
  }

  function stateKey() {
    if (!compiled.hasState) return savedPc;
    let key = String(savedPc);
    for (let k = 0; k < memTop; k++) key += ',' + mem[k];
    for (let k = 0; k < csp; k += 3) key += '/' + calls[k];
    return key;
  }

  // Global variables by name, for the app's monitors (values as the machine holds them).
  function variables() {
    const values = {};
    for (const [name, slot] of Object.entries(compiled.globals)) values[name] = mem[slot];
    return values;
  }

  return { next, stateKey, reset, variables };
}

module.exports = { createMachine, MAX_CALL_DEPTH, MAX_CALLS_PER_STEP };
