'use strict';
// Issue 15, point 4: every input that used to give an internal error, a stack trace or a hang
// now gives one clear line and exit 1 (bad input) or 2 (bad usage).
const fs = require('fs');
const os = require('os');
const path = require('path');
const { main } = require('../../cli/main');
const { mapGenome, MAX_EXPANSIONS } = require('../../evolver/mapper');
const { parseGrammar } = require('../../evolver/grammar');
const { stringifyDeep } = require('../../blocks/deep-json');
const { describeJsonError } = require('../../lang/json-problem');

const ROOT = path.join(__dirname, '..', '..');
const MAZE1 = path.join(ROOT, 'examples', 'maze1-solution.txt');
const MAZE_BNF = path.join(ROOT, 'grammars', 'maze.bnf');
const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'evobot-bad-input-'));
const file = (name, text) => {
  const f = path.join(dir, name);
  fs.writeFileSync(f, text);
  return f;
};

async function evobot(args, stdin = '') {
  let out = '';
  let err = '';
  const code = await main(args, { stdout: (s) => { out += s; }, stderr: (s) => { err += s; }, readStdin: async () => stdin });
  return { code, out, err };
}

// One line, naming the command, no stack frame.
function expectOneLine(err, command) {
  expect(err).toMatch(new RegExp(`^evobot ${command}: [^\\n]+\\n$`));
  expect(err).not.toMatch(/\n\s+at /);
}

describe('run', () => {
  test.each([['1e100'], ['2147483647']])('--steps %s is refused up front (a million is the most)', async (steps) => {
    const { code, err } = await evobot(['run', '--arena', 'maze1', '--program', MAZE1, '--steps', steps]);
    expect(code).toBe(2);
    expectOneLine(err, 'run');
    expect(err).toContain('--steps must be at most 1000000');
  });

  test('a colour that names nothing at run time (1e308 * 10) is simply not ahead', async () => {
    const program = file('inf-colour.txt', 'set c 1e308 * 10\nif colour-ahead? :c [ forward ]\n');
    const { code, out, err } = await evobot(['run', '--arena', 'maze1', '--program', program, '--steps', '20', '--json']);
    expect(err).toBe('');
    expect(code).toBe(0);
    expect(JSON.parse(out).moves).toBe(0);
  });

  test('a folder given as the program or the arena says so', async () => {
    let r = await evobot(['run', '--arena', 'maze1', '--program', dir]);
    expect(r.code).toBe(1);
    expectOneLine(r.err, 'run');
    expect(r.err).toContain('it is a folder, not a file');
    r = await evobot(['run', '--arena', dir, '--program', MAZE1]);
    expect(r.code).toBe(1);
    expect(r.err).toContain('it is a folder, not a file');
  });
});

describe('grammars', () => {
  test('--grammar <a folder> is an input error, not EISDIR', async () => {
    const { code, err } = await evobot(['evolve', '--grammar', dir, '--arena', 'maze1', '--fitness', 'maze']);
    expect(code).toBe(1);
    expectOneLine(err, 'evolve');
    expect(err).toContain(`cannot read grammar file '${dir}': it is a folder, not a file`);
  });

  test.each([['99999999999'], ['130000']])('GE_RANGE:%s is refused with its place', (n) => {
    expect(() => parseGrammar(`<s> ::= forward | GE_RANGE:${n}\n`, { source: 'g.bnf' }))
      .toThrow(`g.bnf: line 1, col 19: GE_RANGE:${n} is too large: a grammar's ranges may add up to 100000 numbers in all`);
  });

  test('ranges are counted over the whole grammar; one just under the bound still works', () => {
    expect(() => parseGrammar('<s> ::= GE_RANGE:60000\n<t> ::= GE_RANGE:60000\n')).toThrow(/line 2, col 9: GE_RANGE:60000 is too large/);
    expect(parseGrammar('<s> ::= GE_RANGE:50000\n').rules[0].alts).toHaveLength(50000);
  });

  // 40 levels of `<a> ::= <b><b>`: 2^40 expansions from any genome, without reading a codon.
  const doubling = (start) => [start, ...Array.from({ length: 40 }, (_, i) => `<r${i}> ::= <r${i + 1}><r${i + 1}>`), '<r40> ::= forward '].join('\n');

  test('a grammar whose rules double each level maps to invalid past the expansion bound', () => {
    const grammar = parseGrammar(doubling('<s> ::= <r0> | forward'));
    const r = mapGenome(grammar, [0, 1, 2]);
    expect(r).toEqual({ valid: false, phenotype: null, used: 1 });
    // A derivation of exactly the bound is still fine: 2^12 leaves and 2^13 - 1 expansions under <r0>.
    const small = parseGrammar(['<s> ::= <r0>', ...Array.from({ length: 12 }, (_, i) => `<r${i}> ::= <r${i + 1}><r${i + 1}>`), '<r12> ::= forward '].join('\n'));
    expect(2 ** 13).toBeLessThan(MAX_EXPANSIONS);
    expect(mapGenome(small, [0]).phenotype).toBe('forward'.repeat(4096));
  });

  test('evolve with a grammar whose every derivation doubles is refused at once, naming the start rule', async () => {
    const grammar = file('doubling.bnf', doubling('<s> ::= <r0> | left <r0>'));
    const { code, err } = await evobot(['evolve', '--grammar', grammar, '--arena', 'maze1', '--fitness', 'maze', '--generations', '1', '--population', '4', '--json']);
    expect(code).toBe(1);
    expectOneLine(err, 'evolve');
    expect(err).toContain('doubling.bnf: line 1, col 1: every derivation of <s> takes more than 20000 expansions');
  });
});

