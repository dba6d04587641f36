'use strict';
// Conformance with an independent client: nxt-python (PyPI, pinned in .ci/run) drives
// `evobot nxt emulate` over a real pty with its whole Brick API and raw telegrams
// (tests/nxt/conformance/brick_api.py prints one `ok`/`FAIL` line per check).
const { spawn } = require('child_process');
const path = require('path');
const { PYTHON, pythonTest } = require('./support/nxt-python');
const { startEmulatorCli } = require('./support/emulator-cli');

const ROOT = path.join(__dirname, '../..');
const SCRIPT = path.join(__dirname, 'conformance/brick_api.py');
const maybe = pythonTest('tests/nxt/nxt-python.test.js');

/** The client's run: its exit code and everything it printed. */
function runClient(args) {
  const child = spawn(PYTHON, args, { cwd: ROOT, env: process.env });
  let stdout = '';
  let stderr = '';
  child.stdout.on('data', (d) => { stdout += d; });
  child.stderr.on('data', (d) => { stderr += d; });
  return new Promise((resolve) => child.on('close', (code) => resolve({ code, stdout, stderr })));
}

maybe('nxt-python 3.5.1: files, find, modules, IO maps, motors, sensors, mailboxes, programs, name, device info, raw telegrams', async () => {
  const { child, info } = await startEmulatorCli(['--ideal', '--speed', '20', '--name', 'CONFORM']);
  const exited = new Promise((resolve) => child.on('exit', resolve));
  try {
    expect(info).toMatchObject({ name: 'CONFORM', path: expect.any(String) });
    const { code, stdout, stderr } = await runClient([SCRIPT, info.path]);
    const lines = stdout.trim().split('\n');
    expect(lines.filter((l) => !l.startsWith('ok '))).toEqual([]);
    expect(lines.length).toBeGreaterThanOrEqual(10);
    expect([code, stderr]).toEqual([0, '']);
  } finally {
    child.kill('SIGTERM');
    await exited;
  }
}, 120000);
