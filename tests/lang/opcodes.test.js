'use strict';
// machine.js switches on literal opcode numbers (for V8's jump table); they must match opcodes.js.
const fs = require('fs');
const path = require('path');
const { OPCODE_NAMES } = require('../../lang/opcodes');

test('every case label in the machine names the opcode with that number', () => {
  const source = fs.readFileSync(path.join(__dirname, '../../lang/machine.js'), 'utf8');
  const labels = [...source.matchAll(/case (\d+):.*?\/\/ ([A-Z_]+)/g)].map((m) => [Number(m[1]), m[2]]);
  expect(labels.map(([n]) => n)).toEqual(OPCODE_NAMES.map((_, i) => i));
  for (const [n, name] of labels) expect(name).toBe(OPCODE_NAMES[n]);
});
