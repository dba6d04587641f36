'use strict';
// The CLI contract: `evobot run --json` and `evobot arenas --json`, their exit codes and errors.
const fs = require('fs');
const os = require('os');
const path = require('path');
const { main } = require('../../cli/main');

const ROOT = path.join(__dirname, '..', '..');
const MAZE3 = path.join(ROOT, 'examples', 'maze3-solution.txt');

async function evobot(args, stdin = '') {
  let out = '';
  let err = '';
  const code = await main(args, { stdout: (s) => { out += s; }, stderr: (s) => { err += s; }, readStdin: async () => stdin });
  return { code, out, err };
}

function tempFile(name, text) {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'evobot-sim-'));
  const file = path.join(dir, name);
  fs.writeFileSync(file, text);
  return file;
}

describe('evobot run', () => {
  test('--json prints the contract object', async () => {
    const { code, out, err } = await evobot(['run', '--arena', 'maze3', '--program', MAZE3, '--steps', '600', '--json']);
    expect(err).toBe('');
    expect(code).toBe(0);
    const r = JSON.parse(out);
    expect(Object.keys(r).sort()).toEqual(['bumps', 'fitness', 'foodEaten', 'goalReached', 'maxSteps', 'moves', 'obstaclesDetected', 'path', 'steps', 'turns', 'visits']);
    expect(Object.keys(r.fitness).sort()).toEqual(['codelength', 'maze', 'omega']);
    expect(r).toMatchObject({ goalReached: true, steps: 326, maxSteps: 600, foodEaten: 0, fitness: { omega: 1 } });
    expect(r.visits).toMatchObject({ width: 30, height: 30 });
    expect(r.visits.counts).toHaveLength(900);
    expect(r.visits.counts.every(Number.isInteger)).toBe(true);
    expect(r.path[0]).toEqual([115, 225, 180]);
    expect(r.path).toHaveLength(327);
  });

  test('--omega weights the codelength; the program can come from stdin', async () => {
    const text = fs.readFileSync(MAZE3, 'utf8');
    const one = JSON.parse((await evobot(['run', '--arena', 'maze3', '--program', '-', '--json'], text)).out);
    const two = JSON.parse((await evobot(['run', '--arena', 'maze3', '--program', '-', '--omega', '2', '--json'], text)).out);
    expect(two.fitness.omega).toBe(2);
    expect(two.fitness.codelength).toBeGreaterThan(one.fitness.codelength);
    expect(two.visits).toEqual(one.visits);
  });

  test('without --json: a readable summary', async () => {
    const { code, out } = await evobot(['run', '--arena', 'santa-fe', '--program', tempFile('ant.txt', 'ifelse food-ahead? [forward] [right]')]);
    expect(code).toBe(0);
    expect(out).toMatch(/arena +Santa Fe trail \(santa-fe\)/);
    expect(out).toMatch(/food eaten \d+/);
    expect(out).toMatch(/fitness +maze -?\d+, codelength [\d.]+ \(omega 1\)/);
  });

  test('an arena file is read and validated', async () => {
    const arena = tempFile('box.json', JSON.stringify({
      format: 'evobot-arena', version: 1, name: 'box', kind: 'continuous', width: 60, height: 60, cellSize: 20,
      start: [{ x: 30, y: 30 }],
    }));
    const r = JSON.parse((await evobot(['run', '--arena', arena, '--program', MAZE3, '--steps', '10', '--json'])).out);
    expect(r.visits.counts).toHaveLength(9);
  });

  test.each([
    [['run', '--program', MAZE3], /--arena <name\|file> is required/],
    [['run', '--arena', 'maze1'], /--program <file\|-> is required/],
    [['run', '--arena', 'maze1', '--program', MAZE3, '--steps', 'many'], /--steps expects a number, got 'many'/],
    [['run', '--arena', 'maze1', '--program', MAZE3, '--seed', '1.5'], /--seed expects a whole number/],
    [['run', '--arena', 'maze1', '--program', MAZE3, '--omega', '0'], /--omega must be greater than 0/],
    [['run', '--arena', 'maze1', '--program', MAZE3, '--colour'], /unknown option --colour/],
  ])('bad arguments %j: one line, exit 2', async (args, message) => {
    const { code, err, out } = await evobot(args);
    expect(code).toBe(2);
    expect(out).toBe('');
    expect(err).toMatch(message);
    expect(err.trim().split('\n')).toHaveLength(1);
  });

  test('a program with a syntax error: file, line and column, exit 1', async () => {
    const bad = tempFile('bad.txt', 'forward\nifelse obstacle-ahead? [ left [ forward ]\n');
    const { code, err } = await evobot(['run', '--arena', 'maze1', '--program', bad]);
    expect(code).toBe(1);
    expect(err).toMatch(new RegExp(`bad\\.txt: line \\d+, col \\d+`));
    expect(err).not.toMatch(/\n\s+at /);
  });

  test('an arena file with a bad field: file and field, exit 1', async () => {
    const arena = tempFile('maze.json', JSON.stringify({
      format: 'evobot-arena', version: 1, name: 'm', kind: 'continuous', width: 60, height: 60, cellSize: 10,
      walls: [{ shape: 'rect', x: 0, y: 0, w: 'ten', h: 5 }], start: [{ x: 30, y: 30 }],
    }));
    const { code, err } = await evobot(['run', '--arena', arena, '--program', MAZE3]);
    expect(code).toBe(1);
    expect(err).toContain(`${arena}: walls[0].w: expected a positive number, got "ten"`);
  });

  test('an unknown arena name is a usage error (exit 2) listing the names; a missing arena file exits 1 naming it', async () => {
    const { code, err } = await evobot(['run', '--arena', 'maze7', '--program', MAZE3]);
    expect(code).toBe(2);
    expect(err).toMatch(/--arena: no built-in arena is called 'maze7'; the arenas are maze1, maze2, .*santa-fe/);
    const file = await evobot(['run', '--arena', '/nonexistent/a.json', '--program', MAZE3]);
    expect(file.code).toBe(1);
    expect(file.err).toMatch(/--arena: cannot read arena file '\/nonexistent\/a\.json': no such file/);
  });

  test('a truncated arena file says it ends early and at which line', async () => {
    const file = tempFile('cut.json', '{\n  "format": "evobot-arena",\n  "walls": [\n');
    const { code, err } = await evobot(['run', '--arena', file, '--program', MAZE3]);
    expect(code).toBe(1);
    expect(err).toMatch(/cut\.json: not valid JSON: it ends early \(line 3, after "\\"walls\\": \["\)/);
  });

  test('a missing program file: exit 1', async () => {
    const { code, err } = await evobot(['run', '--arena', 'maze1', '--program', '/nonexistent/p.txt']);
    expect(code).toBe(1);
    expect(err).toMatch(/cannot read program file '\/nonexistent\/p\.txt': no such file/);
  });

  test('--png writes a PNG picture of the run', async () => {
    const png = path.join(fs.mkdtempSync(path.join(os.tmpdir(), 'evobot-sim-')), 'run.png');
    const { code } = await evobot(['run', '--arena', 'maze1', '--program', MAZE3, '--steps', '50', '--png', png]);
    expect(code).toBe(0);
    expect(fs.readFileSync(png).subarray(1, 4).toString()).toBe('PNG');
  });
});

describe('evobot arenas', () => {
  test('--json lists [{name, title, width, height, kind}]', async () => {
    const { code, out } = await evobot(['arenas', '--json']);
    expect(code).toBe(0);
    const list = JSON.parse(out);
    expect(list.map((a) => a.name)).toEqual(['maze1', 'maze2', 'maze3', 'colour', 'line', 'santa-fe', 'los-altos', 'hampton-court', 'chevening']);
    expect(list[0]).toEqual({ name: 'maze1', title: 'Maze I', width: 200, height: 200, kind: 'continuous' });
  });

  test('a readable table without --json; stray arguments exit 2', async () => {
    expect((await evobot(['arenas'])).out).toMatch(/^santa-fe +Santa Fe trail +32×32 cells +grid$/m);
    expect((await evobot(['arenas', 'extra'])).code).toBe(2);
  });
});
