'use strict';
const { parseArgs, parseOptions, UsageError } = require('../../cli/args');
const { main } = require('../../cli/main');

const spec = {
  steps: { type: 'integer', default: 300, min: 1 },
  omega: { type: 'number', default: 1, min: 0 },
  json: { type: 'boolean', default: false },
  fitness: { type: 'string', choices: ['maze', 'codelength'] },
};

describe('parseOptions: a command that takes options only', () => {
  test('gives the options, and refuses a stray word (a switch takes no value)', () => {
    expect(parseOptions(['--json', '--steps', '40'], spec)).toEqual({ steps: 40, omega: 1, json: true });
    expect(() => parseOptions(['--json', 'yes'], spec)).toThrow(new UsageError("unexpected argument 'yes'"));
  });

  test.each(['arenas', 'bench', 'run', 'evolve', 'explore', 'nxt emulate'])('evobot %s with a stray word is a usage error before it does anything', async (command) => {
    let err = '';
    const code = await main([...command.split(' '), '--json', 'stray'], { stdout: () => {}, stderr: (s) => { err += s; }, readStdin: async () => '' });
    expect(code).toBe(2);
    expect(err).toMatch(/unexpected argument 'stray'/);
  });
});

test("evobot bench --only with a key no part has is a usage error naming the parts' keys, not a run of nothing", async () => {
  let err = '';
  let out = '';
  const code = await main(['bench', '--only', 'colourArena,colorArena'], { stdout: (s) => { out += s; }, stderr: (s) => { err += s; }, readStdin: async () => '' });
  expect(code).toBe(2);
  expect(out).toBe('');
  expect(err).toMatch(/--only: no bench part 'colorArena' \(parts: .*\bcolourArena\b.*\)/);
});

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

  test.each(['run', 'explore', 'evolve', 'grammar', 'nxt', 'arenas'])('%s --help and help %s print its usage from its option table (exit 0)', async (name) => {
    const viaFlag = io();
    expect(await main([name, '--help'], viaFlag.io)).toBe(0);
    const viaHelp = io();
    expect(await main(['help', name], viaHelp.io)).toBe(0);
    expect(viaHelp.out.stdout).toBe(viaFlag.out.stdout);
    expect(viaFlag.out.stdout).toMatch(new RegExp(`^usage: evobot ${name}`));
    const cmd = require(`../../cli/commands/${name}`);
    // Every option the command parses is in its usage text.
    for (const option of Object.keys(cmd.options || {})) expect(viaFlag.out.stdout).toContain(`--${option}`);
  });

  test('run --help lists --steps with its default; help of an unknown command exits 2', async () => {
    const r = io();
    await main(['run', '--help'], r.io);
    expect(r.out.stdout).toMatch(/ {2}--steps <N> +how many steps the episode lasts \(default 300\)/);
    const bad = io();
    expect(await main(['help', 'frobnicate'], bad.io)).toBe(2);
  });

  test("evolve --help states the GA settings' defaults and ranges from the evolver's settings table", async () => {
    const { PARAMETERS } = require('../../evolver/settings');
    const r = io();
    expect(await main(['evolve', '--help'], r.io)).toBe(0);
    const { lo, hi } = PARAMETERS.population;
    expect(r.out.stdout).toMatch(new RegExp(`--population <number> +default ${PARAMETERS.population.default}; whole number from ${lo} to ${hi}\n`));
    expect(r.out.stdout).toMatch(/--generation-gap <number> +default 0\.9; above 0 to 1\n/);
  });

  test('help lists the commands', async () => {
    const { out, io: sink } = io();
    expect(await main(['help'], sink)).toBe(0);
    expect(out.stdout).toMatch(/^usage: evobot <command>/);
    expect(out.stdout).toMatch(/bench/);
  });
});
