'use strict';
// The panel's wiring without a browser: what it sends to the worker, how it shows progress,
// where it puts an error, and that Stop asks the worker to stop. Canvases draw into a recorder.
const { mountTestPanel, setField, shippedGrammarsOnDisk } = require('./panel-fixture');
const { newProject } = require('../../../app/renderer/project-format');
const { print } = require('../../../lang');

let client;
let panel;
let root;
let $;
let frame;

beforeEach(() => {
  ({ panel, root, client, $, frame } = mountTestPanel());
});

test('a goal picks its arena and grammar; Evolve sends the job and shows progress as generations arrive', () => {
  root.querySelector('input[value="reach"]').click();
  expect([...root.querySelectorAll('input[name="ev-arena"]:checked')].map((b) => b.value)).toEqual(['maze2']);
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
  // The first generation shows at once; the next ones of the same display frame are drawn together at the next.
  expect($('ev-progress').value).toBeCloseTo(1 / 4);
  expect(panel.state.history).toHaveLength(2);
  frame();
  expect($('ev-progress').value).toBeCloseTo(2 / 4);
  expect($('ev-progress-text').textContent).toBe('Generation 1 of run 1 · about 2 s left'); // a beginner sees no bare score
  frame();
  client.handlers.onProgress({ type: 'generation', run: 0, generation: 2, best: 7, mean: 3, elapsed: 3 });
  expect($('ev-progress').value).toBeCloseTo(3 / 4); // a frame without progress: the next one shows at once

  $('ev-stop').click();
  expect(client.stops).toBe(1);
  expect($('ev-progress-text').textContent).toBe('Stopping after this generation…');
});

