'use strict';
// Writes that never leave a half-written file behind: write a temp file in the same folder,
// flush it to disk, then rename it over the target (rename is atomic on one file system).
// A write that fails removes its temp file (it may hold all the space that was left), and temp
// files left by a process that was killed mid-write are swept when the folder is next opened.
const fs = require('fs/promises');
const path = require('path');
const crypto = require('crypto');

let counter = 0;
const TEMP_NAME = /^\..+\.(\d+)\.\d+\.tmp$/;

async function writeFileAtomic(file, text) {
  const dir = path.dirname(file);
  const tmp = path.join(dir, `.${path.basename(file)}.${process.pid}.${++counter}.tmp`);
  try {
    const handle = await fs.open(tmp, 'w');
    try {
      await handle.writeFile(text, 'utf8');
      await handle.sync();
    } finally {
      await handle.close();
    }
    await fs.rename(tmp, file);
  } catch (err) {
    await fs.rm(tmp, { force: true }).catch(() => {});
    throw err;
  }
}

function processAlive(pid) {
  if (pid === process.pid) return true;
  try {
    process.kill(pid, 0);
    return true;
  } catch (err) {
    return err.code === 'EPERM'; // alive, someone else's
  }
}

/** Removes temp files in `dir` whose writing process is gone; returns their names. */
async function sweepTempFiles(dir) {
  let names;
  try {
    names = await fs.readdir(dir);
  } catch {
    return [];
  }
  const orphans = names.filter((name) => {
    const m = TEMP_NAME.exec(name);
    return m && !processAlive(Number(m[1]));
  });
  await Promise.all(orphans.map((name) => fs.rm(path.join(dir, name), { force: true }).catch(() => {})));
  return orphans;
}

function contentHash(text) {
  return crypto.createHash('sha1').update(text, 'utf8').digest('hex');
}

/** The file's text, or null when it does not exist. */
async function readTextOrNull(file) {
  try {
    return await fs.readFile(file, 'utf8');
  } catch (err) {
    if (err.code === 'ENOENT') return null;
    throw err;
  }
}

module.exports = { writeFileAtomic, sweepTempFiles, contentHash, readTextOrNull };
