'use strict';
// Program AST → flat instruction list with jumps (see opcodes.js). The AST may come from the
// parser or from blocks, so the compiler also checks it and reports bad nodes as LangErrors.
const { OP } = require('./opcodes');
const { errorAt, sourceOf } = require('./errors');
const { primitive, wordIndex, IDLE_WORD } = require('./primitives');
const { NETLOGO_NUMBERS, colourNameOfNumber } = require('./colours');

const BINARY_OPCODES = {
  '+': OP.ADD, '-': OP.SUB, '*': OP.MUL, '/': OP.DIV,
  '<': OP.LT, '>': OP.GT, '=': OP.EQ, '<=': OP.LE, '>=': OP.GE, '!=': OP.NE,
};
const COLOUR_REPORTER = 'colour';

// The instructions being written, shared by every compile (each runs to its end synchronously)
// and grown when a program needs more; the compiled program gets an exact copy.
let scratchCode = new Int32Array(4096);

class Compiler {
  constructor(program) {
    this.program = program;
    this.code = scratchCode;
    this.codeLength = 0;
    this.numbers = [];
    this.strings = [];
    // value → index in numbers / strings: a lookup per constant, not a scan (100,000 `set` lines).
    this.interned = new Map([[this.numbers, new Map()], [this.strings, new Map()]]);
    this.nodes = [];
    this.actions = []; // frozen {name, arg, node} for actions with a fixed argument
    this.dynamicActions = []; // {name, node}: the machine owns one mutable copy of each
    this.idles = [];
    this.globals = new Map(); // variable name → global slot
    this.globalSlots = 0; // variables and top-level repeat counters
    this.globalMarks = 0;
    this.scope = null; // the procedure being compiled: {params, slots, marks}
    this.depth = 0;
    this.maxDepth = 0;
    this.usesRandom = false;
    this.hasCalls = false;
    this.procedures = new Map();
  }

  // ---- emitting ----

  emit(op, a = 0, b = 0, c = 0) {
    let at = this.codeLength;
    if (at + 4 > this.code.length) {
      const bigger = new Int32Array(this.code.length * 2);
      bigger.set(this.code);
      this.code = bigger;
      scratchCode = bigger;
    }
    this.code[at++] = op;
    this.code[at++] = a;
    this.code[at++] = b;
    this.code[at++] = c;
    this.codeLength = at;
    return at / 4 - 1;
  }

  here() { return this.codeLength / 4; }
  patch(instruction, field, value) { this.code[instruction * 4 + field] = value; }
  grow(n) { this.depth += n; this.maxDepth = Math.max(this.maxDepth, this.depth); }

  intern(list, value) {
    const index = this.interned.get(list);
    let i = index.get(value);
    if (i === undefined) {
      i = list.push(value) - 1;
      index.set(value, i);
    }
    return i;
  }

  number(value) { return this.intern(this.numbers, value); }
  string(value) { return this.intern(this.strings, value); }
  node(node) { return this.nodes.push(node) - 1; }

  idle(node) {
    return this.idles.push(Object.freeze({ name: 'idle', word: IDLE_WORD, arg: undefined, node })) - 1;
  }

  // ---- storage ----

  variable(name) {
    const param = this.scope ? this.scope.paramSlots.get(name) : undefined;
    if (param !== undefined) return -1 - param;
    if (!this.globals.has(name)) this.globals.set(name, this.globalSlots++);
    return this.globals.get(name);
  }

  counter() {
    return this.scope ? -1 - this.scope.slots++ : this.globalSlots++;
  }

  mark() {
    return this.scope ? -1 - this.scope.marks++ : this.globalMarks++;
  }

  // ---- program ----

  compileProgram() {
    const program = this.program;
    if (!program || program.type !== 'Program' || !Array.isArray(program.body) || !Array.isArray(program.procedures)) {
      throw errorAt(program, "expected a Program node {type: 'Program', body: [], procedures: []}");
    }
    program.procedures.forEach((proc, index) => this.declare(proc, index));
    const passMark = this.mark();
    const passIdle = this.idle(program); // index 0: the machine also uses it for its call budget
    this.emit(OP.MARK, passMark);
    this.statements(program.body);
    this.emit(OP.IDLE_IF_NONE, passMark, 0, passIdle);
    const procedures = program.procedures.map((proc) => this.compileProcedure(proc));
    return this.result(procedures);
  }

  declare(proc, index) {
    if (!proc || proc.type !== 'Procedure' || typeof proc.name !== 'string' || !Array.isArray(proc.params) || !Array.isArray(proc.body)) {
      throw errorAt(proc, "expected a Procedure node {type: 'Procedure', name, params: [], body: []}");
    }
    if (this.procedures.has(proc.name)) throw errorAt(proc, `procedure '${proc.name}' is defined twice`);
    this.procedures.set(proc.name, { index, params: proc.params });
  }

