'use strict';
// Plugs lessons and challenges into the IDE (docs/lessons.md): the Lessons button and its list,
// the welcome screen on a first start, the side panel that checks each Run (and each Play on
// robot), remembered progress, a teacher's lesson or challenge file opened from disk, Hand in,
// Make this a challenge and the class overview.
const { builtInLessons } = require('../../../lessons/builtin');
const { parseAnyDocument, textIn } = require('../../../lessons/format');
const { evaluateChecks, gradeRun } = require('../../../lessons/checks');
const { allowedBlockTypes } = require('../../../lessons/block-words');
const { setLocked, LOCK_MARK } = require('../evolve/locks');
const { createLessonPanel } = require('./panel');
const { createProgress } = require('./progress');
const { projectFromSetting } = require('./setting-project');
const { readPickedFile } = require('../download');
const { blockLabel } = require('./block-label');

/**
 * @param {{Blockly, i18n, dialogs, storage: Storage, editor, button: HTMLElement, container: HTMLElement,
 *   openProject: (project) => Promise<boolean>, challenges: {makeChallenge, classOverview, handIn}}} deps
 *   openProject loads a project in place of the open one (false: the user kept theirs);
 *   challenges: the teacher's and pupil's actions (./challenges.js)
 */
function mountLessons({ Blockly, i18n, dialogs, storage, editor, button, container, openProject, challenges }) {
  const { t } = i18n;
  const doc = container.ownerDocument;
  const lessons = builtInLessons();
  const progress = createProgress(storage);

  const root = doc.createElement('section');
  root.id = 'lesson-panel';
  root.className = 'lesson-panel';
  root.setAttribute('role', 'region');
  root.hidden = true;
  container.prepend(root);

  const fileInput = doc.createElement('input');
  Object.assign(fileInput, { type: 'file', accept: '.json,application/json', hidden: true, id: 'lesson-file' });
  container.append(fileInput);

  const panel = createLessonPanel({
    root, t, language: () => i18n.language, label: (word) => blockLabel(Blockly, word),
    onClose: close,
    onNext: next,
    onHandIn: () => challenges.handIn(panel.view.challenge, panel.view.graded),
  });

  function layoutChanged() {
    editor.resize();
  }

  async function startSetting(setting, title) {
    if (!(await openProject(projectFromSetting(setting, title)))) return false;
    // Blocks a teacher locked (their lock mark is saved with the blocks) cannot be moved or deleted.
    for (const block of editor.workspace.getAllBlocks(false)) if (block.data === LOCK_MARK) setLocked(block, true);
    if (setting.locked) {
      for (const block of editor.workspace.getTopBlocks(false)) {
        // The program block stays movable; what is in it (and every other stack) is locked.
        if (block.type === 'evobot_program') block.getChildren(false).forEach((child) => setLocked(child, true));
        else setLocked(block, true);
      }
    }
    editor.setAllowedBlocks(setting.blocks ? allowedBlockTypes(setting.blocks) : null);
    return true;
  }

  /** The setting a step runs in: its own, or the nearest one before it. */
  const settingOf = (lesson, index) => lesson.steps.slice(0, index + 1).reverse().find((s) => s.start)?.start;

  async function showStep(lesson, index, { resume = false } = {}) {
    const step = lesson.steps[index];
    const setting = resume ? settingOf(lesson, index) : step.start;
    if (setting && !(await startSetting(setting, textIn(lesson.title, i18n.language)))) return;
    progress.at(lesson.id, index);
    panel.showLesson(lesson, index);
    layoutChanged();
  }

  function startLesson(lesson) {
    return showStep(lesson, progress.resumeAt(lesson.id, lesson.steps.length), { resume: true });
  }

  async function startChallenge(challenge) {
    if (!(await startSetting(challenge.start, textIn(challenge.title, i18n.language)))) return;
    panel.showChallenge(challenge);
    layoutChanged();
  }

  function next() {
    const { lesson, index } = panel.view;
    if (index + 1 < lesson.steps.length) {
      showStep(lesson, index + 1);
      return;
    }
    const following = lessons[lessons.findIndex((l) => l.id === lesson.id) + 1];
    if (following) startLesson(following);
    else {
      close();
      dialogs.tell(t('lessons.dialogTitle'), t('lessons.allDone'));
    }
  }

  function close() {
    panel.close();
    editor.setAllowedBlocks(null);
    layoutChanged();
  }

  /** A finished Run or Play on robot: the step's checks, or the challenge's stars. */
  function runFinished(run) {
    const { view } = panel;
    if (!view) return;
    if (view.kind === 'lesson') {
      const outcomes = evaluateChecks(view.lesson.steps[view.index].checks, run);
      if (panel.lessonResult(outcomes)) progress.passed(view.lesson.id, view.index);
    } else {
      panel.challengeResult({ ...gradeRun(view.challenge, run), run });
    }
  }

  async function openFile(file) {
    try {
      const text = await readPickedFile(file);
      const opened = parseAnyDocument(text, file.name);
      if (opened.format === 'evobot-lesson') await showStep(opened, 0);
      else if (opened.format === 'evobot-challenge') await startChallenge(opened);
      else challenges.classOverview([{ name: file.name, text }]);
    } catch (err) {
      if (!err.userFacing) throw err;
      dialogs.tell(t('lessons.cannotOpen'), err.message);
    }
  }
  fileInput.addEventListener('change', () => {
    const [file] = fileInput.files;
    fileInput.value = ''; // picking the same file again opens it again
    if (file) openFile(file);
  });

  async function chooseLesson() {
    const choice = await dialogs.choose(t('lessons.dialogTitle'), [
      {
        items: lessons.map((lesson) => ({
          label: `${progress.isComplete(lesson.id, lesson.steps.length) ? '✓ ' : ''}${textIn(lesson.title, i18n.language)}`,
          detail: `${textIn(lesson.summary, i18n.language)} · ${t('lessons.stepsDone', { done: progress.of(lesson.id).done.length, count: lesson.steps.length })}`,
          value: () => startLesson(lesson),
        })),
      },
      {
        heading: t('lessons.forTeachers'),
        items: [
          { label: t('lessons.openFile'), value: () => fileInput.click() },
          { label: t('lessons.makeChallenge'), value: () => challenges.makeChallenge() },
          { label: t('lessons.classOverview'), value: () => challenges.classOverview([]) },
        ],
      },
    ]);
    if (choice) choice();
  }
  button.addEventListener('click', chooseLesson);

  /** The first start: a welcome that leads into lesson 1. */
  async function welcome() {
    if (progress.welcomed) return;
    progress.markWelcomed();
    const start = await dialogs.open({
      title: t('lessons.welcomeTitle'),
      body: () => dialogs.element('p', { text: t('lessons.welcomeText') }),
      buttons: [
        { label: t('lessons.welcomeExplore'), value: () => false },
        { label: t('lessons.welcomeStart'), primary: true, value: () => true },
      ],
      focus: 'footer .primary',
    });
    if (start) await startLesson(lessons[0]);
  }

  return {
    panel, runFinished, welcome, startLesson, startChallenge, openFile, close, lessons, progress,
    relabel: () => panel.relabel(),
  };
}

module.exports = { mountLessons };
