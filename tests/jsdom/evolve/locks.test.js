'use strict';
// Locked blocks stay as they are; evolution only fills the holes (unlocked runs, empty branches,
// procedure bodies).
const lang = require('../../../lang');
const { mapGenome, parseGrammar } = require('../../../evolver');
const { astToWorkspace, workspaceToAst } = require('../../../blocks');
const { levelGrammarObject } = require('../../../blocks/level-grammar');
const { lockedGrammarText, lockedBlockIds, LOCK_MARK } = require('../../../app/renderer/evolve/locks');
const { FieldError } = require('../../../app/renderer/evolve/settings');

/** The workspace of a program with the blocks whose statement matches `lock` marked locked. */
function workspaceWithLocks(text, lock) {
  const json = astToWorkspace(lang.parse(text, { source: 'test' }));
  const ast = workspaceToAst(json);
  const ids = new Set();
  const walk = (stmts) => stmts.forEach((s) => {
    if (lock(s)) ids.add(s.id);
    for (const key of ['then', 'else', 'body']) if (Array.isArray(s[key])) walk(s[key]);
  });
  walk(ast.body);
  ast.procedures.forEach((p) => walk(p.body));
  const mark = (b) => {
    if (!b) return;
    if (ids.has(b.id)) b.data = LOCK_MARK;
    for (const input of Object.values(b.inputs || {})) mark(input.block);
    if (b.next) mark(b.next.block);
  };
  json.blocks.blocks.forEach(mark);
  return { json, ast };
}

function phenotypes(text, count = 60) {
  const grammar = parseGrammar(text, { source: 'locked' });
  const out = [];
  for (let i = 0; i < count; i++) {
    const genome = Array.from({ length: 30 }, (_, k) => (i * 37 + k * 11 + ((i * k) % 7)) % 256);
    const { valid, phenotype } = mapGenome(grammar, genome, { maxWraps: 10 });
    if (valid) out.push(phenotype);
  }
  return out;
}

const beginner = levelGrammarObject('beginner');

test('a locked ifelse with an empty branch: every derivation keeps it and fills only the branch', () => {
  const { json, ast } = workspaceWithLocks('ifelse obstacle-ahead? [ ] [ forward ]\nbackward', (s) => s.type === 'IfElse' || s.name === 'forward');
  expect(lockedBlockIds(json).size).toBe(2);
  const text = lockedGrammarText(ast, json, beginner);
  const found = phenotypes(text);
  expect(found.length).toBeGreaterThan(20);
  for (const p of found) {
    const program = lang.parse(p, { source: p });
    expect(program.body[0]).toMatchObject({ type: 'IfElse', cond: { type: 'Sensor', name: 'obstacle-ahead?' }, else: [{ type: 'Action', name: 'forward' }] });
    expect(program.body[0].then.length).toBeGreaterThan(0);
  }
  // The unlocked `backward` after it is a hole too: evolution may put anything there.
  expect(new Set(found.map((p) => lang.print(lang.parse(p, { source: p })).split('\n').slice(1).join('\n'))).size).toBeGreaterThan(5);
});

test('a procedure keeps its name and its locked calls; its unlocked body is evolved', () => {
  const { json, ast } = workspaceWithLocks('to wiggle\n  left\n  right\nend\nwiggle\nforward', (s) => s.type === 'Call');
  const found = phenotypes(lockedGrammarText(ast, json, beginner));
  expect(found.length).toBeGreaterThan(10);
  for (const p of found) {
    const program = lang.parse(p, { source: p });
    expect(program.procedures.map((d) => d.name)).toEqual(['wiggle']);
    expect(program.body[0]).toMatchObject({ type: 'Call', name: 'wiggle' });
  }
});

test('nothing locked, or nothing left to evolve, is said to the child', () => {
  const none = workspaceWithLocks('forward', () => false);
  expect(() => lockedGrammarText(none.ast, none.json, beginner)).toThrow(FieldError);
  expect(() => lockedGrammarText(none.ast, none.json, beginner)).toThrow(/No block is locked yet/);
  const all = workspaceWithLocks('forward\nleft', () => true);
  expect(() => lockedGrammarText(all.ast, all.json, beginner)).toThrow(/nothing to fill in/);
});