  compileProcedure(proc) {
    this.scope = { params: proc.params, paramSlots: new Map(proc.params.map((p, i) => [p, i])), slots: proc.params.length, marks: 0 };
    const entry = this.here();
    this.statements(proc.body);
    this.emit(OP.RET);
    const compiled = { name: proc.name, entry, params: proc.params.length, frameSlots: this.scope.slots, frameMarks: this.scope.marks };
    this.scope = null;
    return compiled;
  }

  // The compiled program is shared by every machine made from it and never changed after this;
  // only the action objects handed to robots are frozen (freezing everything costs more than
  // compiling a short evolved program).
  result(procedures) {
    let frameSlots = 0;
    let frameMarks = 0;
    for (const p of procedures) {
      frameSlots = Math.max(frameSlots, p.frameSlots);
      frameMarks = Math.max(frameMarks, p.frameMarks);
    }
    return {
      program: this.program,
      source: sourceOf(this.program),
      code: this.code.slice(0, this.codeLength),
      numbers: new Float64Array(this.numbers),
      strings: this.strings,
      nodes: this.nodes,
      actions: this.actions,
      dynamicActions: this.dynamicActions,
      idles: this.idles,
      procedures,
      globals: Object.fromEntries(this.globals), // variable name → global slot
      globalSlots: this.globalSlots,
      globalMarks: this.globalMarks,
      frameSlots,
      frameMarks,
      stackSize: Math.max(1, this.maxDepth),
      // stateKey() is the bare program counter unless variables, counters or calls exist.
      hasState: this.globalSlots > 0 || this.hasCalls,
      usesRandom: this.usesRandom,
    };
  }

  // ---- statements ----

  statements(list) {
    if (!Array.isArray(list)) throw errorAt(null, 'expected a list of statements');
    for (const stmt of list) this.statement(stmt);
  }

  statement(stmt) {
    switch (stmt && stmt.type) {
      case 'Action': return this.action(stmt);
      case 'If': {
        const skip = this.condition(stmt.cond);
        this.statements(stmt.then);
        return this.patchJump(skip, this.here());
      }
      case 'IfElse': {
        const toElse = this.condition(stmt.cond);
        this.statements(stmt.then);
        const toEnd = this.emit(OP.JUMP);
        this.patchJump(toElse, this.here());
        this.statements(stmt.else);
        return this.patch(toEnd, 1, this.here());
      }
      case 'Repeat': return this.repeat(stmt);
      case 'Forever': return this.loop(stmt, this.here(), null);
      case 'While': {
        const top = this.here();
        return this.loop(stmt, top, this.condition(stmt.cond));
      }
      case 'Call': return this.call(stmt);
      case 'Set': {
        if (typeof stmt.name !== 'string' || !stmt.name) throw errorAt(stmt, 'set needs a variable name');
        this.expression(stmt.value);
        this.emit(OP.STORE, this.variable(stmt.name));
        return this.grow(-1);
      }
      default: throw errorAt(stmt, `unknown statement type '${stmt && stmt.type}'`);
    }
  }

  action(stmt) {
    const entry = primitive(stmt.name);
    if (!entry || !entry.action || entry.name !== stmt.name) throw errorAt(stmt, `unknown action '${stmt.name}'`);
    if (stmt.arg && !entry.arg) throw errorAt(stmt, `'${stmt.name}' takes no argument`);
    if (!stmt.arg && entry.arg && !entry.arg.optional) throw errorAt(stmt, `'${stmt.name}' needs an argument (${entry.arg.kind})`);
    if (!stmt.arg || stmt.arg.type === 'Number') {
      const arg = stmt.arg ? stmt.arg.value : undefined;
      const index = this.actions.push(Object.freeze({ name: stmt.name, word: wordIndex(stmt.name), arg, node: stmt })) - 1;
      return this.emit(OP.ACT, index);
    }
    this.expression(stmt.arg);
    this.grow(-1);
    return this.emit(OP.ACT_ARG, this.dynamicActions.push({ name: stmt.name, word: wordIndex(stmt.name), node: stmt }) - 1);
  }

  repeat(stmt) {
    this.expression(stmt.count);
    this.grow(-1);
    const counter = this.counter();
    this.emit(OP.REPEAT_INIT, counter);
    const top = this.emit(OP.REPEAT_NEXT, counter);
    this.loop(stmt, top, top);
  }

  // Loop body between `top` and the back edge; `exitJump` (if any) is patched to jump past it.
  // An iteration that performed no action costs a step (`idle`), so no loop spins for free.
  loop(stmt, top, exitJump) {
    const mark = this.mark();
    this.emit(OP.MARK, mark);
    this.statements(stmt.body);
    this.emit(OP.IDLE_IF_NONE, mark, top, this.idle(stmt));
    if (exitJump !== null) this.patchJump(exitJump, this.here());
  }

  patchJump(instruction, target) {
    const op = this.code[instruction * 4];
    const field = op === OP.SENSE_JUMP_FALSE || op === OP.REPEAT_NEXT ? 2 : op === OP.SENSE_ARG_JUMP_FALSE ? 3 : 1;
    this.patch(instruction, field, target);
  }

