'use strict';
// The panel's wiring without a browser: what it sends to the worker, how it shows progress,
// where it puts an error, and that Stop asks the worker to stop. Canvases draw into a recorder.
const { mountTestPanel, setField, shippedGrammarsOnDisk } = require('./panel-fixture');
const { newProject } = require('../../../app/renderer/project-format');

let client;
let panel;
let root;
let $;

beforeEach(() => {
  ({ panel, root, client, $ } = mountTestPanel());
});

test('a goal picks its arena and grammar; Evolve sends the job and shows progress as generations arrive', () => {
  root.querySelector('input[value="reach"]').click();
  expect([...root.querySelectorAll('input[name="ev-arena"]:checked')].map((b) => b.value)).toEqual(['maze1']);
  expect($('ev-grammar').value).toBe('toolbox');
  expect($('ev-grammar-text').value).toMatch(/^<program> ::= <statements>/);
  expect($('ev-goal-tip').hidden).toBe(false);
  root.querySelector('input[value="interesting"]').click();
  expect($('ev-goal-tip').hidden).toBe(true);
  expect([...root.querySelectorAll('input[name="ev-arena"]:checked')].map((b) => b.value)).toEqual(['colour']);
  expect($('ev-grammar').value).toBe('colours-example2');
  $('ev-generations').value = '3';
  $('ev-population').value = '10';
  $('ev-go').click();
  expect(client.started).toHaveLength(1);
  expect(client.started[0]).toMatchObject({ kind: 'evolve', settings: { generations: 3, population: 10, fitness: { kind: 'codelength', arenas: ['colour'] } } });
  expect($('ev-go').disabled).toBe(true);
  expect($('ev-stop').disabled).toBe(false);

  client.handlers.onProgress({ type: 'generation', run: 0, generation: 0, best: 5, mean: 2, elapsed: 1 });
  client.handlers.onProgress({ type: 'generation', run: 0, generation: 1, best: 6.25, mean: 3, elapsed: 2 });
  expect($('ev-progress').value).toBeCloseTo(2 / 4);
  expect($('ev-progress-text').textContent).toBe('Generation 1 of run 1 · best 6.3 · about 2 s left');
  expect(panel.state.history).toHaveLength(2);

  $('ev-stop').click();
  expect(client.stops).toBe(1);
  expect($('ev-progress-text').textContent).toBe('Stopping after this generation…');
});

test('a bad setting is said next to the form and its field marked; nothing is sent', () => {
  root.querySelector('#ev-expert').open = false;
  $('ev-generationGap').value = '1.5';
  $('ev-go').click();
  expect(client.started).toHaveLength(0);
  expect($('ev-form-error').textContent).toBe('generationGap: must be a number in (0, 1], got 1.5');
  expect($('ev-generationGap').getAttribute('aria-invalid')).toBe('true');
  expect(root.querySelector('#ev-expert').open).toBe(true);
});

test('"start from my program" with an empty workspace asks for a program first', () => {
  $('ev-start-mine').checked = true;
  $('ev-go').click();
  expect(client.started).toHaveLength(0);
  expect($('ev-form-error').textContent).toBe('Build a program with blocks first.');
});

test('an error from the worker ends the run and is shown', () => {
  $('ev-go').click();
  client.handlers.onError({ type: 'error', message: 'startPrograms[0]: no derivation', field: 'startPrograms[0]' });
  expect($('ev-go').disabled).toBe(false);
  expect($('ev-stop').disabled).toBe(true);
  expect($('ev-form-error').textContent).toBe('startPrograms[0]: no derivation');
  expect($('ev-start-mine').getAttribute('aria-invalid')).toBe('true');
});

