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

  /** Blocks locked by a teacher or a lesson (the lock mark is saved with the blocks) cannot be moved or deleted. */
  function relock() {
    for (const block of editor.workspace.getAllBlocks(false)) if (block.data === LOCK_MARK) setLocked(block, true);
  }

  async function startSetting(setting, title) {
    if (!(await openProject(projectFromSetting(setting, title)))) return false;
    relock();
    if (setting.locked) {
      for (const block of editor.workspace.getTopBlocks(false)) {
        // The program block stays movable; what is in it (and every other stack) is locked.
        const locked = block.getDescendants(false).filter((b) => b !== block || block.type !== 'evobot_program');
        locked.forEach((b) => setLocked(b, true));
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
    progress.setOpen(lessons.includes(lesson) ? lesson.id : null); // a teacher's file cannot be reopened by itself
    panel.showLesson(lesson, index);
    layoutChanged();
  }

  /**
   * The app starts again: a built-in lesson that was open opens again at its step, on the
   * restored project when there is one (the child's work), else on the step's starting project.
   */
  async function resume(recovered) {
    const lesson = lessons.find((l) => l.id === progress.open);
    if (!lesson) return;
    const index = progress.resumeAt(lesson.id, lesson.steps.length);
    if (!recovered) {
      await showStep(lesson, index, { resume: true });
      return;
    }
    const setting = settingOf(lesson, index);
    editor.setAllowedBlocks(setting && setting.blocks ? allowedBlockTypes(setting.blocks) : null);
    relock();
    panel.showLesson(lesson, index);
    layoutChanged();
  }

  function startLesson(lesson) {
    return showStep(lesson, progress.resumeAt(lesson.id, lesson.steps.length), { resume: true });
  }

  async function startChallenge(challenge) {
    if (!(await startSetting(challenge.start, textIn(challenge.title, i18n.language)))) return;
    progress.setOpen(null);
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
    progress.setOpen(null);
    editor.setAllowedBlocks(null);
    layoutChanged();
  }

  /** A finished Run or Play on robot: the step's checks, or the challenge's stars. */
  function runFinished(run) {
    const { view } = panel;
    if (!view || !run.program) return; // no panel open, or the blocks are mid-edit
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

  /** The app has started (`recovered`: with the autosaved project): the welcome on a first start, else the lesson left open. */
  async function started(recovered) {
    if (progress.welcomed) {
      await resume(recovered);
      return;
    }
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
    panel, runFinished, started, startLesson, startChallenge, openFile, close, lessons, progress,
    relabel: () => panel.relabel(),
    /** The open lesson's or challenge's title in the language of the moment; null when none is open. */
    openTitle: () => (panel.view ? textIn((panel.view.lesson || panel.view.challenge).title, i18n.language) : null),
  };
}

module.exports = { mountLessons };
