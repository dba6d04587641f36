'use strict';
// What a pupil handed in, read from one file of a class's folder: a hand-in file (their name and
// program), a saved project (`.evobot`: its program) or a plain behaviour program. Shared by
// `evobot grade --folder` and the app's class overview. Pure: no DOM, no Node built-ins.
const { validateHandIn, LessonError } = require('./format');
const { describeJsonError } = require('../lang/json-problem');

const stem = (file) => file.replace(/^.*[/\\]/, '').replace(/\.[^.]*$/, '');

/**
 * @param {string} text the file's contents
 * @param {string} file its name (the pupil's name when the file does not say it)
 * @returns {{file, name, programText, handIn: object|null}}
 */
function readSubmission(text, file) {
  const trimmed = text.trimStart();
  if (!trimmed.startsWith('{')) return { file, name: stem(file), programText: text, handIn: null };
  let doc;
  try {
    doc = JSON.parse(text);
  } catch (err) {
    throw new LessonError(file, '', describeJsonError(text, err).text);
  }
  if (doc && doc.format === 'evobot-handin') {
    const handIn = validateHandIn(doc, file);
    return { file, name: handIn.name, programText: handIn.program.text, handIn };
  }
  if (doc && doc.format === 'evobot-project') {
    if (!doc.program || typeof doc.program.text !== 'string') throw new LessonError(file, 'program.text', 'expected the project\'s program as text');
    return { file, name: stem(file), programText: doc.program.text, handIn: null };
  }
  throw new LessonError(file, 'format', `expected a hand-in ("evobot-handin"), a project ("evobot-project") or a program as text, got ${JSON.stringify(doc && doc.format)}`);
}

/** Files of a folder that may be hand-ins, in name order. */
const isSubmissionFile = (name) => /\.(json|evobot|txt)$/i.test(name) && !name.startsWith('.');

module.exports = { readSubmission, isSubmissionFile };
