'use strict';
// The open project as a document: which file it came from (and the content hash it had, so
// a save never silently replaces a file that changed or was damaged), whether it has unsaved
// edits, and the autosave slot that brings it all back after a crash. Talks only to the host API.
const { serializeProject, parseProjectText, ProjectError } = require('./project-format');

const AUTOSAVE_FORMAT = 'evobot-autosave';
const AUTOSAVE_DELAY_MS = 800;

/**
 * @param {{host: {call: Function}, onState?: (state) => void, timers?: {set: Function, clear: Function}}} deps
 */
const BROWSER_TIMERS = { set: (fn, ms) => setTimeout(fn, ms), clear: (id) => clearTimeout(id) };

function createProjectSession({ host, onState = () => {}, timers = BROWSER_TIMERS }) {
  let fileName = null;
  let hash = null;
  let dirty = false;
  let autosaved = false;
  let pendingProject = null;
  let timer = null;
  let writing = Promise.resolve();

  const state = () => ({ fileName, dirty, autosaved });
  const changed = () => onState(state());

  function autosaveText(project) {
    return JSON.stringify({ format: AUTOSAVE_FORMAT, version: 1, fileName, hash, dirty, project });
  }

  function writeAutosave() {
    timer = null;
    const project = pendingProject;
    if (!project) return writing;
    pendingProject = null;
    writing = writing
      .then(() => host.call('autosave.save', { text: autosaveText(project) }))
      .then(() => { autosaved = true; changed(); }, () => { autosaved = false; changed(); });
    return writing;
  }

  function scheduleAutosave(project) {
    pendingProject = project;
    if (timer) timers.clear(timer);
    timer = timers.set(writeAutosave, AUTOSAVE_DELAY_MS);
  }

  async function writeFile(project, name, baseHash, overwrite) {
    const reply = await host.call('projects.write', {
      name, text: serializeProject(project), baseHash, ...(overwrite ? { overwrite: true } : {}),
    });
    fileName = reply.name;
    hash = reply.hash;
    dirty = false;
    scheduleAutosave(project);
    changed();
    return reply;
  }

  return {
    get state() { return state(); },
    /** The project changed in the editor. */
    edited(project) {
      dirty = true;
      autosaved = false;
      scheduleAutosave(project);
      changed();
    },
    /** Writes any pending autosave now (tests, and before leaving). */
    flushAutosave() {
      if (timer) {
        timers.clear(timer);
        return writeAutosave();
      }
      return writing;
    },
    /** Saves to the current file; rejects with code 'no-file' when there is none yet. */
    save(project) {
      if (!fileName) return Promise.reject(Object.assign(new Error('no file yet'), { code: 'no-file' }));
      return writeFile(project, fileName, hash, false);
    },
    /** Saves under a new name; rejects with code 'conflict' when that file exists, unless overwrite. */
    saveAs(project, name, { overwrite = false } = {}) {
      return writeFile(project, name, fileName === name ? hash : null, overwrite);
    },
    /** Reads a project file; a damaged or newer one rejects with a ProjectError and changes nothing. */
    async open(name) {
      const reply = await host.call('projects.read', { name });
      const project = parseProjectText(reply.text, name);
      fileName = name;
      hash = reply.hash;
      dirty = false;
      scheduleAutosave(project);
      changed();
      return project;
    },
    /** A new, unsaved document (a blank project or an example). */
    replace(project) {
      fileName = null;
      hash = null;
      dirty = false;
      scheduleAutosave(project);
      changed();
    },
    /**
     * The project the autosave slot holds, with its file binding restored, or null when there
     * is none. A damaged slot rejects with a ProjectError (the slot is kept for inspection).
     */
    async recover() {
      const { text } = await host.call('autosave.load', {});
      if (text === null) return null;
      let data;
      try {
        data = JSON.parse(text);
      } catch {
        throw new ProjectError('The autosaved work could not be read (the autosave file is damaged).');
      }
      if (!data || data.format !== AUTOSAVE_FORMAT) throw new ProjectError('The autosave file is not one this app wrote.');
      const project = parseProjectText(JSON.stringify(data.project), 'autosaved work');
      fileName = typeof data.fileName === 'string' ? data.fileName : null;
      hash = typeof data.hash === 'string' ? data.hash : null;
      dirty = Boolean(data.dirty);
      autosaved = true;
      changed();
      return { project, wasDirty: dirty };
    },
  };
}

module.exports = { createProjectSession, AUTOSAVE_DELAY_MS };
