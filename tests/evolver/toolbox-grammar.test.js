'use strict';
// The toolbox grammar builder: what a toolbox offers, in language words → a GE grammar whose
// derivations use only those words, with every rule reachable.
const fs = require('fs');
const os = require('os');
const path = require('path');
const lang = require('../../lang');
const { PRIMITIVES } = require('../../lang/primitives');
const { mapGenome } = require('../../evolver/mapper');
const { grammarToBnf, analyseGrammarText } = require('../../evolver/grammar');
const { toolboxGrammar, toolboxGrammarObject, CONTROL_WORDS, VALUE_CHOICES } = require('../../evolver/toolbox-grammar');
const { primitivesUsed } = require('../../evolver/grammar-primitives');
const { createRandom } = require('../../evolver/random');
const { main } = require('../../cli/main');

function derivations(grammar, count, seed) {
  const random = createRandom(seed);
  const out = [];
  for (let i = 0; i < count; i++) {
    const { phenotype } = mapGenome(grammar, Array.from({ length: 10 + random.int(60) }, () => random.int(256)), { maxWraps: 10 });
    if (phenotype !== null) out.push(phenotype);
  }
  return out;
}

async function cli(argv) {
  let stdout = '';
  let stderr = '';
  const code = await main(argv, { stdout: (s) => { stdout += s; }, stderr: (s) => { stderr += s; }, readStdin: async () => '' });
  return { code, stdout, stderr };
}

/** `evobot grammar check <file> --json` of the grammar's BNF text. */
async function grammarCheck(grammar) {
  const file = path.join(fs.mkdtempSync(path.join(os.tmpdir(), 'evotoolbox-')), 'toolbox.bnf');
  fs.writeFileSync(file, grammarToBnf(grammar));
  const { code, stdout } = await cli(['grammar', 'check', file, '--json']);
  return { code, report: JSON.parse(stdout) };
}

const EVERYTHING = {
  primitives: PRIMITIVES.map((p) => p.name), control: CONTROL_WORDS, comparisons: true, not: true, andOr: true,
};

test('derives only programs made of those blocks, all of which parse', () => {
  const grammar = toolboxGrammar({ primitives: ['forward', 'left', 'wait', 'colour-ahead?', 'bumped?'], control: ['ifelse', 'repeat'] });
  expect(primitivesUsed(grammar)).toEqual(['bumped?', 'colour-ahead?', 'forward', 'left', 'wait', 'ifelse', 'repeat']);
  const random = createRandom(3);
  let valid = 0;
  for (let i = 0; i < 200; i++) {
    const { phenotype } = mapGenome(grammar, Array.from({ length: 30 }, () => random.int(256)), { maxWraps: 5 });
    if (phenotype === null) continue;
    valid++;
    expect(() => lang.parse(phenotype)).not.toThrow();
  }
  expect(valid).toBeGreaterThan(50);
});

test('without a sensing block, conditions are left out; bad names are refused', () => {
  const grammar = toolboxGrammar({ primitives: ['forward', 'right'], control: ['ifelse', 'repeat'] });
  expect(primitivesUsed(grammar)).toEqual(['forward', 'right', 'repeat']);
  expect(() => toolboxGrammar({ primitives: ['fly'] })).toThrow(/'fly' is not a primitive/);
  expect(() => toolboxGrammar({ primitives: ['obstacle-ahead?'] })).toThrow(/at least one action/);
  expect(() => toolboxGrammar({ primitives: ['forward'], control: ['loop'] })).toThrow(/unknown control statement 'loop'/);
});

test('forever and repeat without a sensing block: no <condition> at all, and `grammar check` is clean', async () => {
  const grammar = toolboxGrammar({ primitives: ['forward', 'right'], control: ['if', 'while', 'forever', 'repeat'] });
  const { rules } = toolboxGrammarObject({ primitives: ['forward', 'right'], control: ['if', 'while', 'forever', 'repeat'] });
  expect(Object.keys(rules)).toEqual(['program', 'statements', 'statement', 'action', 'angle', 'count']);
  expect(rules.statement.filter((s) => s !== '<action>')).toEqual(['repeat <count> [ <statements> ]', 'forever [ <statements> ]']);
  const { code, report } = await grammarCheck(grammar);
  expect(code).toBe(0);
  expect(report).toMatchObject({ ok: true, warnings: [], unreachable: [], nonTerminating: [], primitives: ['forward', 'right', 'forever', 'repeat'] });
});

test('everything offered: every rule is reachable, every derivation parses, and every option shows up', async () => {
  const grammar = toolboxGrammar(EVERYTHING);
  expect(analyseGrammarText(grammarToBnf(grammar)).problems).toEqual([]);
  const { code, report } = await grammarCheck(grammar);
  expect(code).toBe(0);
  expect(report.warnings).toEqual([]);
  const programs = derivations(grammar, 400, 11);
  expect(programs.length).toBeGreaterThan(150);
  for (const phenotype of programs) lang.parse(phenotype, { source: phenotype });
  const all = programs.join('\n');
  for (const piece of ['not ', ' and ', ' or ', 'forever [', 'while ', 'if ', '( distance < ', '( distance > ', 'left ', 'wait ', 'colour-ahead? ']) {
    expect(all).toContain(piece);
  }
});

