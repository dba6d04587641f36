'use strict';
// New, Open, Save, Save as, Examples and crash recovery, as the user sees them: dialogs,
// confirmations before losing edits, and clear messages for files that cannot be opened.
const { fileNameFor, parseProjectText, serializeProject } = require('./project-format');
const { exampleTitle, projectFromExample } = require('./examples');

/**
 * @param {{t, has: (key) => boolean, language: () => string}} deps.t, deps.has, deps.language the UI's words
 *   (has: whether a message exists) and language (for dates)
 * @param {(words: () => string) => void} [deps.titleFollowsLanguage] an example opened: its title in the language of the moment
 */
function createFileActions({ host, session, dialogs, t, has, language, toast, snapshot, loadProject, setTitle, arenaNames, blankProject, titleFollowsLanguage = () => {}, pickFile, download }) {
  /** True when there is nothing unsaved, or the user agreed to leave it. */
  async function mayDiscard() {
    if (!session.state.dirty) return true;
    return dialogs.confirm(t('discardTitle'), t('discardText'), t('discardOk'));
  }

  function report(err, title = t('cannotOpen')) {
    if (!err || !err.userFacing) throw err;
    dialogs.tell(title, err.message);
  }

  async function newProject() {
    if (!(await mayDiscard())) return;
    loadProject(blankProject());
    session.replace(snapshot());
  }

  async function openNamed(name) {
    try {
      const project = await session.open(name);
      loadProject(project);
      toast(t('openedMsg', { name }));
    } catch (err) {
      report(err);
    }
  }

  /**
   * A project file from this computer (picked or dropped), not from the projects folder: it opens
   * as a new, unsaved document (Save asks for a name), so no file there is ever written over.
   * `discardAsked`: the Open dialog (where the picker is) already asked about unsaved edits.
   */
  async function openFile(file, { discardAsked = false } = {}) {
    if (!discardAsked && !(await mayDiscard())) return;
    try {
      loadProject(parseProjectText(await file.text(), file.name));
      session.replace(snapshot());
      toast(t('openedMsg', { name: file.name }));
    } catch (err) {
      report(err);
    }
  }

  const FROM_COMPUTER = Symbol('from this computer');

  async function open() {
    if (!(await mayDiscard())) return;
    const [recent, all] = await Promise.all([host.call('projects.recent'), host.call('projects.list')]);
    const name = await dialogs.choose(t('openTitle'), [
      { heading: t('recent'), items: recent.map((n) => ({ label: n.replace(/\.evobot$/, ''), value: n })) },
      { heading: t('allProjects'), items: all.map((f) => ({ label: f.name.replace(/\.evobot$/, ''), detail: new Date(f.modified).toLocaleString(language()), value: f.name })) },
    ], t('noProjects'), [{ label: t('openFromComputer'), value: () => FROM_COMPUTER }]);
    if (name === FROM_COMPUTER) pickFile();
    else if (name) await openNamed(name);
  }

  /** The project as a file for this computer (a download; Electron asks where). */
  function downloadProject(title) {
    download(new Blob([serializeProject(snapshot())], { type: 'application/json' }), fileNameFor(title));
  }

  async function writeAs(name) {
    // Saving again under the open file's own name conflicts only when the file changed meanwhile.
    const conflictText = t(name === session.state.fileName ? 'replaceChanged' : 'replaceExists', { name });
    try {
      await session.saveAs(snapshot(), name);
    } catch (err) {
      if (err.code !== 'conflict') throw err;
      if (!(await dialogs.confirm(t('replaceTitle'), conflictText, t('replaceText')))) return false;
      await session.saveAs(snapshot(), name, { overwrite: true });
    }
    toast(t('savedMsg', { name }));
    return true;
  }

  async function saveAs() {
    const answer = await dialogs.ask(t('saveAsTitle'), t('projectName'), snapshot().title, [{ label: t('downloadProject'), value: 'download' }]);
    if (answer && answer.choice === 'download') {
      if (answer.text) setTitle(answer.text);
      downloadProject(answer.text || snapshot().title);
      return;
    }
    const title = answer;
    if (!title) return;
    setTitle(title);
    try {
      await writeAs(fileNameFor(title));
    } catch (err) {
      report(err, t('saveAsTitle'));
    }
  }

  async function save() {
    if (!session.state.fileName) return saveAs();
    try {
      await session.save(snapshot());
      toast(t('savedMsg', { name: session.state.fileName }));
    } catch (err) {
      if (err.code === 'conflict') {
        // The file changed on disk since it was opened: never overwrite it silently.
        if (await dialogs.confirm(t('replaceTitle'), t('replaceChanged', { name: session.state.fileName }), t('replaceText'))) {
          await session.saveAs(snapshot(), session.state.fileName, { overwrite: true });
          toast(t('savedMsg', { name: session.state.fileName }));
        }
        return;
      }
      report(err, t('save'));
    }
  }

  async function examples() {
    if (!(await mayDiscard())) return;
    const list = await host.call('examples.list');
    const chosen = await dialogs.choose(t('examplesTitle'), [
      { items: list.map((e) => ({ label: exampleTitle(e, t, has), detail: e.file, value: e })) },
    ], t('noExamples'));
    if (!chosen) return;
    try {
      loadProject(projectFromExample(chosen, arenaNames, exampleTitle(chosen, t, has)));
      titleFollowsLanguage(() => exampleTitle(chosen, t, has));
      session.replace(snapshot());
    } catch (err) {
      report(err);
    }
  }

  /** At start: bring back the autosaved work, or begin a fresh document. */
  /** Reopens the autosaved project, if any; resolves whether it did. */
  async function recover() {
    try {
      const recovered = await session.recover();
      if (recovered) {
        loadProject(recovered.project);
        if (recovered.wasDirty) toast(t('recovered'));
        return true;
      }
    } catch (err) {
      report(err);
    }
    session.replace(snapshot());
    return false;
  }

  return { newProject, open, openFile, save, saveAs, examples, recover, openNamed };
}

module.exports = { createFileActions };
