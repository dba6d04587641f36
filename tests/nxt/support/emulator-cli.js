'use strict';
// `evobot nxt emulate --json` as a person starts it: resolves with the child and the first JSON
// line it prints (the brick's name and pty path); rejects, with what it said, if it exits first.
const path = require('path');
const { spawn } = require('child_process');

const ROOT = path.join(__dirname, '..', '..', '..');
const EVOBOT = path.join(ROOT, 'bin', 'evobot.js');

function startEmulatorCli(args) {
  // env passed on purpose: under jest, variables a test sets (EVOBOT_NXT_REGISTRY) live only in
  // its own process.env object, which spawn's default environment does not see.
  const child = spawn(process.execPath, [EVOBOT, 'nxt', 'emulate', '--json', ...args], { cwd: ROOT, env: process.env });
  return new Promise((resolve, reject) => {
    let out = '';
    child.stdout.on('data', (d) => {
      out += d;
      if (out.includes('\n')) resolve({ child, info: JSON.parse(out.split('\n')[0]) });
    });
    child.stderr.on('data', (d) => { out += d; });
    child.on('exit', (code) => reject(new Error(`nxt emulate exited (${code}):\n${out}`)));
  });
}

module.exports = { startEmulatorCli };
