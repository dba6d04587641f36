'use strict';
// Saved workspaces in the format the blocks wrote before block records (issue 11, point 3),
// made once from that code: every one must keep opening as the same program, and the converter
// must keep writing the same workspace for it. Regenerate only after a deliberate format change.
const fs = require('fs');
const path = require('path');
const lang = require('../../lang');
const { astToWorkspace, workspaceToAst } = require('../../blocks/convert');

const FIXTURES = path.join(__dirname, 'fixtures', 'workspaces');
const EXAMPLES = path.join(__dirname, '..', '..', 'examples');
const fixtures = fs.readdirSync(FIXTURES).filter((f) => f.endsWith('.json')).sort();

function sourceOf(name) {
  const own = path.join(FIXTURES, `${name}.txt`);
  return fs.readFileSync(fs.existsSync(own) ? own : path.join(EXAMPLES, `${name}.txt`), 'utf8');
}

test('the fixtures cover every block type the converter writes', () => {
  const types = new Set();
  for (const file of fixtures) {
    JSON.stringify(JSON.parse(fs.readFileSync(path.join(FIXTURES, file), 'utf8')), (key, value) => {
      if (key === 'type' && typeof value === 'string') types.add(value);
      return value;
    });
  }
  const { toolboxBlockTypes } = require('../../blocks');
  for (const type of toolboxBlockTypes('expert')) expect([type, types.has(type)]).toEqual([type, true]);
});

describe.each(fixtures)('%s', (file) => {
  const saved = JSON.parse(fs.readFileSync(path.join(FIXTURES, file), 'utf8'));
  const program = lang.parse(sourceOf(file.replace(/\.json$/, '')));

  test('opens as the program it was saved from', () => {
    expect(lang.print(workspaceToAst(saved))).toBe(lang.print(program));
  });

  test('is what the converter still writes for that program', () => {
    expect(astToWorkspace(program)).toEqual(saved);
  });
});
