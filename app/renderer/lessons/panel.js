'use strict';
// The lesson side panel over the top of the blocks column: the step's text, its animated hint
// (which block to drag where) or picture, the checks with a mark each after a Run, the verdict,
// the hint after two failed tries, and Next. A challenge shows its goal, the stars to win and
// Hand in in the same place. Built from DOM nodes (texts from files are set as text, never HTML).
const { textIn } = require('../../../lessons/format');
const { checkText } = require('./check-words');

const HINT_AFTER_FAILURES = 2;

function el(doc, tag, props = {}, children = []) {
  const node = doc.createElement(tag);
  for (const [key, value] of Object.entries(props)) {
    if (key === 'text') node.textContent = value;
    else if (key === 'className') node.className = value;
    else if (key === 'hidden') node.hidden = value;
    else if (key.startsWith('on')) node.addEventListener(key.slice(2), value);
    else node.setAttribute(key, value);
  }
  node.append(...children);
  return node;
}

/**
 * @param {{root: HTMLElement, t, language: () => string, label: (word) => string, onClose, onNext, onHandIn}} deps
 *   label: a block word as the block says it on screen (./block-label.js)
 */
function createLessonPanel({ root, t, language, label, onClose, onNext, onHandIn }) {
  const doc = root.ownerDocument;
  // What is shown: {kind: 'lesson', lesson, index, outcomes, failures, passed} or {kind: 'challenge', challenge, graded}.
  let view = null;

  const checkList = (checks, outcomes) => el(doc, 'ul', { className: 'ls-checks', 'aria-label': t('lessons.checksName') }, checks.map((check, i) => {
    const outcome = outcomes && outcomes[i];
    const mark = outcome ? (outcome.passed ? '✓' : '✗') : '○';
    const state = outcome ? t(outcome.passed ? 'lessons.checkPassed' : 'lessons.checkFailed') : '';
    return el(doc, 'li', { className: outcome ? (outcome.passed ? 'ls-pass' : 'ls-fail') : '', 'data-kind': check.kind }, [
      el(doc, 'span', { className: 'ls-mark', 'aria-hidden': 'true', text: mark }),
      el(doc, 'span', { text: checkText(check, t, language(), label) }),
      ...(state ? [el(doc, 'span', { className: 'visually-hidden', text: ` (${state})` })] : []),
    ]);
  }));

  /** The animated hint: a chip with the block's word gliding onto the place it goes. */
  function showHint(show) {
    const block = label(show.block);
    const into = show.into ? t('lessons.showInto', { block, into: label(show.into) }) : t('lessons.showIntoProgram', { block });
    return el(doc, 'div', { className: 'ls-show', role: 'img', 'aria-label': into }, [
      el(doc, 'span', { className: 'ls-chip ls-moving', 'aria-hidden': 'true', text: block }),
      el(doc, 'span', { className: 'ls-chip ls-target', 'aria-hidden': 'true', text: show.into ? label(show.into) : '▶' }),
    ]);
  }

  function lessonBody() {
    const { lesson, index, outcomes, failures, passed } = view;
    const step = lesson.steps[index];
    const lang = language();
    const last = index === lesson.steps.length - 1;
    const verdict = outcomes ? t(passed ? 'lessons.passed' : 'lessons.notYet') : t('lessons.pressRun');
    return [
      el(doc, 'header', { className: 'ls-head' }, [
        el(doc, 'strong', { id: 'ls-title', text: textIn(lesson.title, lang) }),
        el(doc, 'span', { id: 'ls-step', className: 'small', text: t('lessons.stepOf', { n: index + 1, count: lesson.steps.length }) }),
        el(doc, 'button', { type: 'button', id: 'ls-close', className: 'ls-close', 'aria-label': t('lessons.close'), title: t('lessons.close'), text: '×', onclick: onClose }),
      ]),
      ...(step.title ? [el(doc, 'h3', { id: 'ls-step-title', text: textIn(step.title, lang) })] : []),
      el(doc, 'p', { id: 'ls-text', text: textIn(step.text, lang) }),
      ...(step.show ? [showHint(step.show)] : []),
      ...(step.picture ? [el(doc, 'img', { className: 'ls-picture', src: step.picture, alt: '' })] : []),
      // The hint goes above the checks, so a short panel still shows it without scrolling.
      ...(step.hint && failures >= HINT_AFTER_FAILURES ? [el(doc, 'p', { className: 'ls-hint' }, [
        el(doc, 'strong', { text: `${t('lessons.showHint')}: ` }), el(doc, 'span', { id: 'ls-hint', text: textIn(step.hint, lang) })])] : []),
      checkList(step.checks, outcomes),
      el(doc, 'footer', { className: 'ls-foot' }, [
        el(doc, 'p', { id: 'ls-message', className: `ls-message${passed ? ' ls-done' : ''}`, role: 'status', text: passed && last ? `${verdict} ${t('lessons.lessonDone', { title: textIn(lesson.title, lang) })}` : verdict }),
        el(doc, 'button', { type: 'button', id: 'ls-next', className: 'primary', hidden: !passed, text: t(last ? 'lessons.nextLesson' : 'lessons.next'), onclick: onNext }),
      ]),
    ];
  }

  function challengeBody() {
    const { challenge, graded } = view;
    const lang = language();
    const group = (label, checks, outcomes) => (checks.length ? [el(doc, 'h4', { text: label }), checkList(checks, outcomes)] : []);
    const o = graded && graded.outcomes;
    return [
      el(doc, 'header', { className: 'ls-head' }, [
        el(doc, 'strong', { id: 'ls-title', text: `${t('lessons.challenge')}: ${textIn(challenge.title, lang)}` }),
        el(doc, 'button', { type: 'button', id: 'ls-close', className: 'ls-close', 'aria-label': t('lessons.close'), title: t('lessons.close'), text: '×', onclick: onClose }),
      ]),
      el(doc, 'p', { id: 'ls-text', text: textIn(challenge.goal, lang) }),
      el(doc, 'div', { className: 'ls-stars', 'aria-label': t('lessons.starsToWin'), role: 'group' }, [
        ...group(t('lessons.starsPass'), o ? o.success.map((x) => x.check) : challengeSuccess(challenge), o && o.success),
        ...group(t('lessons.starsTwo'), challenge.stars.two, o && o.two),
        ...group(t('lessons.starsThree'), challenge.stars.three, o && o.three),
      ]),
      el(doc, 'footer', { className: 'ls-foot' }, [
        el(doc, 'p', { id: 'ls-message', className: 'ls-message', role: 'status', text: graded ? `${t('lessons.youGot', { stars: graded.stars })} ${'★'.repeat(graded.stars)}${'☆'.repeat(3 - graded.stars)}` : t('lessons.pressRun') }),
        el(doc, 'button', { type: 'button', id: 'ls-hand-in', className: 'primary', text: t('lessons.handIn'), onclick: onHandIn }),
      ]),
    ];
  }

  function render() {
    root.hidden = !view;
    if (!view) return;
    root.setAttribute('aria-label', view.kind === 'lesson' ? t('lessons.region') : t('lessons.challenge'));
    root.replaceChildren(...(view.kind === 'lesson' ? lessonBody() : challengeBody()));
  }

  return {
    get view() { return view; },
    showLesson(lesson, index) {
      view = { kind: 'lesson', lesson, index, outcomes: null, failures: 0, passed: false };
      render();
    },
    /** A Run's outcomes for the step on show; returns whether the step passed now. */
    lessonResult(outcomes) {
      const passed = outcomes.every((o) => o.passed);
      view = { ...view, outcomes, passed: view.passed || passed, failures: passed ? view.failures : view.failures + 1 };
      render();
      return passed;
    },
    showChallenge(challenge) {
      view = { kind: 'challenge', challenge, graded: null };
      render();
    },
    challengeResult(graded) {
      view = { ...view, graded };
      render();
    },
    close() {
      view = null;
      render();
    },
    relabel: render,
  };
}

/** The success checks a pupil sees before the first Run (the allowed-blocks rule first, as graded). */
function challengeSuccess(challenge) {
  return challenge.start.blocks ? [{ kind: 'onlyBlocks', blocks: challenge.start.blocks }, ...challenge.success] : challenge.success;
}

module.exports = { createLessonPanel, HINT_AFTER_FAILURES };
