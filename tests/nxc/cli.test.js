'use strict';
// `evobot nxc` and `evobot compile`: NXC out, an .rxe that is nbc's own output, nbc's errors as ours.
const fs = require('fs');
const os = require('os');
const path = require('path');
const { main } = require('../../cli/main');
const { parse } = require('../../lang');
const { generateNxc } = require('../../nxc/generate');
const { compileNxc, findNbc } = require('../../nxc/compile-node');

const EXAMPLE = path.join(__dirname, '../../examples/maze3-solution.txt');

async function evobot(args) {
  let out = '';
  let err = '';
  const code = await main(args, { stdout: (s) => { out += s; }, stderr: (s) => { err += s; }, readStdin: async () => '' });
  return { code, out, err };
}

const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'evobot-nxc-cli-'));
afterAll(() => fs.rmSync(dir, { recursive: true, force: true }));

test('evobot nxc prints the NXC (statements tagged with their program line), or writes it with --out', async () => {
  const printed = await evobot(['nxc', '--program', EXAMPLE, '--steps', '120', '--goal', 'marker']);
  expect(printed.code).toBe(0);
  expect(printed.out).toContain('#define STEP_BUDGET 120\n');
  expect(printed.out).toContain('#define GOAL_MARKER S2');
  expect(printed.out).toMatch(/act_turn\(TURN_ANGLE\); \/\/ line 2\n/);
  const out = path.join(dir, 'maze3.nxc');
  expect((await evobot(['nxc', '--program', EXAMPLE, '--steps', '120', '--goal', 'marker', '--out', out])).out).toBe('');
  expect(fs.readFileSync(out, 'utf8')).toBe(printed.out);
  expect((await evobot(['nxc', '--program', EXAMPLE, '--goal', 'sometimes'])).code).toBe(2);
});

const withNbc = findNbc().found ? describe : describe.skip;
withNbc('with nbc', () => {
  test('evobot compile writes exactly what nbc makes of the NXC', async () => {
    const out = path.join(dir, 'maze3.rxe');
    const run = await evobot(['compile', '--program', EXAMPLE, '--out', out, '--json']);
    expect(run.code).toBe(0);
    const rxe = fs.readFileSync(out);
    expect(JSON.parse(run.out)).toEqual({ out, bytes: rxe.length });
    const direct = compileNxc(generateNxc(parse(fs.readFileSync(EXAMPLE, 'utf8'))));
    expect(rxe.equals(direct)).toBe(true);
  });

  test('nbc\'s errors name the behaviour program\'s line where the NXC came from', () => {
    const broken = 'task main() {\n  undefined_thing = 1; // line 7\n}\n';
    expect(() => compileNxc(broken)).toThrow(/line 7: Undefined Identifier undefined_thing \(NXC line 2\)/);
  });
});

test('without nbc, compile says how to install it and evobot nxc still works', async () => {
  const before = process.env.EVOBOT_NBC;
  process.env.EVOBOT_NBC = path.join(dir, 'no-such-nbc');
  try {
    const run = await evobot(['compile', '--program', EXAMPLE, '--out', path.join(dir, 'x.rxe')]);
    expect(run.code).toBe(1);
    expect(run.err).toMatch(/install nbc \(Debian: apt-get install nbc\)/);
    expect(fs.existsSync(path.join(dir, 'x.rxe'))).toBe(false);
    expect((await evobot(['nxc', '--program', EXAMPLE])).code).toBe(0);
  } finally {
    if (before === undefined) delete process.env.EVOBOT_NBC;
    else process.env.EVOBOT_NBC = before;
  }
});
