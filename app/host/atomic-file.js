'use strict';
// Writes that never leave a half-written file behind: write a temp file in the same folder,
// flush it to disk, then rename it over the target (rename is atomic on one file system).
const fs = require('fs/promises');
const path = require('path');
const crypto = require('crypto');

let counter = 0;

async function writeFileAtomic(file, text) {
  const dir = path.dirname(file);
  const tmp = path.join(dir, `.${path.basename(file)}.${process.pid}.${++counter}.tmp`);
  const handle = await fs.open(tmp, 'w');
  try {
    await handle.writeFile(text, 'utf8');
    await handle.sync();
  } finally {
    await handle.close();
  }
  try {
    await fs.rename(tmp, file);
  } catch (err) {
    await fs.rm(tmp, { force: true });
    throw err;
  }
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

module.exports = { writeFileAtomic, contentHash, readTextOrNull };