describe('the panel and the project\'s evolution section', () => {
  const checkedArenas = () => [...root.querySelectorAll('input[name="ev-arena"]:checked')].map((b) => b.value);
  const chosen = {
    ...newProject().evolution, mode: 'explore', fitness: 'food', arenas: ['maze2', 'santa-fe'], grammar: 'santa-fe',
    useLocks: true, startFromProgram: true, duration: 3, runs: 2, generations: 12, population: 77, mutation: 0.05,
    maxWraps: 4, steps: 450, seed: 9, workers: 2, samples: 55, exploreAngles: true,
  };

  test('a project\'s settings show in every field, and showing them is not an edit', () => {
    const edits = jest.fn();
    panel.onEvolutionChange(edits);
    panel.showEvolution(chosen);
    expect(root.querySelector('input[name="ev-goal"]:checked').value).toBe('food');
    expect(checkedArenas()).toEqual(['maze2', 'santa-fe']);
    expect($('ev-grammar').value).toBe('santa-fe');
    expect($('ev-grammar-text').value).toBe(shippedGrammarsOnDisk()['santa-fe']);
    expect($('ev-duration').value).toBe('3');
    expect($('ev-duration-label').textContent).toBe('a long time');
    expect(['runs', 'generations', 'population', 'mutation', 'maxWraps', 'steps', 'seed', 'workers'].map((k) => $(`ev-${k}`).value))
      .toEqual(['2', '12', '77', '0.05', '4', '450', '9', '2']);
    expect([$('ev-use-locks').checked, $('ev-start-mine').checked, $('ev-angles').checked, $('ev-samples').value]).toEqual([true, true, true, '55']);
    expect($('ev-mode-explore').getAttribute('aria-selected')).toBe('true');
    expect(root.querySelector('.ev-explore-only').hidden).toBe(false);
    // A change event that changes nothing (e.g. leaving a field as it was) is not an edit either.
    setField($('ev-population'), '77');
    expect(edits).not.toHaveBeenCalled();
    // Switching the language relabels; it does not reset the values.
    panel.relabel();
    expect($('ev-population').value).toBe('77');
  });

  test('a change reports the whole section; a bad value is said, marked, and the last good one kept', () => {
    const edits = jest.fn();
    panel.onEvolutionChange(edits);
    panel.showEvolution(chosen);
    setField($('ev-population'), '64');
    expect(edits).toHaveBeenLastCalledWith({ ...chosen, population: 64 });
    setField($('ev-population'), 'lots');
    expect(edits).toHaveBeenCalledTimes(1);
    expect($('ev-form-error').textContent).toBe("population must be a whole number, got 'lots'");
    expect($('ev-population').getAttribute('aria-invalid')).toBe('true');
    setField($('ev-crossover'), '0.5');
    expect(edits).toHaveBeenLastCalledWith({ ...chosen, population: 64, crossover: 0.5 });
    setField($('ev-population'), '3000000');
    expect($('ev-form-error').textContent).toBe('population must be a whole number from 2 to 1000000, got 3000000');
    setField(root.querySelector('input[name="ev-arena"][value="maze2"]'), false);
    setField(root.querySelector('input[name="ev-arena"][value="santa-fe"]'), false);
    expect($('ev-form-error').textContent).toBe('pick at least one arena');
    expect(edits.mock.calls.at(-1)[0].arenas).toEqual(['santa-fe']);
    $('ev-mode-evolve').click();
    expect(edits.mock.calls.at(-1)[0]).toMatchObject({ mode: 'evolve', population: 64, arenas: ['santa-fe'] });
  });

  test('a goal brings its arena, grammar and values; the slider its size', () => {
    const edits = jest.fn();
    panel.onEvolutionChange(edits);
    panel.showEvolution(chosen);
    root.querySelector('input[value="reach"]').click();
    expect(edits.mock.calls.at(-1)[0]).toMatchObject({ fitness: 'maze', arenas: ['maze1'], grammar: 'toolbox', grammarText: null, steps: 1000, population: 300, useLocks: true });
    setField($('ev-duration'), '0');
    expect(edits.mock.calls.at(-1)[0]).toMatchObject({ duration: 0, generations: 5, population: 20 });
  });

  test('an edited grammar is kept as the teacher\'s own text until another grammar is chosen', () => {
    const edits = jest.fn();
    panel.onEvolutionChange(edits);
    panel.showEvolution({ ...chosen, mode: 'evolve', grammar: 'toolbox' });
    const own = '<program> ::= forward | left 90 <program>\n';
    setField($('ev-grammar-text'), own);
    expect(edits.mock.calls.at(-1)[0]).toMatchObject({ grammar: 'toolbox', grammarText: own });
    panel.showEvolution(edits.mock.calls.at(-1)[0]);
    panel.open(); // the toolbox grammar follows the level, but not over the teacher's text
    expect($('ev-grammar-text').value).toBe(own);
    setField($('ev-grammar'), 'maze');
    expect(edits.mock.calls.at(-1)[0]).toMatchObject({ grammar: 'maze', grammarText: null });
    expect($('ev-grammar-text').value).toBe(shippedGrammarsOnDisk().maze);
  });
});
