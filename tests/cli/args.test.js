'use strict';
const { parseArgs, UsageError } = require('../../cli/args');
const { main } = require('../../cli/main');

const spec = {
  steps: { type: 'integer', default: 300, min: 1 },
  omega: { type: 'number', default: 1, min: 0 },
  json: { type: 'boolean', default: false },
  fitness: { type: 'string', choices: ['maze', 'codelength'] },
};

describe('parseArgs', () => {
  test('applies defaults and converts values', () => {
    const { options, positional } = parseArgs(['check', '--steps', '40', '--omega=0.5', '--json'], spec);
    expect(options).toEqual({ steps: 40, omega: 0.5, json: true });
    expect(positional).toEqual(['check']);
  });

  test.each([
    [['--nope'], /unknown option --nope/],
    [['--steps'], /--steps needs a value/],
    [['--steps', 'ten'], /expects a number, got 'ten'/],
    [['--steps', '2.5'], /expects a whole number/],
    [['--steps', '0'], /at least 1/],
    [['--fitness', 'speed'], /one of maze, codelength/],
    [['--json=maybe'], /takes no value/],
  ])('%j is a usage error', (argv, message) => {
    expect(() => parseArgs(argv, spec)).toThrow(UsageError);
    expect(() => parseArgs(argv, spec)).toThrow(message);
  });
});

describe('main', () => {
  function io() {
    const out = { stdout: '', stderr: '' };
    return { out, io: { stdout: (s) => { out.stdout += s; }, stderr: (s) => { out.stderr += s; } } };
  }

  test('an unknown command exits 2 with a one-line message', async () => {
    const { out, io: sink } = io();
    expect(await main(['frobnicate'], sink)).toBe(2);
    expect(out.stderr).toBe("evobot: unknown command 'frobnicate' (try 'evobot help')\n");
  });

  test('help lists the commands', async () => {
    const { out, io: sink } = io();
    expect(await main(['help'], sink)).toBe(0);
    expect(out.stdout).toMatch(/^usage: evobot <command>/);
    expect(out.stdout).toMatch(/bench/);
  });
});
