'use strict';
// The panel's wiring without a browser: what it sends to the worker, how it shows progress,
// where it puts an error, and that Stop asks the worker to stop. Canvases draw into a recorder.
const { createEvolvePanel } = require('../../../app/renderer/evolve/panel');
const { createEvolveWords } = require('../../../app/renderer/evolve/words');

// A Canvas2D stand-in: every method does nothing and returns something callable.
function recorder() {
  const ctx = new Proxy(function () {}, {
    get: (target, key) => (key in target ? target[key] : () => ctx),
    set: (target, key, value) => { target[key] = value; return true; },
    apply: () => ctx,
  });
  return ctx;
}

function fakeClient() {
  const client = { started: [], stops: 0, handlers: null, usesWorker: true };
  client.start = (job, handlers) => {
    client.started.push(job);
    client.handlers = handlers;
    return { stop: () => { client.stops += 1; } };
  };
  return client;
}

let client;
let panel;
let root;
const $ = (id) => root.querySelector(`#${id}`);

beforeEach(() => {
  HTMLCanvasElement.prototype.getContext = () => recorder();
  document.body.innerHTML = '<main></main>';
  root = document.createElement('section');
  document.body.firstChild.append(root);
  client = fakeClient();
  const words = createEvolveWords({ language: 'en' });
  panel = createEvolvePanel({
    root, t: words.t, client, sim: { run: async () => ({ frames: [], result: {} }) },
    shippedGrammars: { 'colours-example2': '<expr> ::= forward | left <a>\n<a> ::= 10 | 20\n' },
    program: () => ({ type: 'Program', body: [], procedures: [] }),
    workspaceJson: () => ({ blocks: { blocks: [] } }), level: () => 'beginner',
    openProgram: jest.fn(), download: jest.fn(), raf: () => {},
  });
  words.apply(root);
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
