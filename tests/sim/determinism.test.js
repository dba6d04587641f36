'use strict';
// The same program, arena and seed give bit-identical results: rerun, in a fresh world, and in
// a worker thread (the evolver's pool runs episodes there).
const path = require('path');
const { Worker } = require('worker_threads');
const { runEpisode } = require('../../sim/episode');
const { example } = require('./programs');

const CASES = [['listing-5-7', 'colour', 3], ['maze2-solution', 'maze2', 0], ['subsumption-roamer', 'colour', 1]];

function inWorker(name, arena, seed) {
  const source = `
    const { parentPort, workerData } = require('worker_threads');
    const { runEpisode } = require(workerData.episode);
    const { example } = require(workerData.programs);
    const r = runEpisode({ program: example(workerData.name), arena: workerData.arena, seed: workerData.seed, steps: 400, trace: true });
    parentPort.postMessage(JSON.stringify(r));`;
  return new Promise((resolve, reject) => {
    const worker = new Worker(source, {
      eval: true,
      workerData: { name, arena, seed, episode: path.join(__dirname, '../../sim/episode.js'), programs: path.join(__dirname, 'programs.js') },
    });
    worker.once('message', resolve);
    worker.once('error', reject);
  });
}

// Worker start-up loads every module afresh; on a busy machine that takes seconds.
jest.setTimeout(60000);

describe('determinism', () => {
  test.each(CASES)('%s in %s, seed %i: identical on rerun and in a worker thread', async (name, arena, seed) => {
    const here = JSON.stringify(runEpisode({ program: example(name), arena, seed, steps: 400, trace: true }));
    expect(JSON.stringify(runEpisode({ program: example(name), arena, seed, steps: 400, trace: true }))).toBe(here);
    expect(await inWorker(name, arena, seed)).toBe(here);
  });

  test('different seeds (different start poses) give different paths', () => {
    const a = runEpisode({ program: example('listing-5-7'), arena: 'colour', seed: 0 });
    const b = runEpisode({ program: example('listing-5-7'), arena: 'colour', seed: 1 });
    expect(JSON.stringify(a.path)).not.toBe(JSON.stringify(b.path));
  });
});

describe('tracing never changes an episode', () => {
  test('with sensor and motion noise on, the traced result equals the untraced one', () => {
    const { makeProfile } = require('../../sim/profile');
    const profile = makeProfile({ noise: { distanceCm: 4, colourRgb: 20, moveFraction: 0.05, turnDeg: 3 } });
    const run = (trace) => runEpisode({ program: example('subsumption-roamer'), arena: 'colour', seed: 2, steps: 200, profile, trace });
    const traced = run(true);
    expect(traced.frames).toHaveLength(200);
    delete traced.frames;
    expect(JSON.stringify(traced)).toBe(JSON.stringify(run(false)));
    const quiet = runEpisode({ program: example('subsumption-roamer'), arena: 'colour', seed: 2, steps: 200 });
    expect(JSON.stringify(quiet.path)).not.toBe(JSON.stringify(run(false).path)); // the noise does act
  });
});
