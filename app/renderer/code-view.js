'use strict';
// The program as text beside the blocks: it shows the canonical text of the blocks, and what
// a child types is parsed back (after a short pause) into blocks. A parse error is shown with
// its line and column and leaves the blocks as they were.
const { parse, print } = require('../../lang');

const TYPING_PAUSE_MS = 700;

/**
 * @param {{textarea: HTMLTextAreaElement, status: HTMLElement, t: Function,
 *          onProgram: (ast) => void}} options  onProgram receives a parsed AST
 */
function createCodeView({ textarea, status, t, onProgram }) {
  let timer = null;
  let shownText = '';

  function showStatus(message, isError) {
    status.textContent = message;
    status.classList.toggle('error', isError);
    textarea.classList.toggle('error', isError);
    textarea.setAttribute('aria-invalid', String(isError));
  }

  function applyTyped() {
    timer = null;
    const text = textarea.value;
    if (text === shownText) return;
    let ast;
    try {
      ast = parse(text);
    } catch (err) {
      if (!err.userFacing) throw err;
      showStatus(`${t('textError')}: ${err.message}`, true);
      return;
    }
    shownText = text;
    showStatus(t('textOk'), false);
    onProgram(ast);
  }

  textarea.addEventListener('input', () => {
    clearTimeout(timer);
    timer = setTimeout(applyTyped, TYPING_PAUSE_MS);
  });
  textarea.addEventListener('blur', () => {
    if (timer) {
      clearTimeout(timer);
      applyTyped();
    }
  });

  return {
    /** Shows the blocks' program; skipped while the child is typing so their text is not replaced. */
    showAst(ast) {
      if (timer) return;
      const text = print(ast);
      shownText = text;
      if (textarea.value !== text) textarea.value = text;
      showStatus('', false);
    },
    /** The blocks cannot be read as a program right now (an unfinished block). */
    showProblem(message) {
      status.textContent = message;
      status.classList.add('error');
    },
    get text() { return textarea.value; },
    /** Applies pending typing at once (before a run or a save). */
    flush() {
      if (timer) {
        clearTimeout(timer);
        applyTyped();
      }
    },
    get hasError() { return textarea.getAttribute('aria-invalid') === 'true'; },
  };
}

module.exports = { createCodeView };