test('a name alone offers every form; {name, argument} only one; the value choices fill the argument rules', () => {
  const actions = (primitives) => toolboxGrammarObject({ primitives, control: [] }).rules.action;
  expect(actions(['left', 'wait'])).toEqual(['left', 'left <angle>', 'wait <ms>']);
  expect(actions([{ name: 'left', argument: false }, { name: 'right', argument: true }])).toEqual(['left', 'right <angle>']);
  expect(actions(['forward', 'forward'])).toEqual(['forward']);
  const { rules } = toolboxGrammarObject({ primitives: ['right', 'wait'], control: [] });
  expect(rules.angle).toEqual(VALUE_CHOICES.angle);
  expect(rules.ms).toEqual(['100', '250', '500']);
  expect(toolboxGrammarObject({ primitives: ['right'], control: ['repeat'], values: { angle: [90, 180], count: ['2'] } }).rules)
    .toMatchObject({ angle: ['90', '180'], count: ['2'] });
});

test('actions outweigh control 3:1; with no control a statement is just an action', () => {
  expect(toolboxGrammarObject({ primitives: ['forward', 'bumped?'], control: ['ifelse'] }).rules.statement)
    .toEqual(['<action>', '<action>', '<action>', 'ifelse <condition> [ <statements> ] [ <statements> ]']);
  expect(toolboxGrammarObject({ primitives: ['forward', 'bumped?'], control: [] }).rules).toEqual({
    program: ['<statements>'], statements: ['<statement>', '<statement> <statements>'], statement: ['<action>'], action: ['forward'],
  });
});

test('not, and/or and distance comparisons come only with their blocks', () => {
  const condition = (offered) => toolboxGrammarObject({ primitives: ['forward', 'bumped?', 'distance'], control: ['if'], ...offered }).rules;
  expect(condition({})).toMatchObject({ condition: ['<test>'], test: ['bumped?'] });
  expect(condition({ not: true, andOr: true, comparisons: true })).toMatchObject({
    condition: ['<test>', 'not <test>', '( <test> and <test> )', '( <test> or <test> )'],
    test: ['bumped?', '( distance < <cm> )', '( distance > <cm> )'],
    cm: VALUE_CHOICES.cm,
  });
  // Comparisons need the distance sensor, and distance alone is no condition.
  expect(toolboxGrammarObject({ primitives: ['forward', 'bumped?'], control: ['if'], comparisons: true }).rules.test).toEqual(['bumped?']);
  expect(toolboxGrammarObject({ primitives: ['forward', 'distance'], control: ['if'] }).rules.condition).toBeUndefined();
});

test.each([
  [{ primitives: ['fd'] }, /toolbox: 'fd' is another spelling of 'forward'/],
  [{ primitives: [{ name: 'forward', argument: true }] }, /'forward' takes no argument/],
  [{ primitives: [{ name: 'wait', argument: false }] }, /'wait' needs its argument \(ms\)/],
  [{ primitives: [{ name: 'left', argument: 'yes' }] }, /'left': argument must be true or false/],
  [{ primitives: ['forward'], loops: ['repeat'] }, /unknown option 'loops'/],
  [{ primitives: ['forward'], values: { speed: [1] } }, /values\.speed: no such value rule/],
  [{ primitives: ['forward'], values: { angle: [] } }, /values\.angle: expected a non-empty list/],
  [{ primitives: ['forward'], values: { colour: ['dark red'] } }, /values\.colour: expected a non-empty list of numbers or single words/],
])('refuses %j with a GrammarError that names what is wrong', (offered, message) => {
  expect(() => toolboxGrammar(offered)).toThrow(message);
  expect(() => toolboxGrammar(offered)).toThrow(expect.objectContaining({ name: 'GrammarError', userFacing: true }));
});

describe('evobot evolve --toolbox', () => {
  const { levelGrammar } = require('../../blocks/level-grammar');

  test('evolves with the level\'s toolbox grammar: every program found uses only that toolbox\'s words', async () => {
    const r = await cli(['evolve', '--toolbox', 'beginner', '--arena', 'maze2', '--fitness', 'maze', '--generations', '2',
      '--population', '20', '--seed', '4', '--steps', '200', '--json']);
    expect(r).toMatchObject({ code: 0, stderr: '' });
    const { top } = JSON.parse(r.stdout);
    expect(top.length).toBeGreaterThan(3);
    const words = new Set(levelGrammar('beginner').grammar.terminals.flatMap((t) => t.split(/\s+/)));
    for (const { phenotype } of top) {
      lang.parse(phenotype, { source: phenotype });
      for (const token of phenotype.split(/\s+/)) if (!words.has(token)) throw new Error(`'${token}' of '${phenotype}' is not a beginner toolbox word`);
    }
  });

  test('needs exactly one of --grammar and --toolbox, and a known level', async () => {
    const base = ['evolve', '--arena', 'maze1', '--fitness', 'maze'];
    expect(await cli([...base, '--toolbox', 'novice'])).toMatchObject({ code: 2, stderr: expect.stringMatching(/--toolbox must be one of beginner, expert; got 'novice'/) });
    expect(await cli([...base, '--toolbox', 'expert', '--grammar', 'maze'])).toMatchObject({ code: 2, stderr: expect.stringMatching(/give one of --grammar <file\|name> or --toolbox beginner\|expert/) });
    expect((await cli(base)).code).toBe(2);
  });
});
