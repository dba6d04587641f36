'use strict';
// Running emulators announce their device path in a small registry folder, so `evobot nxt list`
// and connect-by-name find them (a pty is not a port the OS lists).
const fs = require('fs');
const os = require('os');
const path = require('path');

function registryDir() {
  return process.env.EVOBOT_NXT_REGISTRY || path.join(os.tmpdir(), 'evobot-nxt-emulators');
}

let registered = 0; // one process may serve several bricks (`--bricks N`): a file each

function register(entry) {
  fs.mkdirSync(registryDir(), { recursive: true });
  registered += 1;
  const file = path.join(registryDir(), `${process.pid}-${Date.now()}-${registered}.json`);
  fs.writeFileSync(file, JSON.stringify({ ...entry, pid: process.pid }));
  return () => fs.rmSync(file, { force: true });
}

function alive(pid) {
  try {
    process.kill(pid, 0);
    return true;
  } catch (err) {
    return err.code === 'EPERM';
  }
}

/** Emulators still running: [{path, name, pid}]. Entries of dead processes are removed. */
function listRegistered() {
  let files;
  try {
    files = fs.readdirSync(registryDir()).filter((f) => f.endsWith('.json'));
  } catch {
    return [];
  }
  const entries = [];
  for (const f of files) {
    const file = path.join(registryDir(), f);
    try {
      const entry = JSON.parse(fs.readFileSync(file, 'utf8'));
      if (alive(entry.pid) && fs.existsSync(entry.path)) entries.push(entry);
      else fs.rmSync(file, { force: true });
    } catch {
      fs.rmSync(file, { force: true });
    }
  }
  return entries;
}

module.exports = { register, listRegistered, registryDir };