  call(stmt) {
    const proc = this.procedures.get(stmt.name);
    if (!proc) throw errorAt(stmt, `unknown procedure '${stmt.name}'`);
    const args = stmt.args || [];
    if (args.length !== proc.params.length) {
      throw errorAt(stmt, `procedure '${stmt.name}' takes ${proc.params.length} input(s) but got ${args.length}`);
    }
    for (const arg of args) this.expression(arg);
    this.grow(-args.length);
    this.hasCalls = true;
    return this.emit(OP.CALL, proc.index, this.node(stmt));
  }

  // ---- conditions and expressions ----

  // Emits a test that jumps when `cond` is false; returns the jump to patch.
  condition(cond) {
    const sensor = cond && cond.type === 'Sensor' ? this.checkSensor(cond) : null;
    if (sensor && !sensor.arg && cond.name !== COLOUR_REPORTER) {
      return this.emit(OP.SENSE_JUMP_FALSE, this.string(cond.name));
    }
    const constant = sensor && cond.arg && this.constantColour(cond);
    if (constant) return this.emit(OP.SENSE_ARG_JUMP_FALSE, this.string(cond.name), this.string(constant));
    this.expression(cond);
    this.grow(-1);
    return this.emit(OP.JUMP_FALSE);
  }

  checkSensor(node) {
    const entry = primitive(node.name);
    if (!entry || entry.action || entry.name !== node.name) throw errorAt(node, `unknown sensor '${node.name}'`);
    if (entry.arg && !node.arg) throw errorAt(node, `'${node.name}' needs a colour`);
    if (!entry.arg && node.arg) throw errorAt(node, `'${node.name}' takes no argument`);
    return entry;
  }

  // The colour name of a colour-ahead? argument known at compile time, or null.
  constantColour(node) {
    if (node.arg.type === 'Colour') return this.colourName(node.arg);
    if (node.arg.type === 'Number') return colourNameOfNumber(node.arg.value);
    return null;
  }

  colourName(node) {
    if (!Object.prototype.hasOwnProperty.call(NETLOGO_NUMBERS, node.name)) throw errorAt(node, `unknown colour '${node.name}'`);
    return node.name;
  }

  expression(expr) {
    switch (expr && expr.type) {
      case 'Number':
        if (typeof expr.value !== 'number' || !Number.isFinite(expr.value)) throw errorAt(expr, 'a Number node needs a finite value');
        this.emit(OP.PUSH, this.number(expr.value));
        return this.grow(1);
      case 'Bool':
        this.emit(OP.PUSH, this.number(expr.value ? 1 : 0));
        return this.grow(1);
      case 'Colour':
        this.emit(OP.PUSH, this.number(NETLOGO_NUMBERS[this.colourName(expr)]));
        return this.grow(1);
      case 'Var':
        this.emit(OP.LOAD, this.variable(expr.name));
        return this.grow(1);
      case 'Sensor': return this.sensor(expr);
      case 'Random':
        this.expression(expr.max);
        this.usesRandom = true;
        return this.emit(OP.RANDOM);
      case 'Not':
        this.expression(expr.arg);
        return this.emit(OP.NOT);
      case 'Binary': return this.binary(expr);
      default: throw errorAt(expr, `unknown expression type '${expr && expr.type}'`);
    }
  }

  sensor(expr) {
    this.checkSensor(expr);
    if (expr.name === COLOUR_REPORTER) {
      this.emit(OP.SENSE_COLOUR, this.string(expr.name));
    } else if (!expr.arg) {
      this.emit(OP.SENSE, this.string(expr.name));
    } else if (this.constantColour(expr)) {
      this.emit(OP.SENSE_ARG, this.string(expr.name), this.string(this.constantColour(expr)));
    } else {
      this.expression(expr.arg);
      this.grow(-1);
      this.emit(OP.SENSE_COLOUR_ARG, this.string(expr.name));
    }
    this.grow(1);
  }

  binary(expr) {
    if (expr.op === 'and' || expr.op === 'or') {
      this.expression(expr.left);
      const shortCut = this.emit(expr.op === 'and' ? OP.JUMP_FALSE_KEEP : OP.JUMP_TRUE_KEEP);
      this.grow(-1);
      this.expression(expr.right);
      this.patch(shortCut, 1, this.here());
      return this.emit(OP.TRUTH);
    }
    const opcode = BINARY_OPCODES[expr.op];
    if (opcode === undefined) throw errorAt(expr, `unknown operator '${expr.op}'`);
    this.expression(expr.left);
    this.expression(expr.right);
    this.emit(opcode);
    return this.grow(-1);
  }
}

/** Compiles a Program AST; throws LangError for a malformed AST (e.g. a call to an unknown procedure). */
function compile(program) {
  return new Compiler(program).compileProgram();
}

module.exports = { compile };
