'use strict';
// machine.js switches on literal opcode numbers (for V8's jump table), and sim/grid-ant.js compares
// with them; they must match opcodes.js.
const fs = require('fs');
const path = require('path');
const { OPCODE_NAMES } = require('../../lang/opcodes');

test('every case label in the machine names the opcode with that number', () => {
  const source = fs.readFileSync(path.join(__dirname, '../../lang/machine.js'), 'utf8');
  const labels = [...source.matchAll(/case (\d+):.*?\/\/ ([A-Z_]+)/g)].map((m) => [Number(m[1]), m[2]]);
  expect(labels.map(([n]) => n)).toEqual(OPCODE_NAMES.map((_, i) => i));
  for (const [n, name] of labels) expect(name).toBe(OPCODE_NAMES[n]);
});

test("the grid ant's fast path (sim/grid-ant.js) compares literal opcodes too: each names the opcode with that number", () => {
  const source = fs.readFileSync(path.join(__dirname, '../../sim/grid-ant.js'), 'utf8');
  const compared = [...source.matchAll(/op === (\d+)\) \{ \/\/ ([A-Z_]+)/g)].map((m) => [Number(m[1]), m[2]]);
  expect(compared.map(([, name]) => name).sort()).toEqual(['ACT', 'JUMP', 'MARK', 'SENSE_JUMP_FALSE']);
  for (const [n, name] of compared) expect(name).toBe(OPCODE_NAMES[n]);
});
