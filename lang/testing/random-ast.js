'use strict';
// Random well-formed Program ASTs for property tests (printer round trips, blocks conversion,
// compiler and machine robustness). Deterministic for a given seed. Nodes carry no `loc`.
const { PRIMITIVES } = require('../primitives');
const { COLOUR_NAMES } = require('../colours');

const OPERATORS = ['+', '-', '*', '/', '<', '>', '=', '<=', '>=', '!=', 'and', 'or'];
const VARIABLE_NAMES = ['x', 'speed', 'turn-angle', 'count', 'seen?', 'home-colour'];
const PROCEDURE_NAMES = ['avoid', 'wiggle', 'explore', 'go-home', 'spin'];
const PARAM_NAMES = ['angle', 'n', 'steps'];

/** A small seeded generator (mulberry32): returns floats in [0, 1). */
function createRandom(seed) {
  let state = seed >>> 0;
  return function random() {
    state = (state + 0x6d2b79f5) >>> 0;
    let t = state;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

class Generator {
  constructor(random, { maxDepth, maxStatements, without }) {
    const drawn = PRIMITIVES.filter((p) => !without.includes(p.name));
    this.actions = drawn.filter((p) => p.action);
    this.reporters = drawn.filter((p) => !p.action);
    this.random = random;
    this.maxDepth = maxDepth;
    this.maxStatements = maxStatements;
    this.procedures = [];
    this.params = [];
  }

  int(n) { return Math.floor(this.random() * n); }
  pick(list) { return list[this.int(list.length)]; }
  chance(p) { return this.random() < p; }

  number() {
    const magnitude = this.chance(0.7) ? this.int(360) : Math.round(this.random() * 10000) / 100;
    return { type: 'Number', value: magnitude !== 0 && this.chance(0.2) ? -magnitude : magnitude };
  }

  expression(depth) {
    const leaf = depth >= this.maxDepth || this.chance(0.4);
    if (leaf) {
      switch (this.int(6)) {
        case 0: return this.number();
        case 1: return { type: 'Bool', value: this.chance(0.5) };
        case 2: return { type: 'Colour', name: this.pick(COLOUR_NAMES) };
        case 3: return { type: 'Var', name: this.pick([...VARIABLE_NAMES, ...this.params]) };
        default: return this.sensor(depth);
      }
    }
    switch (this.int(5)) {
      case 0: return { type: 'Not', arg: this.expression(depth + 1) };
      case 1: return { type: 'Random', max: this.expression(depth + 1) };
      case 2: return this.sensor(depth);
      default: return { type: 'Binary', op: this.pick(OPERATORS), left: this.expression(depth + 1), right: this.expression(depth + 1) };
    }
  }

  sensor(depth) {
    const entry = this.pick(this.reporters);
    if (!entry.arg) return { type: 'Sensor', name: entry.name };
    const arg = this.chance(0.5) ? { type: 'Colour', name: this.pick(COLOUR_NAMES) } : this.expression(depth + 1);
    return { type: 'Sensor', name: entry.name, arg };
  }

  block(depth) {
    const n = this.int(this.maxStatements + 1);
    return Array.from({ length: n }, () => this.statement(depth));
  }

  statement(depth) {
    const nested = depth < this.maxDepth && this.chance(0.35);
    if (!nested) return this.simpleStatement(depth);
    const cond = () => this.expression(depth + 1);
    switch (this.int(5)) {
      case 0: return { type: 'If', cond: cond(), then: this.block(depth + 1) };
      case 1: return { type: 'IfElse', cond: cond(), then: this.block(depth + 1), else: this.block(depth + 1) };
      case 2: return { type: 'Repeat', count: cond(), body: this.block(depth + 1) };
      case 3: return { type: 'While', cond: cond(), body: this.block(depth + 1) };
      default: return { type: 'Forever', body: this.block(depth + 1) };
    }
  }

  simpleStatement(depth) {
    const roll = this.int(10);
    if (roll < 6 || this.procedures.length === 0 && roll < 8) {
      const entry = this.pick(this.actions);
      const node = { type: 'Action', name: entry.name };
      if (entry.arg && (!entry.arg.optional || this.chance(0.5))) node.arg = this.chance(0.6) ? this.number() : this.expression(depth + 1);
      return node;
    }
    if (roll < 8) {
      const proc = this.pick(this.procedures);
      return { type: 'Call', name: proc.name, args: proc.params.map(() => this.expression(depth + 1)) };
    }
    return { type: 'Set', name: this.pick([...VARIABLE_NAMES, ...this.params]), value: this.expression(depth + 1) };
  }

  program() {
    const count = this.int(PROCEDURE_NAMES.length + 1);
    // Declare all procedures first so bodies (and the main program) may call any of them.
    this.procedures = PROCEDURE_NAMES.slice(0, count).map((name) => ({
      type: 'Procedure', name, params: PARAM_NAMES.slice(0, this.int(PARAM_NAMES.length + 1)), body: [],
    }));
    for (const proc of this.procedures) {
      this.params = proc.params;
      proc.body = this.block(1);
    }
    this.params = [];
    return { type: 'Program', body: this.block(0), procedures: this.procedures };
  }
}

/**
 * A random, well-formed Program AST.
 * @param {number} seed
 * @param {{maxDepth?: number, maxStatements?: number, without?: string[]}} [options]
 *   without: canonical primitive names never drawn (a test pinned to seeds chosen before a
 *   primitive existed keeps its programs: the draws are the same over the same list)
 */
function randomProgram(seed, { maxDepth = 3, maxStatements = 4, without = [] } = {}) {
  const unknown = without.find((name) => !PRIMITIVES.some((p) => p.name === name));
  if (unknown) throw new Error(`randomProgram: '${unknown}' is not a primitive's canonical name`);
  return new Generator(createRandom(seed), { maxDepth, maxStatements, without }).program();
}

/** A deep copy of an AST without `loc` (parser output compares equal to generated ASTs). */
function withoutLocations(node) {
  return JSON.parse(JSON.stringify(node, (key, value) => (key === 'loc' ? undefined : value)));
}

module.exports = { randomProgram, createRandom, withoutLocations };
