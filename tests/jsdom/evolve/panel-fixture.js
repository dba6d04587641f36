'use strict';
// The evolve panel in jsdom, as the tests use it: real words and the real shipped grammars (read
// from grammars/), a worker client that records its jobs, canvases that draw into nothing.
const fs = require('fs');
const path = require('path');
const { createEvolvePanel } = require('../../../app/renderer/evolve/panel');
const { createEvolveWords } = require('../../../app/renderer/evolve/words');

const GRAMMARS_DIR = path.join(__dirname, '..', '..', '..', 'grammars');

/** name → BNF text of every grammars/*.bnf (what shipped-grammars.js bundles). */
function shippedGrammarsOnDisk() {
  const names = fs.readdirSync(GRAMMARS_DIR).filter((f) => f.endsWith('.bnf')).sort();
  return Object.fromEntries(names.map((f) => [f.replace(/\.bnf$/, ''), fs.readFileSync(path.join(GRAMMARS_DIR, f), 'utf8')]));
}

// A Canvas2D stand-in: every method does nothing and returns something callable; its canvas has a size.
function recorder() {
  const ctx = new Proxy(Object.assign(function () {}, { canvas: { width: 300, height: 150 } }), {
    get: (target, key) => (key in target ? target[key] : () => ctx),
    set: (target, key, value) => { target[key] = value; return true; },
    apply: () => ctx,
  });
  return ctx;
}

function fakeClient() {
  const client = { started: [], stops: 0, shown: 0, handlers: null, usesWorker: true };
  client.start = (job, handlers) => {
    client.started.push(job);
    client.handlers = handlers;
    return { stop: () => { client.stops += 1; }, shown: () => { client.shown += 1; } };
  };
  return client;
}

const idleSim = { run: async () => ({ frames: [], result: {} }) };

/** A fresh document with the panel in it: {panel, root, client, openProgram, $, setLevel}. */
function mountTestPanel({ level: startLevel = 'beginner', sim = idleSim, language = 'en' } = {}) {
  let level = startLevel;
  HTMLCanvasElement.prototype.getContext = () => recorder();
  document.body.innerHTML = '<main></main>';
  const root = document.createElement('section');
  document.body.firstChild.append(root);
  const client = fakeClient();
  const frames = []; // requestAnimationFrame callbacks waiting for frame()
  const words = createEvolveWords({ language });
  const openProgram = jest.fn();
  const panel = createEvolvePanel({
    root, t: words.t, client, sim,
    shippedGrammars: shippedGrammarsOnDisk(),
    program: () => ({ type: 'Program', body: [], procedures: [] }),
    workspaceJson: () => ({ blocks: { blocks: [] } }), level: () => level,
    openProgram, download: jest.fn(), raf: (fn) => frames.push(fn),
  });
  words.apply(root);
  /** The next display frame: runs what the panel asked to draw in it. */
  const frame = () => frames.splice(0).forEach((fn) => fn());
  return { panel, root, client, openProgram, frame, $: (id) => root.querySelector(`#${id}`), setLevel: (next) => { level = next; } };
}

/** Sets a form control as a person would, so the panel hears a change. */
function setField(control, value) {
  if (control.type === 'checkbox' || control.type === 'radio') control.checked = value;
  else control.value = value;
  control.dispatchEvent(new Event('input', { bubbles: true }));
  control.dispatchEvent(new Event('change', { bubbles: true }));
}

module.exports = { mountTestPanel, shippedGrammarsOnDisk, setField };