test('the best so far is watched to its end before the worker is asked for the next', () => {
  $('ev-go').click();
  const steps = 45;
  const frames = Array.from({ length: steps }, (_, i) => ({ step: i + 1, x: 50, y: 50, heading: 0, action: 'forward' }));
  const result = { steps, maxSteps: steps, path: [[50, 50, 0], ...frames.map((f) => [f.x, f.y, f.heading])], visits: { width: 1, height: 1, counts: [steps] }, fitness: { codelength: 1, maze: 0 } };
  client.handlers.onBest({ type: 'best', phenotype: 'forward', fitness: 1, episode: { frames, result } });
  frame();
  expect(client.shown).toBe(0); // 20 of its 45 frames shown
  frame();
  frame();
  expect(client.shown).toBe(1);
  frame();
  expect(client.shown).toBe(1);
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

test('the form says its messages in the panel\'s language, naming the field by its label', () => {
  ({ panel, root, client, $ } = mountTestPanel({ language: 'de' }));
  setField($('ev-population'), 'viele');
  expect($('ev-form-error').textContent).toBe('Population: Gib eine ganze Zahl ein (nicht „viele“).');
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

test('opening another project while a search runs stops it, and its results never land in the new project', async () => {
  const edits = jest.fn();
  panel.onEvolutionChange(edits);
  $('ev-go').click();
  const abandoned = client.handlers;
  const opened = newProject().evolution;
  await panel.showEvolution({ ...opened, population: 77 });
  expect(client.stops).toBe(1);
  expect($('ev-stop').disabled).toBe(true);
  expect($('ev-go').disabled).toBe(true); // until the worker has really stopped
  abandoned.onProgress({ type: 'generation', run: 0, generation: 4, best: 9, mean: 1, elapsed: 1 });
  expect(panel.state.history).toHaveLength(0);
  abandoned.onDone({ type: 'done', result: { history: [], cancelled: true }, gallery: { top: [], bottom: [] } });
  expect(edits).not.toHaveBeenCalled();
  expect(panel.state.gallery).toBeNull();
  expect($('ev-population').value).toBe('77');
  expect($('ev-go').disabled).toBe(false);
  $('ev-go').click();
  expect(client.started).toHaveLength(2);
  expect(client.started[1].settings.population).toBe(77);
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
    expect($('ev-form-error').textContent).toBe('Population: type a whole number (not “lots”).');
    expect($('ev-population').getAttribute('aria-invalid')).toBe('true');
    setField($('ev-crossover'), '0.5');
    expect(edits).toHaveBeenLastCalledWith({ ...chosen, population: 64, crossover: 0.5 });
    setField($('ev-population'), '3000000');
    expect($('ev-form-error').textContent).toBe('Population: type a whole number from 2 to 1000000 (not 3000000).');
    setField(root.querySelector('input[name="ev-arena"][value="maze2"]'), false);
    setField(root.querySelector('input[name="ev-arena"][value="santa-fe"]'), false);
    expect($('ev-form-error').textContent).toBe('Pick at least one arena.');
    expect(edits.mock.calls.at(-1)[0].arenas).toEqual(['santa-fe']);
    $('ev-mode-evolve').click();
    expect(edits.mock.calls.at(-1)[0]).toMatchObject({ mode: 'evolve', population: 64, arenas: ['santa-fe'] });
  });

  test('a goal brings its arena, grammar and values; the slider its size', () => {
    const edits = jest.fn();
    panel.onEvolutionChange(edits);
    panel.showEvolution(chosen);
    root.querySelector('input[value="reach"]').click();
    expect(edits.mock.calls.at(-1)[0]).toMatchObject({ fitness: 'maze', arenas: ['maze2'], grammar: 'toolbox', grammarText: null, steps: 1000, population: 300, useLocks: true });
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

describe('the last search\'s gallery in the project', () => {
  const { galleryEntries } = require('../../../app/renderer/evolve/evolve-service');
  const { handleSimMessage } = require('../../../app/renderer/sim-service');
  const { savedGalleryProblem } = require('../../../app/renderer/evolve/settings');
  const scores = (list) => [...root.querySelectorAll(`#${list} .ev-score-value`)].map((el) => el.textContent);

  test('a finished search keeps its cards in the project: programs, scores and where they were found, 24 at most', () => {
    const edits = jest.fn();
    panel.onEvolutionChange(edits);
    $('ev-go').click();
    const job = client.started[0];
    const phenotypes = Array.from({ length: 26 }, (_, i) => `left ${i + 5} forward`);
    const top = galleryEntries(phenotypes.map((phenotype) => ({ phenotype, fitness: 1 })), job.replay, new Map([[phenotypes[1], { run: 0, generation: 3 }]]));
    client.handlers.onDone({ type: 'done', result: { history: [], cancelled: false }, gallery: { top, bottom: top.slice(-2) } });
    const saved = edits.mock.calls.at(-1)[0].gallery;
    expect(saved).toMatchObject({ kind: 'evolve', goal: 'interesting', grammarLabel: 'colours-example2', seed: 0, replay: job.replay });
    expect(saved.top).toHaveLength(24);
    expect(saved.top[1]).toEqual({ phenotype: phenotypes[1], score: top[1].score, found: { run: 0, generation: 3 } });
    expect(saved.bottom.map((c) => c.phenotype)).toEqual(phenotypes.slice(-2));
    expect(JSON.stringify(saved)).not.toMatch(/visits|path/); // the pictures are replayed, not stored
    expect(savedGalleryProblem(saved)).toBeNull();
  });

  test('opening a project with a saved gallery replays its cards as they were scored; one without clears them', async () => {
    const runs = [];
    const sim = { run: async (message) => { runs.push(message); return handleSimMessage({ type: 'run', id: 1, ...message }); } };
    let openProgram;
    ({ panel, root, client, $, openProgram } = mountTestPanel({ sim, level: 'expert' }));
    const edits = jest.fn();
    panel.onEvolutionChange(edits);
    const saved = {
      kind: 'evolve', goal: 'reach', grammarLabel: 'maze', seed: 5, replay: { arenas: ['maze1', 'maze2'], steps: 200, seed: 7, fitness: 'maze' },
      top: [{ phenotype: 'forward', score: 12.5, found: null }, { phenotype: 'left 90 forward', score: 3, found: { run: 1, generation: 2 } }],
      bottom: [{ phenotype: 'right 90', score: 0, found: null }],
    };
    await panel.showEvolution({ ...newProject().evolution, fitness: 'maze', arenas: ['maze1'], gallery: saved });
    expect(runs).toHaveLength(6);
    expect(runs.map((r) => [r.arena, r.steps, r.seed])).toEqual(expect.arrayContaining([['maze1', 200, 7], ['maze2', 200, 7]]));
    expect(scores('ev-top')).toEqual(['12.5', '3']);
    expect(scores('ev-bottom')).toEqual(['0']);
    expect($('ev-gallery-count').textContent).toBe('2 behaviours, best first');
    expect($('ev-progress-text').textContent).toBe('The gallery of the last search, saved with the project.');
    expect([$('ev-export-sheet').disabled, $('ev-export-run').disabled]).toEqual([false, true]);
    expect(edits).not.toHaveBeenCalled();
    root.querySelector('#ev-top .ev-card .ev-open').click();
    expect(openProgram).toHaveBeenCalledWith(expect.objectContaining({ type: 'Program' }), expect.objectContaining({
      arena: 'maze1', steps: 200, seed: 7, comment: 'Found by evolution: Reach the goal, grammar "maze", fitness 12.5.',
    }));
    // The project remembers the evolved program as printed, for the lessons' `evolved` check.
    const [opened, { evolvedFrom }] = openProgram.mock.calls[0];
    expect(evolvedFrom).toEqual({ text: print(opened), goal: 'reach', arena: 'maze1' });

    // Another project opened before the replays finish wins, and has no gallery.
    const slow = panel.showEvolution({ ...newProject().evolution, gallery: saved });
    await panel.showEvolution(newProject().evolution);
    await slow;
    expect(scores('ev-top')).toEqual([]);
    expect($('ev-gallery-count').textContent).toBe('');
    expect($('ev-export-sheet').disabled).toBe(true);
  });

  test('a card the simulator cannot replay is said; the settings still open', async () => {
    const sim = { run: async () => { throw Object.assign(new Error('The simulator stopped: arena maze1 is out of reach'), { userFacing: true }); } };
    ({ panel, root, client, $ } = mountTestPanel({ sim }));
    const saved = {
      kind: 'evolve', goal: 'reach', grammarLabel: 'maze', seed: 0, replay: { arenas: ['maze1'], steps: 50, seed: 0, fitness: 'maze' },
      top: [{ phenotype: 'forward', score: 1, found: null }], bottom: [],
    };
    await panel.showEvolution({ ...newProject().evolution, population: 33, gallery: saved });
    expect($('ev-population').value).toBe('33');
    expect($('ev-progress-text').textContent).toBe('The simulator stopped: arena maze1 is out of reach');
    expect(scores('ev-top')).toEqual([]);
  });
});