describe('--fitness-module: every failure is the module\'s, in one line', () => {
  const modules = {
    'missing.js': [null, "fitness module '%s': cannot load it: no such file"],
    'syntax.js': ['module.exports = (;\n', "fitness module '%s': cannot load it: SyntaxError: "],
    'throws.js': ['throw new Error("not today");\n', "fitness module '%s': cannot load it: Error: not today"],
    'fails.js': ['module.exports = { score() { throw new TypeError("no visits") } };\n', "fitness module '%s': its score() failed on the program '"],
    'nan.js': ['module.exports = () => "high";\n', "fitness module '%s': its score() must return a number, got high for the program '"],
  };
  test.each(Object.keys(modules))('%s', async (name) => {
    const [text, expected] = modules[name];
    const modulePath = path.join(dir, name);
    if (text !== null) fs.writeFileSync(modulePath, text);
    for (const workers of ['0', '1']) {
      const { code, err } = await evobot(['evolve', '--grammar', MAZE_BNF, '--arena', 'maze1', '--fitness', 'custom', '--fitness-module', modulePath,
        '--generations', '1', '--population', '4', '--workers', workers, '--json']);
      expect(code).toBe(1);
      expectOneLine(err, 'evolve');
      expect(err).toContain(expected.replace('%s', modulePath));
    }
  });
});

test('evolve --out <an existing file> is refused before the run', async () => {
  const existing = file('existing', 'keep me');
  const { code, out, err } = await evobot(['evolve', '--grammar', MAZE_BNF, '--arena', 'maze1', '--fitness', 'maze', '--generations', '1', '--population', '4', '--out', existing]);
  expect(code).toBe(1);
  expect(out).toBe('');
  expect(err).toBe(`evobot evolve: --out '${existing}': cannot write results there: a file is in the way (it must be a folder)\n`);
  expect(fs.readFileSync(existing, 'utf8')).toBe('keep me');
});

describe('blocks with thousands of statements in a row', () => {
  test('the workspace JSON is written (one nesting level per statement)', async () => {
    const program = file('long.txt', 'forward\n'.repeat(5000));
    const { code, out, err } = await evobot(['blocks', '--program', program, '--json']);
    expect(err).toBe('');
    expect(code).toBe(0);
    let block = JSON.parse(out).blocks.blocks[0].inputs.DO.block;
    let count = 0;
    for (; block; block = block.next && block.next.block) count++;
    expect(count).toBe(5000);
  });

  test('stringifyDeep writes what JSON.stringify writes', () => {
    const value = { a: [1, 'two', null, undefined, { b: true, c: undefined, d: [] }], e: {}, f: 'é"\n', g: -0.5 };
    expect(stringifyDeep(value)).toBe(JSON.stringify(value));
    expect(stringifyDeep(value, 2)).toBe(JSON.stringify(value, null, 2));
    expect(stringifyDeep([])).toBe('[]');
    expect(stringifyDeep('x')).toBe('"x"');
  });
});

describe('JSON errors never copy the input\'s raw bytes', () => {
  const cases = ['\x00\x01binary', '{"a":\x07}', '[1,\x1b[31m', '{"a": 1,\n"b": \u202e}', `${'a'.repeat(100)}\x1b`];
  test.each(cases.map((c) => [JSON.stringify(c), c]))('%s', (_, text) => {
    let error;
    try { JSON.parse(text); } catch (e) { error = e; }
    const message = describeJsonError(text, error).text;
    // eslint-disable-next-line no-control-regex -- the raw bytes are what must not appear
    expect(message).not.toMatch(/[\u0000-\u001f\u007f-\u009f\u202a-\u202e]/);
    expect(message).toMatch(/^not valid JSON/);
  });

  test('map: a binary stdin is described, not echoed', async () => {
    const { code, err } = await evobot(['map', '--grammar', MAZE_BNF], '\x1b]0;pwned\x07');
    expect(code).toBe(2);
    expectOneLine(err, 'map');
    expect(err).toContain("it is not valid JSON (Unexpected token 'U+001B')");
  });
});
