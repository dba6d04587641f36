'use strict';
// What a child has done in the lessons, remembered in the browser (localStorage) like the other
// preferences: which steps of which lesson passed, where they were, which lesson was open, and
// whether the welcome screen has been shown. A damaged entry counts as no progress.
const PROGRESS_KEY = 'evobot.lessons';

function load(storage) {
  try {
    const saved = JSON.parse(storage.getItem(PROGRESS_KEY) || '{}');
    if (saved && typeof saved === 'object' && !Array.isArray(saved)) {
      return {
        welcomed: saved.welcomed === true,
        open: typeof saved.open === 'string' ? saved.open : null,
        lessons: saved.lessons && typeof saved.lessons === 'object' ? saved.lessons : {},
      };
    }
  } catch {
    // fall through: no progress
  }
  return { welcomed: false, open: null, lessons: {} };
}

/** @param {Storage} storage */
function createProgress(storage) {
  let state = load(storage);
  const save = () => storage.setItem(PROGRESS_KEY, JSON.stringify(state));
  const entry = (id) => {
    const e = state.lessons[id];
    return { done: Array.isArray(e && e.done) ? e.done.filter(Number.isInteger) : [], at: Number.isInteger(e && e.at) ? e.at : 0 };
  };
  return {
    get welcomed() { return state.welcomed; },
    markWelcomed() {
      state = { ...state, welcomed: true };
      save();
    },
    /** The id of the lesson whose panel was open when the app was left (null: none). */
    get open() { return state.open; },
    setOpen(id) {
      state = { ...state, open: id };
      save();
    },
    /** {done: step indexes passed, at: the step last open} */
    of: entry,
    /** The step to resume at: the one last open, or the first not passed. */
    resumeAt(id, stepCount) {
      const { done, at } = entry(id);
      if (at < stepCount && !done.includes(at)) return at;
      const open = [...Array(stepCount).keys()].find((i) => !done.includes(i));
      return open === undefined ? Math.min(at, stepCount - 1) : open;
    },
    isComplete: (id, stepCount) => entry(id).done.length >= stepCount,
    at(id, step) {
      state = { ...state, lessons: { ...state.lessons, [id]: { ...entry(id), at: step } } };
      save();
    },
    passed(id, step) {
      const e = entry(id);
      if (e.done.includes(step)) return;
      state = { ...state, lessons: { ...state.lessons, [id]: { ...e, done: [...e.done, step].sort((a, b) => a - b) } } };
      save();
    },
  };
}

module.exports = { createProgress, PROGRESS_KEY };
