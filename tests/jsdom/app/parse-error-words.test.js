'use strict';
// Every error the tokenizer and parser can raise has a code (lang/error-words.js), and the text
// view says it in the child's language: a program per code raises it, the code's English words
// are the CLI's message, and German and French have words for it (no English left, no {slot}).
const { parse, parseTokens } = require('../../../lang');
const { tokenize } = require('../../../lang/tokenizer');
const { MESSAGES, sayPhrase } = require('../../../lang/error-words');
const { CATALOGUES, createI18n } = require('../../../app/renderer/i18n');
const { parseErrorText } = require('../../../app/renderer/code-view');

const nested = (depth) => `left ${'('.repeat(depth)}1${')'.repeat(depth)}`;
// One program for each way a child's text can be wrong.
const SAMPLES = [
  nested(205), 'repeat 3 forward', 'repeat 3 [ forward', 'to _0\nend', 'set _0 1',
  'to forward\nend', 'to if\nend', 'to bumped?\nend', 'to green\nend', 'to colour-ahead-green?\nend',
  'to a\nend\nto a\nend', 'to a :x :x\nend', 'end', ']', 'to a\n]', '5', 'forward 5', 'left 90 5',
  'to a\nend\na 5', 'to b :x\nend\nb 1 2', 'to c :x :y\nend\nc 1 2 3', ':x', 'bumped?', 'green',
  'qqqqzzz', 'forwrd', 'true', 'to a :x\nend\na', 'set :x 1', 'set forward 1',
  'forward @', 'left 9x', 'left 1e999', 'left :5', 'to 5\nend',
  'to a forward', 'forward )', 'if colour-ahead? [ forward ]', 'wait', 'if [ forward ]', 'repeat [ forward ]',
  'while [ bumped? forward ]', 'set 5', 'set x', 'if not [ forward ]', 'left (5',
];
// Guards the text cannot reach (the tokenizer or an earlier check stops it first), or words
// that name what was expected for the CLI only; still in every language, as every code is.
const GUARDS = ['argumentDegrees', 'commandGivesNoValue', 'procedureGivesNoValue', 'procedureInBlock', 'whatValue', 'whatValueStart'];

function errorOf(text) {
  try {
    parse(text);
  } catch (err) {
    return err;
  }
  throw new Error(`no error for ${JSON.stringify(text)}`);
}

/** Every code in an error's phrase tree. */
function codesOf({ code, vars }) {
  return [code, ...Object.values(vars).filter((v) => v && typeof v === 'object').flatMap(codesOf)];
}

const errors = SAMPLES.map(errorOf);
// A program that parses but calls itself for ever fails when it runs, in the simulator's worker.
const { handleSimMessage } = require('../../../app/renderer/sim-service');
const { SimError } = require('../../../app/renderer/sim-channel');
const endless = handleSimMessage({ type: 'run', id: 1, program: parse('to spin\nspin\nend\nspin'), arena: 'maze1', steps: 5 });
errors.push(new SimError(endless));
// The evolver parses token lists it assembles itself: a number token the text could not spell.
const [infinite] = tokenize('left 5', 'x').filter((t) => t.type === 'number');
errors.push((() => {
  try {
    parseTokens([...tokenize('left', 'x').slice(0, -1), { ...infinite, text: '1e999', value: Infinity }, tokenize('', 'x')[0]]);
  } catch (err) { return err; }
  throw new Error('no error for an infinite number token');
})());

test('each error has a code whose English words are its message', () => {
  expect(errors.find((e) => e instanceof SimError)).toMatchObject({ code: 'callTooDeep', line: 2, col: 1 });
  for (const err of errors) {
    expect(err.userFacing).toBe(true);
    expect([err.detail, MESSAGES[err.code] !== undefined]).toEqual([err.detail, true]);
    expect(sayPhrase({ code: err.code, vars: err.vars })).toBe(err.detail);
  }
});

test('the samples reach every code of the table (bar the guards), so none is dead or untested', () => {
  const reached = new Set(errors.flatMap(codesOf));
  expect(Object.keys(MESSAGES).filter((code) => !reached.has(code)).sort()).toEqual([...GUARDS].sort());
});

test.each(['de', 'fr'])('in %s every code has its own words, and every error reads with no English and no empty slot', (language) => {
  for (const code of Object.keys(MESSAGES)) expect([code, typeof CATALOGUES[language][`parseError_${code}`]]).toEqual([code, 'string']);
  const t = createI18n(language).t;
  const english = createI18n('en').t;
  for (const err of errors) {
    const text = parseErrorText(err, t);
    expect(text).not.toMatch(/\{\w+\}/);
    expect(text).not.toBe(parseErrorText(err, english));
  }
  expect(parseErrorText(errorOf('repeat 3 [ forward'), t)).toBe(language === 'de'
    ? 'Zeile 1, Spalte 19: erwartet: ein „]“ zur „[“ in Zeile 1, Spalte 10, gefunden: das Ende des Programms'
    : 'ligne 1, col. 19 : attendu : un « ] » pour fermer le « [ » de la ligne 1, col. 10, trouvé : la fin du programme');
});

test('in English the text view says what the CLI says', () => {
  const t = createI18n('en').t;
  for (const err of errors) expect(parseErrorText(err, t)).toBe(`line ${err.line}, col ${err.col}: ${err.detail}`);
});

test.each(['en', 'de', 'fr'])('in %s the beginner level names colours without NetLogo numbers; the expert level keeps them', (language) => {
  const t = createI18n(language).t;
  const err = errorOf('if colour-ahead? [ forward ]');
  const beginner = parseErrorText(err, t, 'beginner').slice(t('parseAt', { line: err.line, col: err.col }).length);
  expect(beginner).toContain(t('argumentColourByName'));
  expect(beginner).not.toMatch(/\d|NetLogo/);
  expect(parseErrorText(err, t, 'expert')).toMatch(/NetLogo.*55/);
  expect(parseErrorText(err, t)).toBe(parseErrorText(err, t, 'expert')); // the CLI's words unless asked
});
