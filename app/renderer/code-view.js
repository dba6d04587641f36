'use strict';
// The program as text beside the blocks: it shows the canonical text of the blocks, and what
// a child types is parsed back (after a short pause) into blocks. A parse error is shown with
// its line and column and leaves the blocks as they were.
const { parse, print } = require('../../lang');

const TYPING_PAUSE_MS = 700;

// At the beginner level a child reads colour names, never NetLogo numbers: these phrases are said
// in the app's own words there (the expert level and the CLI keep lang/error-words.js's).
const BEGINNER_PHRASES = { argumentColour: 'argumentColourByName' };

/**
 * A parse error in the UI language: its place ("line 3, col 5") and its words, the catalogue's
 * parseError_<code> (lang/error-words.js) with every phrase inside it said the same way.
 * @param {string} [level] the toolbox level ('beginner' says colours by name only)
 */
function parseErrorText(err, t, level = 'expert') {
  const where = err.line ? t('parseAt', { line: err.line, col: err.col }) : '';
  if (!err.code) return `${where}${err.detail || err.message}`;
  const key = (code) => (level === 'beginner' && BEGINNER_PHRASES[code]) || `parseError_${code}`;
  const say = ({ code, vars }) => t(key(code), Object.fromEntries(Object.entries(vars)
    .map(([name, value]) => [name, typeof value === 'object' ? say(value) : value])));
  return `${where}${say({ code: err.code, vars: err.vars })}`;
}

/**
 * @param {{textarea: HTMLTextAreaElement, status: HTMLElement, t: Function, level?: () => string,
 *          onProgram: (ast) => void}} options  onProgram receives a parsed AST; level: the toolbox
 *          level, whose words the errors use (relabel after it changes)
 */
function createCodeView({ textarea, status, t, level = () => 'expert', onProgram }) {
  let timer = null;
  let shownText = '';
  // The canonical text of the program last typed, while the blocks show just that program.
  let typedProgram = null;
  // The status as a function of the UI's words, so a language switch rewords it.
  let statusWords = () => '';

  function showStatus(words, isError) {
    statusWords = words;
    status.textContent = words();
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
      showStatus(() => t('textErrorLine', { error: parseErrorText(err, t, level()) }), true);
      return;
    }
    shownText = text;
    typedProgram = print(ast);
    showStatus(() => t('textOk'), false);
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
      // The blocks re-reporting the program just typed (Blockly's own change events after the
      // load) leave the child's text and "the blocks and the text agree" standing.
      if (text === typedProgram) return;
      typedProgram = null;
      shownText = text;
      if (textarea.value !== text) textarea.value = text;
      showStatus(() => '', false);
    },
    /** The blocks cannot be read as a program right now (an unfinished block). */
    showProblem(message) {
      statusWords = () => message;
      status.textContent = message;
      status.classList.add('error');
    },
    /** Rewords the status line after a language or level switch. */
    relabel() {
      status.textContent = statusWords();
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

module.exports = { createCodeView, parseErrorText };
