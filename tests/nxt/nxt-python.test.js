'use strict';
// Conformance with an independent client: nxt-python (PyPI, pinned in .ci/run) drives
// `evobot nxt emulate` over a real pty with its whole Brick API and raw telegrams
// (tests/nxt/conformance/brick_api.py prints one `ok`/`FAIL` line per check).
const { spawn } = require('child_process');
const fs = require('fs');
const path = require('path');
const { haveSocat } = require('./support/socat');

const ROOT = path.join(__dirname, '../..');
const PYTHON = process.env.NXT_PYTHON || path.join(ROOT, '.venv-nxt/bin/python');
const SCRIPT = path.join(__dirname, 'conformance/brick_api.py');
const ready = fs.existsSync(PYTHON) && haveSocat();

if (!ready && process.env.CI === 'true') {
  test('nxt-python is installed (CI must run the conformance suite)', () => {
    throw new Error(`no nxt-python at ${PYTHON}: .ci/run creates .venv-nxt and installs it`);
  });
} else if (!ready) {
  // Loud, so a skipped suite is never taken for a passed one.
  console.warn(`\n*** tests/nxt/nxt-python.test.js SKIPPED: no nxt-python venv at ${PYTHON} (or no socat).\n` +
    '*** Create it: python3 -m venv .venv-nxt && .venv-nxt/bin/pip install nxt-python==3.5.1\n');
}

const maybe = ready ? test : test.skip;

function run(command, args, { onLine } = {}) {
  const child = spawn(command, args, { cwd: ROOT, env: process.env });
  let stdout = '';
  let stderr = '';
  child.stdout.on('data', (d) => {
    stdout += d;
    if (onLine) stdout.split('\n').slice(0, -1).forEach(onLine);
  });
  child.stderr.on('data', (d) => { stderr += d; });
  const done = new Promise((resolve) => child.on('close', (code) => resolve({ code, stdout, stderr })));
  return { child, done };
}

maybe('nxt-python 3.5.1: files, find, modules, IO maps, motors, sensors, mailboxes, programs, name, device info, raw telegrams', async () => {
  let info = null;
  const emulator = run(process.execPath, [path.join(ROOT, 'bin/evobot.js'), 'nxt', 'emulate', '--ideal', '--speed', '20', '--name', 'CONFORM', '--json'], {
    onLine: (line) => { if (!info && line.startsWith('{')) info = JSON.parse(line); },
  });
  try {
    for (let i = 0; i < 200 && !info; i++) await new Promise((r) => setTimeout(r, 50));
    expect(info).not.toBeNull();
    const client = run(PYTHON, [SCRIPT, info.path]);
    const { code, stdout, stderr } = await client.done;
    const lines = stdout.trim().split('\n');
    expect(lines.filter((l) => !l.startsWith('ok '))).toEqual([]);
    expect(lines.length).toBeGreaterThanOrEqual(10);
    expect([code, stderr]).toEqual([0, '']);
  } finally {
    emulator.child.kill('SIGTERM');
    await emulator.done;
  }
}, 120000);
