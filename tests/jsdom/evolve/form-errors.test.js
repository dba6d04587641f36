'use strict';
// The evolve form's messages next to a field: settings.js picks the word, words.js says it in
// the UI language and names the field by its label (a project file's errors stay English).
const { defaultSettings, buildJob, readEvolutionForm, defaultEvolution, EXPERT_FIELDS, FieldError } = require('../../../app/renderer/evolve/settings');
const { createEvolveWords, formErrorText, WORDS } = require('../../../app/renderer/evolve/words');
const shipped = { maze: require('fs').readFileSync(require('path').join(__dirname, '../../../grammars/maze.bnf'), 'utf8') };

const job = (over = {}) => ({ goal: 'reach', arenas: ['maze1'], grammarText: shipped.maze, values: defaultSettings('reach', 0), ...over });
const thrownBy = (fn) => {
  try {
    fn();
  } catch (err) {
    expect(err).toBeInstanceOf(FieldError);
    return err;
  }
  throw new Error('expected a FieldError');
};
const typed = (values = {}, over = {}) => {
  const start = defaultEvolution('food', 2);
  return {
    mode: 'evolve', goal: 'food', arenas: ['santa-fe'], grammar: 'santa-fe', grammarText: null, useLocks: false,
    startFromProgram: false, duration: '2', samples: '200', exploreAngles: false,
    values: { ...Object.fromEntries(Object.keys(EXPERT_FIELDS).map((key) => [key, String(start[key])])), ...values }, ...over,
  };
};
const inLanguage = (language) => ({ formError: (err) => formErrorText(err, createEvolveWords({ language }).t) });

test('a word typed where a number goes is said in German and French, naming the field by its label', () => {
  const err = thrownBy(() => buildJob(job({ values: { ...defaultSettings('reach'), population: 'lots' } })));
  expect(err.message).toBe("population must be a whole number, got 'lots'"); // English, as before
  expect(inLanguage('de').formError(err)).toBe('Population: Gib eine ganze Zahl ein (nicht „lots“).');
  expect(inLanguage('fr').formError(err)).toBe('Population : tape un nombre entier (pas « lots »).');
  expect(inLanguage('en').formError(err)).toBe('Population: type a whole number (not “lots”).');
  const gap = readEvolutionForm(typed({ generationGap: 'half' })).error;
  expect(inLanguage('de').formError(gap)).toBe(`${WORDS.de.evExpertGenerationGap}: Gib eine Zahl ein (nicht „half“).`);
});

test('no arena, and values out of range, in the form\'s words', () => {
  expect(inLanguage('de').formError(thrownBy(() => buildJob(job({ arenas: [] }))))).toBe('Wähle mindestens eine Arena.');
  expect(inLanguage('fr').formError(readEvolutionForm(typed({}, { arenas: [] })).error)).toBe('Choisis au moins une arène.');
  const mutation = readEvolutionForm(typed({ mutation: '2' })).error;
  expect(mutation.message).toBe('mutation must be a number from 0 to 1, got 2');
  expect(inLanguage('fr').formError(mutation)).toBe('Mutation : tape un nombre de 0 à 1 (pas 2).');
  const workers = thrownBy(() => buildJob(job({ values: { ...defaultSettings('reach'), workers: '99' } })));
  expect(inLanguage('de').formError(workers)).toBe(`${WORDS.de.evExpertWorkers}: Gib eine ganze Zahl von 0 bis 8 ein (nicht 99).`);
  const samples = thrownBy(() => buildJob(job({ mode: 'explore', samples: '0' })));
  expect(inLanguage('de').formError(samples)).toBe('Wie viele Programme: Gib eine ganze Zahl von 1 bis 100000 ein (nicht 0).');
  const gap = readEvolutionForm(typed({ generationGap: '0' })).error;
  expect(inLanguage('en').formError(gap)).toBe('Generation gap: type a number above 0, up to 1 (not 0).');
});

test('every word a FieldError names exists in each language; one the form has no word for stays as settings.js said it', () => {
  const errors = [
    thrownBy(() => buildJob(job({ goal: 'dance' }))),
    thrownBy(() => buildJob(job({ arenas: [] }))),
    thrownBy(() => buildJob(job({ values: { ...defaultSettings('reach'), crossover: 'x' } }))),
    readEvolutionForm(typed({ runs: '0' })).error,
  ];
  for (const err of errors) for (const language of ['en', 'de', 'fr']) expect([err.word.key, WORDS[language]]).toHaveProperty([1, err.word.key]);
  // The grammar's parse error comes from the evolver, in its own (English) terms.
  const grammar = thrownBy(() => buildJob(job({ grammarText: '<b> ::=' })));
  expect(grammar.word).toBeNull();
  expect(inLanguage('de').formError(grammar)).toBe(grammar.message);
});
