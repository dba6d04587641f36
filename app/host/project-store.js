'use strict';
// The projects folder: project files, the recent-files list and the autosave slot.
// Node only (the host side of both shells). The store never parses projects; it guards the
// files themselves: a save names the content hash it started from, and a file that changed
// (or was damaged) since then is not overwritten unless the user said so. Saves of one file are
// serialised, so two tabs saving at once cannot both pass the check and one lose its edit; the
// recent list is a convenience, so failing to write it never fails a save or an open.
const fs = require('fs/promises');
const path = require('path');
const { HostError } = require('./validate');
const { writeFileAtomic, sweepTempFiles, contentHash, readTextOrNull } = require('./atomic-file');
const { fileProblem } = require('../../lang/file-problem');

const RECENT_FILE = '.evobot-recent.json';
const AUTOSAVE_FILE = '.evobot-autosave.json';
const MAX_RECENT = 10;

/** Runs tasks one after another per key (a file name): each waits for the one before it. */
function createKeyedQueue() {
  const tails = new Map();
  return function serially(key, task) {
    const run = (tails.get(key) || Promise.resolve()).then(task, task);
    const tail = run.catch(() => {});
    tails.set(key, tail);
    tail.then(() => { if (tails.get(key) === tail) tails.delete(key); });
    return run;
  };
}

function createProjectStore(root) {
  const fileOf = (name) => path.join(root, name);
  const serially = createKeyedQueue();
  let swept = false;

  async function ensureRoot() {
    await fs.mkdir(root, { recursive: true });
    if (!swept) {
      swept = true;
      await sweepTempFiles(root); // left by a save that was killed (kill -9, power cut)
    }
  }

  async function list() {
    await ensureRoot();
    const entries = await fs.readdir(root, { withFileTypes: true });
    const files = entries.filter((e) => e.isFile() && e.name.endsWith('.evobot') && !e.name.startsWith('.'));
    const rows = await Promise.all(files.map(async (e) => {
      const stat = await fs.stat(fileOf(e.name));
      return { name: e.name, modified: stat.mtime.toISOString(), size: stat.size };
    }));
    return rows.sort((a, b) => a.name.localeCompare(b.name));
  }

  async function read(name) {
    const text = await readTextOrNull(fileOf(name));
    if (text === null) throw new HostError(`There is no project called '${name}'.`, 'not-found');
    await touchRecent(name);
    return { name, text, hash: contentHash(text) };
  }

  /**
   * @param {string} name
   * @param {string} text
   * @param {string|null} baseHash  hash of the version this save replaces; null for a new file
   * @param {boolean} overwrite  the user confirmed replacing whatever is there
   */
  async function write(name, text, baseHash, overwrite) {
    await ensureRoot();
    // The check and the rename as one step per file: no other save of it can come between.
    await serially(name, async () => {
      const current = await readTextOrNull(fileOf(name));
      if (current !== null && !overwrite && contentHash(current) !== baseHash) {
        throw new HostError(
          baseHash === null
            ? `A project called '${name}' already exists.`
            : `'${name}' was changed outside this window since you opened it.`,
          'conflict');
      }
      try {
        await writeFileAtomic(fileOf(name), text);
      } catch (err) {
        throw new HostError(`'${name}' could not be saved: ${fileProblem(err)}. The file on disk is as it was.`, 'save-failed');
      }
    });
    await touchRecent(name);
    return { name, hash: contentHash(text) };
  }

  async function readRecent() {
    const text = await readTextOrNull(fileOf(RECENT_FILE));
    if (text === null) return [];
    try {
      const names = JSON.parse(text);
      return Array.isArray(names) ? names.filter((n) => typeof n === 'string') : [];
    } catch {
      return []; // a damaged recent list only loses the list
    }
  }

  /** Puts a name first in the recent list; a list that cannot be written (a read-only folder, a full disk) stays as it was. */
  function touchRecent(name) {
    return serially(RECENT_FILE, async () => {
      const names = [name, ...(await readRecent()).filter((n) => n !== name)].slice(0, MAX_RECENT);
      await writeFileAtomic(fileOf(RECENT_FILE), JSON.stringify(names));
    }).catch(() => {});
  }

  async function recent() {
    const names = await readRecent();
    const existing = await Promise.all(names.map(async (n) => (await readTextOrNull(fileOf(n))) !== null));
    return names.filter((_, i) => existing[i]);
  }

  async function saveAutosave(text) {
    await ensureRoot();
    await writeFileAtomic(fileOf(AUTOSAVE_FILE), text);
    return { saved: true };
  }

  async function loadAutosave() {
    const text = await readTextOrNull(fileOf(AUTOSAVE_FILE));
    return { text };
  }

  async function clearAutosave() {
    await fs.rm(fileOf(AUTOSAVE_FILE), { force: true });
    return { cleared: true };
  }

  return { root, list, read, write, recent, saveAutosave, loadAutosave, clearAutosave };
}

module.exports = { createProjectStore };
