'use strict';
// bin/evobot.js ends a one-shot command's process itself once the output is written (not
// waiting for V8's leftover background work): the output must still arrive whole through a pipe,
// well past a pipe's 64 kB buffer, and the exit codes stay the command's own.
const path = require('path');
const { spawnSync } = require('child_process');

const EVOBOT = path.join(__dirname, '..', '..', 'bin', 'evobot.js');

jest.setTimeout(120000); // child processes on a loaded machine

const evobot = (args, input = '') => spawnSync(process.execPath, [EVOBOT, ...args], { encoding: 'utf8', input, maxBuffer: 1 << 24 });

test('a long JSON answer arrives whole through a pipe, exit code 0', () => {
  // 10 runs × 101 generations of history: about 100 kB on one line.
  const done = evobot(['evolve', '--grammar', 'colours-example1', '--arena', 'colour', '--fitness', 'codelength',
    '--runs', '10', '--generations', '100', '--population', '4', '--steps', '10', '--seed', '1', '--json']);
  expect(done.status).toBe(0);
  expect(done.stdout.length).toBeGreaterThan(1 << 16);
  expect(done.stdout.endsWith('}\n')).toBe(true);
  const result = JSON.parse(done.stdout);
  expect(result.history).toHaveLength(10 * 101);
  expect(result.runs).toHaveLength(10);
});

test('a usage error keeps its message on stderr and exit code 2; a user error exit code 1', () => {
  const usage = evobot(['run', '--arena', 'maze1']);
  expect(usage.status).toBe(2);
  expect(usage.stderr).toBe('evobot run: --program <file|-> is required\n');
  const badProgram = evobot(['run', '--arena', 'maze1', '--program', '-'], 'ROBOT::FORWARD ]\n');
  expect(badProgram.status).toBe(1);
  expect(badProgram.stderr).toBe("evobot run: <stdin>: line 1, col 16: ']' without a matching '['\n");
});
